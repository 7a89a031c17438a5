r"""First-Sonine transport coefficients for any restitution law, without the :math:`\delta'` expansion.

Table I expands :math:`\eta/\eta_0`, :math:`\kappa/\kappa_0` and :math:`\mu/(\kappa_0T/n)` to
:math:`O(\delta'^2)`.  Here the same Chapman-Enskog equations, in the first Sonine approximation, are solved
with their collision integrals evaluated by quadrature for the law itself (``theory.laws``), so that a
simulation's departure from Table I splits into the part from the :math:`\delta'` truncation (Table I
against this) and the part beyond the first Sonine approximation (this against the simulation).

The equations (``theory/ERRATA.md``, "The Chapman-Enskog equations in d dimensions"; :func:`theory.derivation.derive`
solves them order by order), with :math:`r = \gamma/2` (:math:`\delta' \propto T^{\gamma/2}`, 1/10 for
viscoelastic spheres) and :math:`' = d/d\delta'`:

.. math::
    Z\,(E/2 + r\delta' E') &= \tfrac{2d}{(d-1)(d+2)}\,(W E - W_0), \\
    2ZK + r\delta'(ZK)' &= \tfrac{2}{d+2}\,K U - \tfrac{8}{d(d+2)^2}\,U_0 P, \\
    Z\,(\tfrac32 M + r\delta' M') + ZK - \tfrac{2}{d+2}\,U M &= -\tfrac{2}{d+2}\,U_0 a_2,

for :math:`E = \eta/\eta_0`, :math:`K = \kappa/\kappa_0`, :math:`M = \mu/(\kappa_0T/n)`.  Here
:math:`Z = \mu_2` (Eq. ``mupa2``, :func:`theory.collision_quadrature.mu`), :math:`W = -\Omega_\eta` and
:math:`U = -\Omega_\kappa` (Eqs. ``eq:def_Omegaeta_gen``, ``eq:def_Omegakap_gen``, the integrands of
:func:`theory.derivation._omega_eta_integrand` and ``_omega_kappa_integrand``), all at the adiabatic
:math:`a_2(\delta')` of the law, the root of :math:`(d+2)\mu_2(1+a_2) - \mu_4 = 0` (Eq. ``eq:eqa2adiab``);
:math:`W_0, U_0` are the elastic values, and :math:`P` the Maxwell average of :func:`theory.derivation.derive`.

Quadrature: with :math:`\vec e = \hat z`, each velocity splits into a transverse part :math:`\vec t_i` and a
normal component, :math:`z_{1,2} = Z \mp g/2`, :math:`z'_{1,2} = Z \pm \varepsilon g/2`; the weight
:math:`\phi(c_1)\phi(c_2)` makes :math:`\vec t_i \sim N(0, 1/2)` per component and :math:`Z \sim N(0, 1/4)`,
and the integrands are polynomials in them, so Gauss-Hermite rules are exact.  The :math:`g` integral
carries :math:`\varepsilon(\delta' g^{1/5})` and uses the rule of :mod:`theory.collision_quadrature`.

The equations are singular at :math:`\delta' = 0`, where Z vanishes; every solution reaches
:math:`E = K = 1`, :math:`M = 0` there.  Two solutions differ by a multiple of
:math:`\exp(\int a/(r\delta' Z)\,d\delta')` (a: the coefficient of E, K or M), which grows steeply with
:math:`\delta'`: a transient, which dies out as the gas cools and its :math:`\delta'` falls.  So the solution
that a gas reaches is fixed by its history, not by the point :math:`\delta' = 0`, and it is found as a
cooling gas finds it: from a start at :math:`2\delta'_{max}` (where each equation is taken without its
derivative term), by collocation on Chebyshev nodes of :math:`[0, 2\delta'_{max}]`.  The start is forgotten
by :math:`\delta'_{max}` (the tests move it).

The cooling coefficient in Table I's units, :math:`\zeta^{(0)}\eta_0/(nT) = \frac{d+2}{4}\,\frac2d\,B\tau_c\,\mu_2`
(Eqs. ``zetavisco``, ``eq:zetax``; :math:`\eta_0/(nT\tau_c) = (d+2)/4` and
:math:`B\tau_c = \sqrt{2\pi}/\Omega_d`, ``theory.structure.collision_units``), is ``"zeta"``: :math:`\mu_2` by
quadrature at the same adiabatic :math:`a_2`.
"""

