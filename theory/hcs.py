r"""Homogeneous cooling state: temperature and second Sonine coefficient in time.

Three descriptions of the paper, all in reduced time :math:`s = t/\tau_c(0)`:

* ``numerical``: the coupled ODEs (Eqs. ``dTdt``, ``eqa2``) with the moments of
  Eqs. ``mu2A``/``eq:A``, solved with scipy;
* ``adiabatic``: :math:`a_2 = a_{21}\delta' + a_{22}\delta'^2` (Eq. ``a2adiab``)
  and the cooling rate of Eq. ``zetavisco``;
* ``linear``: the first-order theory (Eqs. ``T(t)del1``, ``tau0``,
  ``a21gensolLi``, ``eq:defwt``), 3D only as in the paper;

and, beyond the paper, the same moment equations with the collision moments computed by
quadrature (``theory.collision_quadrature``) instead of the :math:`O(\delta'^2)` expansion:

* ``sonine_exact``: T and a2, moments of the exact viscoelastic restitution law;
* ``sonine_series``: T and a2, moments of the paper's series law, Eq. ``epsilon``;
* ``sonine3_exact``: T, a2 and a3, the distribution truncated after a3, exact law.

The differences between these variants isolate the parts of the paper's approximation: the
series for epsilon (``sonine_exact`` - ``sonine_series``), the expansion of the moments in
delta' (``sonine_series`` - ``numerical``) and the Sonine truncation (``sonine3_exact`` -
``sonine_exact``, or a DSMC of the Boltzmann equation, ``theory.dsmc``).

In d dimensions, with :math:`B = v_T\sigma^{d-1}g_2 n` and
:math:`\theta = T/T_0`,

.. math::
    \frac{d\theta}{dt} = -\frac2d B\theta\mu_2, \qquad
    \frac{da_2}{dt} = \frac4d B\mu_2(1+a_2) - \frac{4}{d(d+2)}B\mu_4,

which for d = 3 are Eqs. ``dTdt`` and ``eqa2``.  They are the n = 2 member of the hierarchy
:math:`\frac{d}{dt}\langle c^{2n}\rangle = B[\frac{2n}{d}\mu_2\langle c^{2n}\rangle - \mu_{2n}]`
(from :math:`\frac{d}{dt}\langle v^p\rangle = -Bv_T^p\mu_p` and :math:`v_T^2 = 2T/m`), which with
:math:`\langle c^{2n}\rangle = \sum_k a_k\langle c^{2n}S_k\rangle_0` gives the equations for
:math:`a_2` (n = 2) and :math:`a_3` (n = 3).  The collision frequency is
:math:`\tau_c^{-1} = \frac{\Omega_d}{\sqrt\pi} g_2 n\sigma^{d-1}\sqrt{T/m}`
(:math:`4\sqrt\pi g_2 n\sigma^2\sqrt{T/m}` in 3D), so
:math:`B(0)\tau_c(0) = \sqrt{2\pi}/\Omega_d`.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy  # its submodules load when first used: SciPy costs only the jobs that need it

from ._checks import dimension, finite, non_negative, open_interval, positive
from .coefficients import A21, A21_2D, A22, A22_2D, OMEGA2, OMEGA2_2D, Q0
from .collision import delta as delta_of
from .collision import delta_prime_reduced
from .collision_quadrature import MomentTable, sonine_moment_matrix
from .laws import ConstantLaw, restitution_law
from .moments import moment_matrices, mu2, mu4
from .structure import collision_units, mean_free_time

__all__ = [
    "tau0",
    "a2_adiabatic",
    "T_da2_dT",
    "T_dzeta_dT",
    "cooling_rate",
    "hcs_reduced",
    "homogeneous_cooling",
    "hcs_variants",
    "van_noije_ernst_a2",
    "constant_restitution_variants",
    "CONSTANT_VARIANTS",
    "applicable_variants",
    "VARIANTS",
    "REGISTRY",
    "Variant",
]


def tau0(delta):
    r"""Cooling time of the linear theory in units of :math:`\tau_c(0)`, Eq. ``tau0``.

    :math:`\tau_0/\tau_c(0) = 5/(16 q_0\delta)` (3D).  The second expression of
    Eq. ``tau0`` carries a spurious factor 3 (erratum E5).

    Parameters
    ----------
    delta : float
        Dissipative parameter :math:`\delta` (Eq. ``deltaprime``), > 0.

    Returns
    -------
    float
        :math:`\tau_0/\tau_c(0)` [-].
    """
    return 5 / (16 * Q0 * positive("delta", delta))


def _adiabatic_coefficients(dim):
    return (A21, A22) if dim == 3 else (A21_2D, A22_2D)


def a2_adiabatic(delta_prime, dim=3):
    r"""Adiabatic second Sonine coefficient :math:`a_{21}\delta' + a_{22}\delta'^2`, Eq. ``a2adiab``.

    Examples
    --------
    >>> round(float(a2_adiabatic(0.1)), 4)
    -0.0113
    """
    dp = non_negative("delta_prime", delta_prime)
    a21, a22 = _adiabatic_coefficients(dimension(dim))
    return a21 * dp + a22 * dp**2


def T_da2_dT(delta_prime, dim=3):
    r""":math:`T\,\partial a_2/\partial T = \frac{1}{10}a_{21}\delta' + \frac15 a_{22}\delta'^2`, Eq. ``eq:Tda2dT``.

    Parameters
    ----------
    delta_prime : float or array
        :math:`\delta'` [-], >= 0.
    dim : int
        2 or 3 (the 2D a21, a22 of ``theory.coefficients``).
    """
    dp = non_negative("delta_prime", delta_prime)
    a21, a22 = _adiabatic_coefficients(dimension(dim))
    return a21 * dp / 10 + a22 * dp**2 / 5


def _cooling_coefficients(dim):
    """(A10, omega2) of mu2 at the adiabatic a2: (omega0, omega2) in 3D, (omega0/2, tilde-omega2) in 2D."""
    return moment_matrices(dim)[0][1, 0], (OMEGA2 if dim == 3 else OMEGA2_2D)


def _zeta_series(delta_prime, dim):
    """omega0' delta' - omega2 delta'^2: mu2 at the adiabatic a2 to second order (Eqs. zetavisco, eq:zeta0_2D_visco)."""
    omega0_d, omega2_d = _cooling_coefficients(dim)
    return omega0_d * delta_prime - omega2_d * delta_prime**2


