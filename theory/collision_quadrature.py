r"""Collision moments :math:`\mu_2, \mu_4, \mu_6` by quadrature, for any restitution law, without the
:math:`\delta'` expansion.

The paper expands :math:`\mu_p` (Eq. ``mupa2``) in :math:`\delta'` and keeps :math:`O(\delta'^2)`
(Eqs. ``mu2A``, ``eq:A``).  Here the same integral is evaluated to machine precision for the
Sonine-truncated distribution :math:`\tilde f(c) = \phi(c)[1 + a_2S_2(c^2) + a_3S_3(c^2)]`,
:math:`\phi = \pi^{-d/2}e^{-c^2}`, :math:`S_k = L_k^{(d/2-1)}`, and a restitution law
:math:`\varepsilon(x)`, :math:`x = \delta' g^{1/5}` (``theory.laws``).

Derivation
----------
.. math::
    \mu_p = -\frac12\int d\vec c_1 d\vec c_2 d\vec e\;\Theta(-\vec c_{12}\cdot\vec e)
            |\vec c_{12}\cdot\vec e|\,\tilde f(c_1)\tilde f(c_2)\,\Delta(c_1^p + c_2^p).

The integrand after the velocity integrations does not depend on :math:`\vec e`, so
:math:`\int d\vec e = \Omega_d` with :math:`\vec e = \hat z`.  Split each velocity into its normal
component :math:`z_i` and its transverse part :math:`\vec t_i` (d-1 components), and write the normal
components as :math:`z_{1,2} = Z \mp g/2`, :math:`g = -\vec c_{12}\cdot\vec e > 0`.  A collision
keeps :math:`\vec t_i` and Z and reverses g with the factor :math:`\varepsilon`:
:math:`z'_{1,2} = Z \pm \varepsilon g/2` (Eq. ``eq:v1v2prime``).  With
:math:`\phi(c_1)\phi(c_2) = \pi^{-d}e^{-t_1^2-t_2^2}e^{-2Z^2}e^{-g^2/2}` and
:math:`dz_1dz_2 = dZ\,dg`,

.. math::
    \mu_p = -\frac{\Omega_d}{2\sqrt{2\pi}}\int_0^\infty dg\, g\, e^{-g^2/2}\;
      \mathbb E\left[P(c_1^2)P(c_2^2)\,\Delta\psi_p\right],\qquad
      \Delta\psi_p = \sum_{i} \left[(t_i^2 + z_i'^2)^{p/2} - (t_i^2 + z_i^2)^{p/2}\right],

where :math:`P = 1 + a_2S_2 + a_3S_3`, and the expectation is over independent
:math:`s_i = t_i^2 \sim \mathrm{Gamma}((d-1)/2, 1)` and :math:`Z \sim N(0, 1/4)`.  For even p the
expectation is a polynomial, so Gauss-Laguerre (s) and Gauss-Hermite (Z) rules of modest order are
exact.  The g integral carries :math:`\varepsilon(\delta' g^{1/5})`; with :math:`g = u^5` its
integrand is smooth in u and a Gauss-Legendre rule on :math:`u \in [0, 1.6]` (g up to 10.5, where
:math:`e^{-g^2/2} < 10^{-23}`) converges to machine precision.

Checks (``tests/theory/test_collision_quadrature.py``): :math:`\mu_2 = \sqrt{2\pi}(1-\varepsilon^2)(1+3a_2/16)`
for constant :math:`\varepsilon` (3D); the van Noije-Ernst adiabatic :math:`a_2`; the paper's
expansion coefficients (the matrices of Eq. ``eq:A``) as the small-:math:`\delta'` limit of the
series law; zero in the elastic limit at :math:`a_2 = a_3 = 0`.

Because :math:`\mu_p` is bilinear in :math:`(1, a_2, a_3)`,
:math:`\mu_p = \sum_{k,l} a_k a_l M_{p,kl}(\delta')` with :math:`a_0 = 1`;
:class:`MomentTable` tabulates the :math:`M_{p,kl}` on Chebyshev nodes in :math:`\delta'` so that an
ODE can evaluate them in microseconds.
"""

from functools import cache
from math import gamma, pi, sqrt