from functools import cache
from math import gamma, pi, sqrt

import numpy as np
import scipy  # its submodules load when first used: SciPy costs only the jobs that need it
from numpy.polynomial import chebyshev

from ._checks import dimension, non_negative
from .collision_quadrature import _outer_rule, _sonine, moment_basis, mu
from .structure import collision_units

__all__ = ["omega_integrals", "adiabatic_a2", "adiabatic_a2_of", "first_sonine", "first_sonine_zeta_at"]

_N_T, _N_Z = 5, 6  # Gauss-Hermite nodes per transverse component and for Z: exact for the degrees (<= 9, <= 10)
_NODES = 32  # Chebyshev nodes in delta'
#: Largest delta_prime_max: the equations are solved up to twice it, where eps(delta' g^(1/5)) needs
#: delta' g^(1/5) <= theory.laws.X_MAX for g up to 10.5 (the quadrature's largest node).
_DELTA_PRIME_MAX = 0.9


@cache
def _inner_rule(dim):
    """(s1, s2, p, Z, w): t1^2, t2^2, t1.t2 and Z at the nodes of the expectation over the transverse
    components (d - 1 each, N(0, 1/2)) and Z (N(0, 1/4)), with their weights."""
    x, wx = scipy.special.roots_hermitenorm(_N_T)
    x, wx = x / sqrt(2), wx / sqrt(2 * pi)
    z, wz = scipy.special.roots_hermitenorm(_N_Z)
    z, wz = z / 2, wz / sqrt(2 * pi)
    n = dim - 1
    grids = np.meshgrid(*([x] * (2 * n) + [z]), indexing="ij")
    weights = np.meshgrid(*([wx] * (2 * n) + [wz]), indexing="ij")
    t1, t2 = [g.ravel() for g in grids[:n]], [g.ravel() for g in grids[n : 2 * n]]
    w = np.prod([g.ravel() for g in weights], axis=0)
    s1, s2 = sum(a * a for a in t1), sum(a * a for a in t2)
    p = sum(a * b for a, b in zip(t1, t2, strict=True))
    return s1, s2, p, grids[-1].ravel(), w


def omega_integrals(delta_prime, law, dim=3):
    r"""The collision integrals :math:`W = -\Omega_\eta` and :math:`U = -\Omega_\kappa` as
    :math:`(W^{(0)}, W^{(1)}, U^{(0)}, U^{(1)})`: each is :math:`X^{(0)} + a_2 X^{(1)}` (the integrands carry
    :math:`1 + a_2S_2(c_1^2)`).

    Examples
    --------
    >>> from theory.laws import ExactLaw
    >>> [round(v, 6) for v in omega_integrals(0.0, ExactLaw())]  # elastic: W0 = U0 = 4 sqrt(2 pi)
    [10.026513, -0.313329, 10.026513, 0.313329]
    """
    dim = dimension(dim)
    dp = non_negative("delta_prime", delta_prime)
    g, weight = _outer_rule()
    eps = law.epsilon(dp * g**0.2) if law.depends_on_delta else law.epsilon(g)
    s1, s2, p, Z, w = _inner_rule(dim)
    g, eps = g[:, None], eps[:, None]
    z1, z2, z1p, z2p = Z - g / 2, Z + g / 2, Z + eps * g / 2, Z - eps * g / 2
    c1, c2, c1p, c2p = s1 + z1 * z1, s2 + z2 * z2, s1 + z1p * z1p, s2 + z2p * z2p
    c12, c1p2, c2p2 = p + z1 * z2, p + z1p * z2, s2 + z2p * z2
    eta = c1p2**2 + c2p2**2 - c12**2 - c2 * c2 - c2 / dim * (c1p + c2p - c1 - c2)
    kappa = (c2 - (dim + 2) / 2) * (c1p2 * c1p + c2p2 * c2p - c12 * c1 - c2 * c2)
    sonine = _sonine(2, c1, dim)  # S_2(c_1^2), the Sonine correction of particle 1
    prefactor = -(2 * pi ** (dim / 2) / gamma(dim / 2)) / sqrt(2 * pi)  # minus: W = -Omega
    return tuple(float(prefactor * ((f * w).sum(axis=1) @ weight)) for f in (eta, eta * sonine, kappa, kappa * sonine))