def cooling_rate(B, delta_prime, dim=3):
    r"""Adiabatic cooling rate :math:`\zeta = \frac2d B(\omega_0\delta' - \omega_2\delta'^2)` [1/s].

    Eq. ``zetavisco`` (3D) and Eq. ``eq:zeta0_2D_visco`` (2D, where the bracket
    is :math:`\frac12\omega_0\delta' - \tilde\omega_2\delta'^2`).

    Parameters
    ----------
    B : float or array
        :math:`v_T\sigma^{d-1}g_2 n` [1/s].
    delta_prime : float or array
    dim : int
    """
    dim = dimension(dim)
    return 2 / dim * positive("B", B) * _zeta_series(non_negative("delta_prime", delta_prime), dim)


def T_dzeta_dT(B, delta_prime, dim=3):
    r""":math:`T\,\partial\zeta/\partial T`, Eq. ``eq:TdzetdT`` (B at the same temperature).

    :math:`\frac2d B(\frac35\omega_0\delta' - \frac{7}{10}\omega_2\delta'^2)`.
    """
    dim = dimension(dim)
    dp = non_negative("delta_prime", delta_prime)
    omega0_d, omega2_d = _cooling_coefficients(dim)
    return 2 / dim * positive("B", B) * (0.6 * omega0_d * dp - 0.7 * omega2_d * dp**2)


def _exp_scaled_ei(x):
    r""":math:`e^{-x}\,\mathrm{Ei}(x)` for x > 0 without overflow (asymptotic series above x = 50)."""
    x = np.asarray(x, dtype=float)
    out = np.empty_like(x)
    small = x <= 50
    out[small] = np.exp(-x[small]) * scipy.special.expi(x[small])
    xl = x[~small]
    term, total = 1 / xl, 1 / xl
    for k in range(1, 40):  # truncation error < 40!/50^41 ~ 1e-22
        term = term * k / xl
        total = total + term
    out[~small] = total
    return out


def _linear(delta, s, a2_0):
    s0 = tau0(delta)
    theta = (1 + s / s0) ** (-5 / 3)
    x = (1 + s / s0) ** (1 / 6) / (Q0 * delta)
    x0 = 1 / (Q0 * delta)
    decay = np.exp(x0 - x)  # w(0)/w(t)
    # -(12/5) w^-1 [Li(w) - Li(w0)], Li(e^x) = Ei(x); plus the relaxation of a2(0)
    a2 = -12 / 5 * (_exp_scaled_ei(x) - decay * _exp_scaled_ei(np.full_like(x, x0))) + a2_0 * decay
    return theta, a2


def _integrate(rhs, y0, s):
    sol = scipy.integrate.solve_ivp(rhs, (0.0, float(s[-1])), y0, method="LSODA", t_eval=s, rtol=1e-9, atol=1e-12)
    if not sol.success:
        raise RuntimeError(f"HCS integration failed: {sol.message}")
    return sol.y