import numpy as np
import scipy  # its submodules load when first used: SciPy costs only the jobs that need it
from numpy.polynomial import chebyshev

from ._checks import dimension, finite, non_negative

__all__ = [
    "mu",
    "moment_basis",
    "MomentTable",
    "SONINE_ORDERS",
    "sonine_moment_matrix",
    "impact_density",
    "impact_statistics",
]

#: Sonine coefficients a_k the distribution may carry: k = 2, 3 (a_1 = 0 by the definition of T).
SONINE_ORDERS = (2, 3)
_U_MAX, _N_U = 1.6, 160  # g = u^5 in [0, 10.5]
_N_S, _N_Z = 6, 12  # exact for the degrees in s (<= 9) and Z (<= 18) that occur
_TABLE_NODES = 24  # Chebyshev nodes in delta' per table (error < 1e-11, see the tests)


def _surface(dim):
    return 2 * pi ** (dim / 2) / gamma(dim / 2)


@cache
def _inner_rule(dim):
    """Nodes and weights (s1, s2, Z, w) of the expectation over s_i ~ Gamma((d-1)/2) and Z ~ N(0, 1/4)."""
    alpha = (dim - 3) / 2
    s, ws = scipy.special.roots_genlaguerre(_N_S, alpha)
    ws = ws / gamma(alpha + 1)
    z, wz = scipy.special.roots_hermitenorm(_N_Z)
    z, wz = z / 2, wz / sqrt(2 * pi)
    s1, s2, Z = (a.ravel() for a in np.meshgrid(s, s, z, indexing="ij"))
    w = (ws[:, None, None] * ws[None, :, None] * wz[None, None, :]).ravel()
    return s1, s2, Z, w


@cache
def _outer_rule():
    """Nodes g and weights of int_0^inf dg g e^{-g^2/2} (...), through g = u^5."""
    u, wu = scipy.special.roots_legendre(_N_U)
    u, wu = (u + 1) * _U_MAX / 2, wu * _U_MAX / 2
    g = u**5
    return g, wu * 5 * u**4 * g * np.exp(-g * g / 2)


def _sonine(k, x, dim):
    return np.ones_like(x) if k == 0 else scipy.special.eval_genlaguerre(k, dim / 2 - 1, x)


def _pre_collision(dim):
    """Squared speeds c1^2, c2^2 of the pre-collision pairs at every (g node, inner node), and g, Z, s."""
    g, _ = _outer_rule()
    s1, s2, Z, w = _inner_rule(dim)
    g = g[:, None]
    return g, Z, s1, s2, w, s1 + (Z - g / 2) ** 2, s2 + (Z + g / 2) ** 2


@cache
def _pair_sonines(dim):
    """:func:`_pre_collision` and S_k(c1^2), S_l(c2^2) at its pairs, k, l over (0, 2, 3): what the collision
    integrals share whatever the moment's order and the restitution (computed once a dimension; read-only)."""
    g, Z, s1, s2, w, c1, c2 = _pre_collision(dim)
    orders = (0, *SONINE_ORDERS)
    S1 = np.array([_sonine(k, c1, dim) for k in orders])
    S2 = np.array([_sonine(k, c2, dim) for k in orders])
    arrays = (g, Z, s1, s2, w, c1, c2, S1, S2)
    for a in arrays:
        a.setflags(write=False)
    return arrays


def _basis_integrands(p, eps, dim):
    """E[S_k(c1^2) S_l(c2^2) Delta psi_p] for k, l in (0, 2, 3), at each g node: array (3, 3, n_g)."""
    g, Z, s1, s2, w, c1, c2, S1, S2 = _pair_sonines(dim)
    eps = np.broadcast_to(eps, g.shape[:1])[:, None]
    c1p, c2p = s1 + (Z + eps * g / 2) ** 2, s2 + (Z - eps * g / 2) ** 2
    half = p // 2
    dpsi = c1p**half + c2p**half - c1**half - c2**half
    return np.array([[(S1[i] * S2[j] * dpsi) @ w for j in range(3)] for i in range(3)])