def adiabatic_a2(delta_prime, law, dim=3):
    r"""The adiabatic :math:`a_2` of the law at :math:`\delta'`: the root of :math:`(d+2)\mu_2(1+a_2) - \mu_4`
    near 0 (Eq. ``eq:eqa2adiab``), with :math:`\mu_p` by quadrature (a3 = 0)."""
    dim = dimension(dim)
    if non_negative("delta_prime", delta_prime) == 0.0:
        return 0.0

    # mu_p = a^T M_p a (collision_quadrature.mu): the quadrature once, not at every step of the root search
    return adiabatic_a2_of(*(moment_basis(p, delta_prime, law, dim) for p in (2, 4)), dim)


def adiabatic_a2_of(M2, M4, dim):
    """:func:`adiabatic_a2` from the moment matrices M_2 and M_4 (collision_quadrature.moment_basis or a
    MomentTable's basis) at one delta'."""

    def balance(a2):
        a = np.array([1.0, a2, 0.0])
        return (dim + 2) * (a @ M2 @ a) * (1 + a2) - a @ M4 @ a

    return scipy.optimize.brentq(balance, -0.2, 0.2, xtol=1e-15)


def _maxwell_average(poly, dim):
    """Average of a polynomial in x = c^2 over the d-dimensional Maxwellian (x ~ Gamma(d/2))."""
    x, w = scipy.special.roots_genlaguerre(8, dim / 2 - 1)
    return float(poly(x) @ (w / gamma(dim / 2)))


class _Chebyshev:
    """Chebyshev nodes of [0, delta_prime_max], the differentiation matrix of the interpolant through them,
    and interpolation."""

    def __init__(self, delta_prime_max):
        k = np.arange(_NODES)
        self.t = -np.cos(np.pi * (k + 0.5) / _NODES)
        self.x = (self.t + 1) / 2 * delta_prime_max
        self.scale = 2 / delta_prime_max
        vander = chebyshev.chebvander(self.t, _NODES - 1)
        slopes = np.stack([chebyshev.chebval(self.t, chebyshev.chebder(np.eye(_NODES)[j])) for j in range(_NODES)], 1)
        self.D = slopes @ np.linalg.inv(vander) * self.scale

    def solve(self, a, c, b):
        """The polynomial y on the nodes with a y + c y' = b (collocation) at every node but the top one, and
        a y = b there: the equations hold on the whole interval only with that condition at one end."""
        matrix, rhs = np.diag(a) + c[:, None] * self.D, b.copy()
        matrix[-1] = 0.0
        matrix[-1, -1], rhs[-1] = a[-1], b[-1]
        return np.linalg.solve(matrix, rhs)

    def fit(self, values):
        """The Chebyshev coefficients of the interpolant through ``values`` at the nodes."""
        return chebyshev.chebfit(self.t, values, _NODES - 1)

    def interpolate(self, coefficients, delta_prime):
        """The interpolant of :meth:`fit`'s ``coefficients`` at ``delta_prime``."""
        return chebyshev.chebval(np.asarray(delta_prime, dtype=float) * self.scale - 1, coefficients)