def _moment_ode(delta, s, a_init, dim, collision_moments):
    """theta and the Sonine coefficients a = (a2[, a3]) from the moment hierarchy (module docstring).

    ``collision_moments(delta_prime, a)`` returns (mu_2, mu_4[, mu_6]).
    """
    k = collision_units(dim)
    n_a = len(a_init)
    L = sonine_moment_matrix(dim)
    L0, La = L[2 : 2 + n_a, 0], L[2 : 2 + n_a, 1 : 1 + n_a]  # <x^n> = L0 + La a, n = 2 .. n_a + 1
    n = np.arange(2, n_a + 2)

    def rhs(_, y):
        theta, a = max(y[0], 1e-300), y[1:]
        m = collision_moments(delta * (2 * theta) ** 0.1, a)
        dx_ds = k * np.sqrt(theta) * (2 * n / dim * m[0] * (L0 + La @ a) - m[1:])
        return [-2 / dim * k * theta**1.5 * m[0], *np.linalg.solve(La, dx_ds)]

    y = _integrate(rhs, [1.0, *a_init], s)
    return y[0], y[1:]


def _numerical(delta, s, a2_0, dim):
    theta, a = _moment_ode(delta, s, [a2_0], dim, lambda dp, a: (mu2(dp, a[0], dim), mu4(dp, a[0], dim)))
    return theta, a[0]


def _quadrature(law_name, n_a):
    """The moment equations with quadrature moments of ``law_name``, with a2 (n_a = 1) or a2 and a3 (2)."""

    def solve(delta, s, a2_0, a3_0, dim):
        table = MomentTable(
            restitution_law(law_name), float(delta_prime_reduced(delta)), orders=(2, 4, 6)[: n_a + 1], dim=dim
        )
        theta, a = _moment_ode(delta, s, [a2_0, a3_0][:n_a], dim, lambda dp, a: table.moments(dp, *a))
        return {"T_over_T0": theta, "a2": a[0], **({"a3": a[1]} if n_a > 1 else {})}

    return solve


def _adiabatic(delta, s, dim):
    k = collision_units(dim)

    def rhs(_, y):
        theta = max(y[0], 1e-300)
        return [-2 / dim * k * theta**1.5 * _zeta_series(delta * (2 * theta) ** 0.1, dim)]

    theta = _integrate(rhs, [1.0], s)[0]
    return theta, a2_adiabatic(delta * (2 * theta) ** 0.1, dim)


def hcs_reduced(delta, t_over_tauc0, variant="numerical", a2_0=0.0, dim=3, a3_0=0.0):
    r"""T/T0 and a2 in the homogeneous cooling state on a grid of :math:`t/\tau_c(0)`.

    Parameters
    ----------
    delta : float
        Dissipative parameter :math:`\delta = A\alpha^{2/5}(T_0/m)^{1/10}`, >= 0.
    t_over_tauc0 : array
        Increasing times in units of :math:`\tau_c(0)`, starting at 0 or later.
    variant : one of :data:`VARIANTS`
    a2_0 : float
        :math:`a_2(0)`; the adiabatic variant ignores it (it has no memory).
    dim : int
        2 or 3 ("linear" is 3D only).
    a3_0 : float
        :math:`a_3(0)`, used by ``sonine3_exact`` only (the other variants assume :math:`a_3 = 0`).

    Returns
    -------
    pandas.DataFrame
        Columns ``t_over_tauc0``, ``T_over_T0``, ``a2``; ``sonine3_exact`` adds ``a3``.

    Examples
    --------
    >>> df = hcs_reduced(0.1, [0.0, 10.0, 100.0])
    >>> [round(v, 3) for v in df["T_over_T0"]]
    [1.0, 0.525, 0.053]
    """
    delta = non_negative("delta", delta)
    a2_0 = open_interval("a2_0", a2_0, -1.0, 1.0)
    dim = dimension(dim)
    s = np.asarray(finite("t_over_tauc0", t_over_tauc0), dtype=float).ravel()
    if s.size == 0 or s[0] < 0 or np.any(np.diff(s) <= 0):
        raise ValueError(f"t_over_tauc0 must be increasing and >= 0, got {t_over_tauc0!r}")
    grid = s if s[0] == 0 else np.concatenate([[0.0], s])
    keep = slice(grid.size - s.size, None)
    spec = REGISTRY.get(variant)
    if spec is None or spec.restitution != "viscoelastic":
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    if dim not in spec.dims:
        raise ValueError(f"variant {variant!r} exists in {'D, '.join(map(str, spec.dims))}D only, got dim={dim}")
    if spec.needs_dissipation and delta == 0:
        raise ValueError(f"variant {variant!r} needs delta > 0, got 0")
    solved = spec.solve(delta, grid, a2_0, finite("a3_0", a3_0), dim)
    return pd.DataFrame({"t_over_tauc0": s, **{q: values[keep] for q, values in solved.items()}})