@cache
def _pair_basis(dim):
    """The g nodes and, at each, E[S_k(c1^2) S_l(c2^2)] times the node's weight of g e^{-g^2/2}: the pair
    density of the flux-weighted normal speed is a_k a_l times it (k, l over 0, 2, 3)."""
    g, _Z, _s1, _s2, w, _c1, _c2, S1, S2 = _pair_sonines(dim)
    basis = np.array([[(S1[i] * S2[j]) @ w for j in range(3)] for i in range(3)])  # (3, 3, n_g)
    return g[:, 0], np.moveaxis(basis, -1, 0) * _outer_rule()[1][:, None, None]


def impact_density(a2, a3=0.0, dim=3):
    r"""The collision rate per particle by normal impact speed under molecular chaos, as quadrature nodes:
    :math:`g` (in :math:`v_T`) and the rate of each node's collisions, in units of the Maxwell gas's frequency
    (:math:`\nu(g)\,dg` of :func:`impact_statistics`).  A collision average of any function of g is
    ``(w * f(g)).sum() / w.sum()``.

    >>> g, w = impact_density(0.0)
    >>> round(float(w.sum()), 12), round(float((w * g**2).sum() / w.sum()), 12)
    (1.0, 2.0)
    """
    g, basis = _pair_basis(dimension(dim))
    a = _sonine_vector(a2, a3)
    return g, np.einsum("k,gkl,l->g", a, basis, a)


def impact_statistics(a2, a3=0.0, dim=3, powers=(1, 2, 3), law=None, delta_prime=0.0):
    r"""What molecular chaos predicts for the collisions of a gas whose distribution is the Sonine-truncated
    :math:`\tilde f` (a2, a3): the collision frequency and the collision averages of the normal impact speed.

    The collision rate per particle with normal impact speed :math:`g` (in :math:`v_T`) is, from the
    integral of the module docstring with :math:`\Delta\psi_p` replaced by 1,
    :math:`\nu(g)\,dg \propto g\,e^{-g^2/2}\,\mathbb E[P(c_1^2)P(c_2^2)]\,dg`; normalised so that a
    Maxwell gas gives 1, its integral is the frequency in units of the Maxwell gas's at the same T
    (:math:`1/\tau_c(T)`, Eq. ``tau0``).

    Parameters
    ----------
    a2, a3 : float
        Sonine coefficients.
    dim : int
    powers : tuple of int
        k of the averages :math:`\langle g^k\rangle` over collisions (in units of :math:`v_T^k`).
    law : restitution law of ``theory.laws``, optional
        With it, also ``loss``: :math:`\langle(1-\varepsilon^2)g^2\rangle` over collisions (the energy a
        collision removes is :math:`\frac m4(1-\varepsilon^2)g^2v_T^2`), at ``delta_prime``.

    Returns
    -------
    dict
        ``rate`` (frequency over the Maxwell gas's), ``g{k}`` for each power, and ``loss`` with a law.

    Examples
    --------
    >>> s = impact_statistics(0.0)
    >>> round(s["rate"], 12), round(s["g2"], 12)  # Maxwell gas: <g^2> over collisions = 2 in 3D
    (1.0, 2.0)
    """
    g, weight = impact_density(a2, a3, dim)
    rate = float(weight.sum())
    out = {"rate": rate, **{f"g{k}": float((weight * g**k).sum() / rate) for k in powers}}
    if law is not None:
        dp = non_negative("delta_prime", delta_prime)
        eps = law.epsilon(dp * g**0.2) if law.depends_on_delta else law.epsilon(g)
        out["loss"] = float((weight * (1 - eps**2) * g**2).sum() / rate)
    return out


def moment_basis(p, delta_prime, law, dim=3):
    r""":math:`M_{p,kl}(\delta')`, k, l over (0, 2, 3): :math:`\mu_p = \sum_{kl} a_k a_l M_{p,kl}`.

    Parameters
    ----------
    p : {2, 4, 6}
        Order of the moment.
    delta_prime : float
        :math:`\delta'` (ignored by a law that does not depend on it).
    law : restitution law of ``theory.laws``
    dim : int

    Returns
    -------
    ndarray (3, 3)
    """
    if p not in (2, 4, 6):
        raise ValueError(f"p must be 2, 4 or 6, got {p!r}")
    dim = dimension(dim)
    dp = non_negative("delta_prime", delta_prime)
    g, weight = _outer_rule()
    eps = law.epsilon(dp * g**0.2) if law.depends_on_delta else law.epsilon(g)
    return -_surface(dim) / (2 * sqrt(2 * pi)) * (_basis_integrands(p, eps, dim) @ weight)