@cache
def _solution(law, delta_prime_max, dim):
    grid = _Chebyshev(delta_prime_max)
    rate = 0.1 if law.depends_on_delta else 0.0  # delta' ~ v_T^(1/5) (Eq. eq:derdelprime)
    a2 = np.array([adiabatic_a2(x, law, dim) for x in grid.x])
    Z = np.array([mu(2, x, a, law, dim=dim) for x, a in zip(grid.x, a2, strict=True)])
    omegas = np.array([omega_integrals(x, law, dim) for x in grid.x])
    W, U = omegas[:, 0] + a2 * omegas[:, 1], omegas[:, 2] + a2 * omegas[:, 3]
    W0, _, U0, _ = omega_integrals(0.0, law, dim)
    half = (dim + 2) / 2
    s2 = lambda x: _sonine(2, x, dim)  # noqa: E731
    P = (
        _maxwell_average(lambda x: (x - half) ** 2 * x, dim)
        + a2 * _maxwell_average(lambda x: (x - half) ** 2 * x * (s2(x) + 1 - x), dim)
        + rate * grid.x * (grid.D @ a2) * _maxwell_average(lambda x: (x - half) * x * s2(x), dim)
    )
    c_eta, drift = 2 * dim / ((dim - 1) * (dim + 2)), -rate * grid.x * Z  # drift: the coefficient of y'
    E = grid.solve(c_eta * W - Z / 2, drift, np.full_like(Z, c_eta * W0))
    K = grid.solve(2 / (dim + 2) * U - 2 * Z - rate * grid.x * (grid.D @ Z), drift, 8 / (dim * (dim + 2) ** 2) * U0 * P)
    M = grid.solve(2 / (dim + 2) * U - 1.5 * Z, drift, 2 / (dim + 2) * U0 * a2 + Z * K)
    zeta = _zeta_unit(dim) * Z
    fitted = {"eta": E, "kappa": K, "mu": M, "zeta": zeta, "a2": a2}
    return grid, {name: grid.fit(values) for name, values in fitted.items()}


def _zeta_unit(dim):
    """zeta eta0 / (n T) over mu_2: (d+2)/4 * 2/d * B tau_c (module docstring)."""
    return (dim + 2) / 4 * 2 / dim * collision_units(dim)


def first_sonine_zeta_at(delta_prime, a2, law, dim=3):
    r""":math:`\zeta^{(0)}\eta_0/(nT)` of a gas whose distribution has the Sonine coefficient ``a2`` (a3 = 0), with
    :math:`\mu_2` by quadrature for the law at :math:`\delta'` (Eq. ``mupa2``): :func:`first_sonine`'s ``"zeta"``
    at any a2, e.g. a simulation's own, to tell its a2's departure from the adiabatic one from what lies beyond."""
    dim = dimension(dim)
    return _zeta_unit(dim) * mu(2, non_negative("delta_prime", delta_prime), a2, law, dim=dim)


def first_sonine(name, delta_prime, law, dim=3, delta_prime_max=0.5):
    r"""The first-Sonine coefficient with the law's own collision integrals (no :math:`\delta'` expansion):
    :math:`\eta/\eta_0` (``"eta"``), :math:`\kappa/\kappa_0` (``"kappa"``), :math:`\mu/(\kappa_0T/n)` (``"mu"``),
    :math:`\zeta^{(0)}\eta_0/(nT)` (``"zeta"``) or the adiabatic ``"a2"``, at
    :math:`0 \le \delta' \le` ``delta_prime_max`` (at most 0.9).

    Examples
    --------
    >>> from theory.laws import ExactLaw
    >>> round(float(first_sonine("eta", 0.0, ExactLaw())), 10)
    1.0
    """
    dim = dimension(dim)
    dp = np.asarray(delta_prime, dtype=float)
    if np.any(~(dp >= 0)) or np.any(dp > delta_prime_max):
        raise ValueError(f"delta_prime must lie in [0, {delta_prime_max}], got {delta_prime!r}")
    if not 0 < delta_prime_max <= _DELTA_PRIME_MAX:
        raise ValueError(f"delta_prime_max must lie in (0, {_DELTA_PRIME_MAX}], got {delta_prime_max!r}")
    grid, fits = _solution(law, 2 * float(delta_prime_max), dim)  # cached: fitted once per law
    if name not in fits:
        raise ValueError(f"name must be one of {sorted(fits)}, got {name!r}")
    return grid.interpolate(fits[name], dp)