def homogeneous_cooling(material, n, T0, t, variant="numerical", a2_0=0.0, g2=None, dim=3):
    r"""Homogeneous cooling state in physical time.

    Parameters
    ----------
    material : theory.collision.Material
        Particles, including the dissipative constant A.
    n : float
        Number density [m^-3] (3D) or [m^-2] (2D).
    T0 : float
        Initial temperature [J].
    t : array
        Times [s], increasing, >= 0.
    variant : {"numerical", "adiabatic", "linear"}
    a2_0 : float
        Initial second Sonine coefficient.
    g2 : float, optional
        Contact value of the pair correlation; default Carnahan-Starling (3D)
        or Henderson (2D) at the packing fraction of n and the diameter.
    dim : int

    Returns
    -------
    pandas.DataFrame
        Columns ``t`` [s], ``t_over_tauc0``, ``T`` [J], ``T_over_T0``, ``a2``.
    """
    T0 = positive("T0", T0)
    tauc0 = mean_free_time(n, material.diameter, material.mass, T0, g2, dim)
    t = np.asarray(finite("t", t), dtype=float)
    df = hcs_reduced(delta_of(material, T0), t / tauc0, variant, a2_0, dim)
    df.insert(0, "t", t)
    df.insert(3, "T", df["T_over_T0"] * T0)
    return df


def applicable_variants(delta, dim=3):
    """The variants defined for ``delta`` and ``dim`` (each variant's ``dims`` and ``needs_dissipation``)."""
    return tuple(v for v in VARIANTS if dim in REGISTRY[v].dims and (delta > 0 or not REGISTRY[v].needs_dissipation))


def hcs_variants(delta, t_over_tauc0, a2_0=0.0, dim=3, a3_0=0.0):
    """Every applicable variant on one grid: ``t_over_tauc0``, ``T_over_T0_<variant>``, ``a2_<variant>``
    and ``a3_sonine3_exact``.

    Examples
    --------
    >>> list(hcs_variants(0.0, [0.0, 1.0]).columns)[:3]
    ['t_over_tauc0', 'T_over_T0_numerical', 'a2_numerical']
    """
    s = np.asarray(t_over_tauc0, dtype=float)
    columns = {"t_over_tauc0": s}
    for variant in applicable_variants(delta, dim):
        df = hcs_reduced(delta, s, variant, a2_0, dim, a3_0)
        for quantity in ("T_over_T0", "a2", "a3"):
            if quantity in df:
                columns[f"{quantity}_{variant}"] = df[quantity].to_numpy()
    return pd.DataFrame(columns)


def van_noije_ernst_a2(epsilon, dim=3):
    r"""First-Sonine a2 of the HCS for constant restitution.

    .. math::
        a_2 = \frac{16(1-\varepsilon)(1-2\varepsilon^2)}
                   {9 + 24d - \varepsilon(41 - 8d) + 30\varepsilon^2(1-\varepsilon)}

    T. P. C. van Noije and M. H. Ernst, "Velocity distributions in homogeneous granular fluids: the
    free and the heated case", Granular Matter 1, 57 (1998).  It is the linearised
    :math:`(d+2)\mu_2(1+a_2) = \mu_4` (Eq. ``eq:eqa2adiab`` with constant epsilon; tested against the
    quadrature moments of ``theory.collision_quadrature``).

    Parameters
    ----------
    epsilon : float
        Restitution coefficient, in [0, 1].
    dim : int

    Examples
    --------
    >>> round(van_noije_ernst_a2(0.9), 5)
    -0.01456
    """
    e = finite("epsilon", epsilon)
    d = dimension(dim)
    return 16 * (1 - e) * (1 - 2 * e**2) / (9 + 24 * d - e * (41 - 8 * d) + 30 * e**2 * (1 - e))