def _sonine_vector(a2, a3):
    return np.array([1.0, finite("a2", a2), finite("a3", a3)])


def mu(p, delta_prime, a2, law, a3=0.0, dim=3):
    r"""Collision moment :math:`\mu_p` of Eq. ``mupa2`` by quadrature (no expansion in :math:`\delta'`).

    Parameters
    ----------
    p : {2, 4, 6}
    delta_prime : float
        :math:`\delta'` [-], >= 0.
    a2, a3 : float
        Sonine coefficients of the distribution.
    law : ``theory.laws.ExactLaw``, ``SeriesLaw`` or ``ConstantLaw``
    dim : int

    Examples
    --------
    >>> from theory.laws import ConstantLaw
    >>> round(float(mu(2, 0.0, 0.0, ConstantLaw(0.9))), 6)  # sqrt(2 pi) (1 - 0.81)
    0.476259
    """
    a = _sonine_vector(a2, a3)
    return float(a @ moment_basis(p, delta_prime, law, dim) @ a)


@cache
def sonine_moment_matrix(dim, n_max=3):
    r""":math:`L_{nk} = \langle x^n S_k(x)\rangle_0` for n = 0..n_max and k in (0, 2, 3), x = c^2.

    The moments of the truncated distribution are :math:`\langle x^n\rangle = \sum_k a_k L_{nk}`
    (:math:`a_0 = 1`); :math:`L_{2,0} = d(d+2)/4` and :math:`L_{2,2} = d(d+2)/4` (Eq.
    ``eq:SonineMoments`` in 3D).  Computed by Gauss-Laguerre quadrature with the weight
    :math:`x^{d/2-1}e^{-x}`, exact for these polynomial degrees.
    """
    alpha = dim / 2 - 1
    x, w = scipy.special.roots_genlaguerre(8, alpha)
    w = w / gamma(alpha + 1)
    return np.array([[(x**n * _sonine(k, x, dim)) @ w for k in (0, *SONINE_ORDERS)] for n in range(n_max + 1)])


class MomentTable:
    r""":math:`M_{p,kl}(\delta')` on :math:`[0, \delta'_{max}]` as Chebyshev series, for the HCS ODEs.

    Parameters
    ----------
    law : restitution law
    delta_prime_max : float
        Largest :math:`\delta'` the table must cover (:math:`\delta'(0) = 2^{1/10}\delta` in the HCS).
    orders : tuple of int
        Moment orders p to tabulate.
    dim : int
    """

    def __init__(self, law, delta_prime_max, orders=(2, 4), dim=3):
        self.orders, self.dim = tuple(orders), dimension(dim)
        self.delta_prime_max = max(non_negative("delta_prime_max", delta_prime_max), 1e-12)
        if not law.depends_on_delta:
            self._constant = np.array([moment_basis(p, 0.0, law, dim) for p in self.orders])
            return
        self._constant = None
        k = np.arange(_TABLE_NODES)
        t = -np.cos(np.pi * (k + 0.5) / _TABLE_NODES)
        values = np.array(
            [[moment_basis(p, (ti + 1) / 2 * self.delta_prime_max, law, dim) for p in self.orders] for ti in t]
        )  # (nodes, orders, 3, 3)
        self._coef = chebyshev.chebfit(t, values.reshape(len(t), -1), _TABLE_NODES - 1)

    def basis(self, delta_prime):
        """Array (len(orders), 3, 3) of :math:`M_{p,kl}` at one :math:`\\delta'` in [0, delta_prime_max]."""
        if self._constant is not None:
            return self._constant
        t = 2 * delta_prime / self.delta_prime_max - 1
        return chebyshev.chebval(t, self._coef).reshape(len(self.orders), 3, 3)

    def moments(self, delta_prime, a2, a3=0.0):
        """:math:`(\\mu_p)` for the tabulated orders at one :math:`\\delta'`."""
        a = np.array([1.0, a2, a3])
        return np.einsum("k,pkl,l->p", a, self.basis(delta_prime), a)