def constant_restitution_variants(epsilon, t_over_tauc0, a2_0=0.0, dim=3):
    r"""The constant-restitution gas on one grid: ``T_over_T0_<v>``, ``a2_<v>`` for :data:`CONSTANT_VARIANTS`.

    ``haff``: Haff's law with the a2 correction, :math:`T/T_0 = (1 + s/s_H)^{-2}`,
    :math:`1/s_H = \frac1d k\mu_2` with :math:`\mu_2` of the van Noije-Ernst a2 (:func:`van_noije_ernst_a2`,
    P. K. Haff, J. Fluid Mech. 134, 401 (1983)) and :math:`k = B(0)\tau_c(0)`; a2 constant.
    ``sonine_constant``: the moment equations (module docstring) with the exact quadrature moments of the
    constant law, from ``a2_0``.
    """
    law = ConstantLaw(epsilon)
    s = np.asarray(finite("t_over_tauc0", t_over_tauc0), dtype=float)
    a2 = van_noije_ernst_a2(epsilon, dim)
    table = MomentTable(law, 0.0, orders=(2, 4), dim=dim)
    mu2_haff = table.moments(0.0, a2)[0]
    k = collision_units(dim)
    grid = s if s[0] == 0 else np.concatenate([[0.0], s])
    theta, a = _moment_ode(0.0, grid, [a2_0], dim, lambda dp, a: table.moments(dp, *a))
    keep = slice(grid.size - s.size, None)
    return pd.DataFrame(
        {
            "t_over_tauc0": s,
            "T_over_T0_haff": (1 + s * k * mu2_haff / dim) ** -2.0,
            "a2_haff": np.full(s.size, a2),
            "T_over_T0_sonine_constant": theta[keep],
            "a2_sonine_constant": a[0][keep],
        }
    )


@dataclass(frozen=True)
class Variant:
    """A theory of the homogeneous cooling state: its solver, where it is defined, and how figures draw it.

    ``solve(delta, s, a2_0, a3_0, dim)``: {"T_over_T0", "a2"[, "a3"]: arrays on the grid s (from 0)} for a
    viscoelastic variant; a constant-restitution variant is solved with its partners by
    :func:`constant_restitution_variants`.  ``style``: the (matplotlib colour, line style) of its curves;
    ``evolution_figure``: drawn in the time-evolution figure (the others are in the attribution figure)."""

    label: str
    style: tuple[str, str]
    solve: Callable | None = None
    dims: tuple[int, ...] = (2, 3)
    needs_dissipation: bool = False
    restitution: str = "viscoelastic"
    evolution_figure: bool = False

    def __post_init__(self):
        if not (isinstance(self.style, tuple) and len(self.style) == 2 and all(self.style)):
            raise ValueError(f"a variant needs a figure style (colour, line style), got {self.style!r}")
        if self.restitution == "viscoelastic" and self.solve is None:
            raise ValueError(f"the viscoelastic variant {self.label!r} needs a solver")


def _pair(solver):
    def solve(delta, s, a2_0, a3_0, dim):
        theta, a2 = solver(delta, s, a2_0, dim)
        return {"T_over_T0": theta, "a2": a2}

    return solve


#: Every theory variant, the one place a variant is added (tests/theory/test_hcs.py checks each is solved,
#: styled and listed).  The paper's three descriptions, the moment equations with quadrature moments, and
#: the constant-restitution gas of the control (Haff's law with the first-Sonine a2; the moment equations
#: with the constant law's quadrature moments).
REGISTRY = {
    "numerical": Variant("ODE (numerical)", ("k", "-"), _pair(_numerical), evolution_figure=True),
    "adiabatic": Variant(
        "adiabatic", ("C0", "--"), _pair(lambda delta, s, a2_0, dim: _adiabatic(delta, s, dim)), evolution_figure=True
    ),
    "linear": Variant(
        "linear theory",
        ("C3", "-."),
        _pair(lambda delta, s, a2_0, dim: _linear(delta, s, a2_0)),
        dims=(3,),  # Eqs. T(t)del1-eq:defwt
        needs_dissipation=True,
        evolution_figure=True,
    ),
    "sonine_exact": Variant("moments by quadrature, exact eps", ("C2", "-"), _quadrature("exact", 1)),
    "sonine_series": Variant("moments by quadrature, series eps", ("C1", "--"), _quadrature("series", 1)),
    "sonine3_exact": Variant("quadrature with a2, a3, exact eps", ("C4", ":"), _quadrature("exact", 2)),
    "haff": Variant("Haff's law, van Noije-Ernst a2", ("C0", "--"), restitution="constant", evolution_figure=True),
    "sonine_constant": Variant(
        "moments by quadrature, constant eps", ("k", "-"), restitution="constant", evolution_figure=True
    ),
}
VARIANTS = tuple(name for name, v in REGISTRY.items() if v.restitution == "viscoelastic")
CONSTANT_VARIANTS = tuple(name for name, v in REGISTRY.items() if v.restitution == "constant")
