r"""Collisions of viscoelastic spheres: material constants, restitution, contact time.

The force between two viscoelastic spheres pressed together by :math:`\xi` is
:math:`F = \rho_H\,(\xi^{3/2} + \tfrac32 A\,\xi^{1/2}\dot\xi)` with
:math:`\rho_H = \tfrac23 Y\sqrt{R^{\rm eff}}/(1-\nu^2)`.  Its restitution
coefficient depends on the normal impact speed :math:`g` only through
:math:`x = A\alpha^{2/5}g^{1/5}`, with :math:`\alpha = (3/2)^{3/2} Y
\sqrt{R^{\rm eff}}/(m^{\rm eff}(1-\nu^2)) = (3/2)^{5/2}\rho_H/m^{\rm eff}`.

All functions take SI values: Y [Pa], density [kg/m^3], diameter [m],
A [s], speeds [m/s], temperatures as energies [J] (:math:`k_B = 1`).
"""

from dataclasses import dataclass
from functools import cached_property
from math import gamma, pi, sqrt

import numpy as np
import scipy  # its submodules load when first used: SciPy costs only the jobs that need it

from ._checks import dimension, non_negative, open_interval, positive
from .coefficients import C1

__all__ = [
    "DELTA_MAX",
    "Material",
    "epsilon_series",
    "series_epsilon",
    "epsilon_exact",
    "hertz_contact_time",
    "collision_duration_exact",
    "contact_energy_time",
    "oblique_restitution",
    "oblique_loss_ratio",
    "hertz_model_damping",
    "hertz_model_restitution",
    "delta",
    "delta_prime",
    "delta_prime_reduced",
    "dissipation_for_delta",
    "thermal_speed",
    "temperature_from_thermal_speed",
]

#: The largest delta the package is meant for (the workflow's cases and the CLI refuse more): epsilon at the
#: thermal speed is then 0.50, a strongly inelastic gas far outside the expansion the paper makes.
DELTA_MAX = 0.6


@dataclass(frozen=True)
class Material:
    r"""Identical viscoelastic spheres.

    Parameters
    ----------
    youngs_modulus : float
        Y [Pa], > 0.
    poisson_ratio : float
        :math:`\nu` [-], in (-1, 0.5).
    density : float
        [kg/m^3], > 0.
    diameter : float
        :math:`\sigma = 2R` [m], > 0.
    A : float
        Dissipative constant [s], >= 0 (Eq. ``epsilon``; A = 0 is elastic).

    Examples
    --------
    >>> glass = Material(63e9, 0.23, 2500.0, 1e-3, 1e-7)
    >>> round(glass.mass * 1e6, 4)  # mg
    1.309
    """

    youngs_modulus: float
    poisson_ratio: float
    density: float
    diameter: float
    A: float = 0.0

    def __post_init__(self):
        for name in ("youngs_modulus", "poisson_ratio", "density", "diameter", "A"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
                raise ValueError(f"{name} must be a real number, got {value!r}")
        positive("youngs_modulus", self.youngs_modulus)
        open_interval("poisson_ratio", self.poisson_ratio, -1.0, 0.5)
        positive("density", self.density)
        positive("diameter", self.diameter)
        non_negative("A", self.A)

    @property
    def radius(self):
        return self.diameter / 2

    @property
    def mass(self):
        """Particle mass m [kg]."""
        return self.density * pi * self.diameter**3 / 6

    @property
    def effective_mass(self):
        """:math:`m^{\\rm eff} = m/2` [kg]."""
        return self.mass / 2

    @property
    def effective_radius(self):
        """:math:`R^{\\rm eff} = R/2` [m]."""
        return self.radius / 2

    @property
    def rho_hertz(self):
        r""":math:`\rho_H = \frac23 Y\sqrt{R^{\rm eff}}/(1-\nu^2)` [N/m^{3/2}]."""
        return 2 / 3 * self.youngs_modulus * sqrt(self.effective_radius) / (1 - self.poisson_ratio**2)

    @cached_property
    def alpha(self):
        r""":math:`\alpha = (3/2)^{3/2} Y\sqrt{R^{\rm eff}}/(m^{\rm eff}(1-\nu^2))` [m^{-1/2} s^{-2}].

        Defined after Eq. ``eq:gdef``.
        """
        return (
            1.5**1.5
            * self.youngs_modulus
            * sqrt(self.effective_radius)
            / (self.effective_mass * (1 - self.poisson_ratio**2))
        )

    def with_A(self, A):
        """The same material with another dissipative constant."""
        return Material(self.youngs_modulus, self.poisson_ratio, self.density, self.diameter, A)


def _impact_parameter(material, g):
    return material.A * material.alpha**0.4 * np.asarray(g, dtype=float) ** 0.2


def epsilon_series(g, material):
    r"""Restitution coefficient to second order, Eq. ``epsilon``.

    .. math:: \varepsilon = 1 - C_1 A\alpha^{2/5} g^{1/5} + \tfrac35 C_1^2 A^2\alpha^{4/5} g^{2/5}

    Parameters
    ----------
    g : float or array
        Normal impact speed [m/s], > 0.
    material : Material

    Examples
    --------
    >>> m = Material(1e9, 0.3, 2500.0, 0.01, 1e-6)
    >>> round(float(epsilon_series(1.0, m)), 4)
    0.9663
    """
    return series_epsilon(_impact_parameter(material, positive("g", g)))


def series_epsilon(x):
    r"""The paper's second-order series :math:`\varepsilon = 1 - C_1 x + \frac35 C_1^2 x^2`, Eq. ``epsilon``,
    at :math:`x = A\alpha^{2/5}g^{1/5}` (plain arithmetic: scalars, arrays, and numba-compiled code).

    Examples
    --------
    >>> round(float(series_epsilon(0.5)), 6)
    0.622842
    """
    return 1 - C1 * x + 0.6 * (C1 * x) ** 2


def _epsilon_reduced(b, c=0.0, s=0.0, hertz_model=False):
    """Exact restitution, reduced duration and reduced integral of x^(5/2) over the contact of
    x'' = -(x^1.5 + 1.5 b x^0.5 x') - c / (1 - s x)^3, x(0)=0, x'(0)=1 (b = (2/3) A alpha^0.4 g^0.2): a head-on
    collision, and with c > 0 an oblique one, whose turning normal adds the centrifugal push
    (:func:`oblique_restitution`).  ``hertz_model``: LIGGGHTS's constant-restitution damping b x^0.25 x'
    instead (:func:`hertz_model_damping`)."""

    def rhs(_, y):
        x = max(y[0], 0.0)
        damping = b * np.sqrt(np.sqrt(x)) if hertz_model else 1.5 * b * np.sqrt(x)
        return [y[1], -(x**1.5 + damping * y[1]) - c / (1 - s * y[0]) ** 3, x**2.5]

    def separated(_, y):
        return y[0]

    separated.terminal, separated.direction = True, -1
    sol = scipy.integrate.solve_ivp(
        rhs, (0.0, 50.0), [0.0, 1.0, 0.0], method="DOP853", events=separated, rtol=1e-12, atol=1e-14
    )
    if not sol.t_events[0].size:
        raise RuntimeError(f"collision did not end (reduced damping b={b}, centrifugal c={c})")
    return -sol.y_events[0][0][1], sol.t_events[0][0], sol.y_events[0][0][2]


def hertz_model_damping(epsilon):
    r"""The reduced damping :math:`b` of LIGGGHTS's ``model hertz`` asked for the restitution ``epsilon``
    (``coefficientRestitution``; Tsuji et al., Powder Technol. 71, 239 (1992)).  It damps with
    :math:`2\sqrt{5/6}\,|\beta|\sqrt{2Y^*\sqrt{R^*\xi}\,m^*}\,\dot\xi`,
    :math:`\beta = \ln\varepsilon/\sqrt{\ln^2\varepsilon + \pi^2}`, :math:`Y^* = Y/(2(1-\nu^2))`
    (normal_model_hertz.h), so that in the units of :func:`_epsilon_reduced` the overlap obeys
    :math:`x'' = -x^{3/2} - \sqrt5\,|\beta|\,x^{1/4}x'`, the same equation at every material and impact
    speed."""
    epsilon = open_interval("epsilon", epsilon, 0.0, 1.0)
    log = np.log(epsilon)
    return sqrt(5) * abs(log) / np.hypot(log, pi)


def hertz_model_restitution(epsilon):
    """The head-on restitution of LIGGGHTS's ``model hertz`` asked for ``epsilon``, integrated as
    :func:`epsilon_exact` is (the force may turn attractive at the end of the contact, as with ``limitForce
    off``): ``epsilon`` itself, to the integration's 1e-10.  (LIGGGHTS converges to it as dt -> 0; at 50 steps
    per collision a contact that begins on a step gives 0.90054 for 0.9, and the mean over where in a step it
    begins is 3e-5 above 0.9.)

    >>> round(float(hertz_model_restitution(0.9)), 9)
    0.9
    """
    return _hertz_model_collision(epsilon)[0]


def _hertz_model_collision(epsilon):
    """:func:`_epsilon_reduced` of LIGGGHTS's model hertz head-on: one reduced collision for every speed."""
    return _epsilon_reduced(hertz_model_damping(epsilon), hertz_model=True)


#: The largest reduced damping whose head-on collision the model integrates: up to b = 5 (epsilon = 2e-4) the
#: spheres separate within the integration's horizon; beyond b of about 6 they practically stick.
B_MAX = 5.0


def _reduced_damping(material, g):
    # in units xi* = (m_eff g^2 / rho_H)^(2/5), t* = xi*/g the damping is b = A (rho_H/m_eff)^(2/5) g^(1/5)
    return material.A * (material.rho_hertz / material.effective_mass) ** 0.4 * np.asarray(g, dtype=float) ** 0.2


def _checked_damping(material, g):
    """The reduced damping of each speed, refused (quickly, before any integration) beyond :data:`B_MAX`."""
    b = np.atleast_1d(_reduced_damping(material, g))
    if np.any(b > B_MAX):
        fastest = float(np.max(g))
        limit = (B_MAX / (material.A * (material.rho_hertz / material.effective_mass) ** 0.4)) ** 5
        raise ValueError(
            f"g = {fastest!r} m/s is beyond the viscoelastic model's range for this material: its reduced damping "
            f"{float(np.max(b)):.3g} exceeds {B_MAX} (epsilon below 2e-4, the spheres practically stick); the model "
            f"resolves impact speeds up to {limit:.3g} m/s"
        )
    return b


def epsilon_exact(g, material):
    r"""Exact restitution coefficient of the viscoelastic force law.

    Integrates one head-on collision
    :math:`m^{\rm eff}\ddot\xi = -\rho_H(\xi^{3/2} + \tfrac32 A\xi^{1/2}\dot\xi)`
    from :math:`\xi=0, \dot\xi=g` until :math:`\xi` returns to 0 (the force may
    turn slightly attractive at the end, as in LIGGGHTS with ``limitForce off``),
    and returns :math:`-\dot\xi/g` there.  Its expansion in
    :math:`A\alpha^{2/5}g^{1/5}` is Eq. ``epsilon``.

    Parameters
    ----------
    g : float or array
        Normal impact speed [m/s], > 0.
    material : Material

    Returns
    -------
    float or ndarray
        Restitution coefficient [-].

    Examples
    --------
    >>> m = Material(1e9, 0.3, 2500.0, 0.01, 1e-6)
    >>> round(float(epsilon_exact(1.0, m)), 4)
    0.9662
    """
    return _head_on(g, material, 0)


def collision_duration_exact(g, material):
    """Exact duration of a viscoelastic head-on collision at normal speed ``g`` [s].

    The same ODE as :func:`epsilon_exact`.
    """
    scale = (material.effective_mass / material.rho_hertz) ** 0.4 * np.asarray(positive("g", g)) ** -0.2
    return _head_on(g, material, 1) * scale


def contact_energy_time(g, material, epsilon=None):
    r"""The elastic energy of a head-on collision at normal speed ``g``, integrated over its contact [J s]:
    :math:`\int V\,dt`, :math:`V = \tfrac25\rho_H\xi^{5/2}` (Hertz; not in the paper), for the viscoelastic
    law, or with ``epsilon`` for LIGGGHTS's ``model hertz`` asked for that constant restitution
    (:func:`hertz_model_damping`).  A gas of collision rate :math:`\nu` per particle holds
    :math:`\tfrac\nu2\langle\int V dt\rangle` per particle in its contacts.  Elastic limit, by the virial
    theorem of the :math:`\xi^{5/2}` potential over the contact (:math:`\xi\dot\xi` vanishes at both ends):
    :math:`\langle V\rangle = \tfrac49\cdot\tfrac12 m^{\rm eff}g^2` over :func:`hertz_contact_time`.

    >>> m = Material(1e9, 0.3, 2500.0, 0.01)
    >>> ratio = contact_energy_time(1.0, m) / (4 / 9 * 0.5 * m.effective_mass * hertz_contact_time(1.0, m))
    >>> round(float(ratio), 9)
    1.0
    """
    g = np.asarray(positive("g", g), dtype=float)
    scale = (material.effective_mass / material.rho_hertz) ** 0.4 * g**-0.2  # t* = xi*/g
    if epsilon is None:
        reduced = _head_on(g, material, 2)
    else:  # the same reduced collision at every speed
        reduced = _hertz_model_collision(epsilon)[2]
    return 0.4 * material.effective_mass * g**2 * scale * reduced


def _head_on(g, material, which):
    """Restitution (which=0), reduced duration (1) or reduced integral of x^(5/2) (2) for each impact speed, one
    ODE per distinct speed."""
    g = positive("g", g)
    b = _checked_damping(material, g)
    unique, inverse = np.unique(b, return_inverse=True)
    out = np.array([_epsilon_reduced(value)[which] for value in unique])[inverse]
    return float(out[0]) if np.ndim(g) == 0 else out.reshape(np.shape(g))


def oblique_restitution(g_n, g_t, material, epsilon=None):
    r"""Normal restitution of a frictionless oblique collision of finite duration.

    The pair's relative motion in a central force: with angular momentum :math:`\ell = \sigma g_t`
    conserved, the overlap obeys :math:`\ddot\xi = -F(\xi,\dot\xi)/m^{\rm eff} - \ell^2/(\sigma-\xi)^3`,
    the contact force and the centrifugal push of the turning normal, from
    :math:`\xi = 0, \dot\xi = g_n` until :math:`\xi` returns to 0.  Since the tangential speed is the same at
    both ends (:math:`\ell` at distance :math:`\sigma`), the collision removes
    :math:`(m/4)g_n^2(1-\varepsilon^2)`.  The push lowers the compression and so the damping: ε rises above
    the head-on value by a relative amount of the order of :math:`(g_t/g_n)^2\,\xi_{\max}/\sigma`, which
    vanishes for hard spheres.

    Parameters
    ----------
    g_n, g_t : float
        Normal and tangential relative speed at contact [m/s], g_n > 0.
    material : Material
    epsilon : float, optional
        The force: the viscoelastic law of :func:`epsilon_exact` (default), or LIGGGHTS's ``model hertz`` asked
        for this constant restitution (:func:`hertz_model_damping`; the material's A is then not used).
    """
    g_n, g_t = positive("g_n", g_n), non_negative("g_t", g_t)
    hertz_model = epsilon is not None
    b = hertz_model_damping(epsilon) if hertz_model else float(_checked_damping(material, g_n)[0])
    scale = (material.effective_mass * g_n**2 / material.rho_hertz) ** 0.4  # xi* of the reduced units
    s = scale / material.diameter
    return _epsilon_reduced(b, (g_t / g_n) ** 2 * s, s, hertz_model)[0]


def oblique_loss_ratio(T, material, dim=3, nodes=8, epsilon=None):
    r"""The energy frictionless collisions of finite duration remove at temperature T [J], over what head-on
    collisions at the same normal speeds remove, averaged over molecular chaos's collisions: Maxwell
    velocities, the relative speed v weighted by :math:`v^{d}e^{-mv^2/4T}` (its distribution times the flux),
    the impact parameter uniform in :math:`(b/\sigma)^{d-1}`, :math:`g_n = v\sqrt{1-b^2/\sigma^2}`.  Gauss
    quadrature with ``nodes`` points in each (8 agree with 16 to 4e-6 at the default study's delta = 0.3).
    ``dim`` = 2: spheres confined to a plane (the paper's Section VI).  ``epsilon``: LIGGGHTS's constant-
    restitution contact instead of the viscoelastic one (:func:`oblique_restitution`)."""
    if epsilon is None and material.A == 0:
        raise ValueError("oblique_loss_ratio: the material is elastic (A = 0): its collisions remove no energy")
    x, wx = scipy.special.roots_genlaguerre(nodes, (dimension(dim) - 1) / 2)  # x = m v^2 / (4 T)
    u, wu = scipy.special.roots_legendre(nodes)
    u, wu = (u + 1) / 2, wu / 2  # (b / sigma)^(d - 1) on [0, 1]
    b2 = u ** (2 / (dim - 1))
    v = np.sqrt(4 * positive("T", T) / material.mass * x)
    constant = hertz_model_restitution(epsilon) if epsilon is not None else None  # head-on, at every g_n
    oblique = head_on = 0.0
    for v_k, w_k in zip(v, wx, strict=True):
        for b2_j, w_j in zip(b2, wu, strict=True):
            g_n, g_t = v_k * np.sqrt(1 - b2_j), v_k * np.sqrt(b2_j)
            weight = w_k * w_j * g_n**2
            oblique += weight * (1 - oblique_restitution(g_n, g_t, material, epsilon) ** 2)
            head_on += weight * (1 - (epsilon_exact(g_n, material) if constant is None else constant) ** 2)
    return float(oblique / head_on)


def hertz_contact_time(g, material):
    r"""Duration of an elastic Hertz collision at normal impact speed ``g``.

    .. math:: t_H = \frac45 B\!\left(\tfrac25,\tfrac12\right)
              \left(\frac{5 m^{\rm eff}}{4\rho_H}\right)^{2/5} g^{-1/5}
              \approx 3.218\,(m^{\rm eff}/\rho_H)^{2/5} g^{-1/5}

    Parameters
    ----------
    g : float or array
        Impact speed [m/s], > 0.
    material : Material

    Returns
    -------
    float or ndarray
        [s]

    Examples
    --------
    >>> m = Material(1e9, 0.3, 2500.0, 0.01)
    >>> round(hertz_contact_time(1.0, m) * 1e6, 2)  # microseconds
    161.59
    """
    g = positive("g", g)
    beta = gamma(0.4) * gamma(0.5) / gamma(0.9)
    return 0.8 * beta * (1.25 * material.effective_mass / material.rho_hertz) ** 0.4 * g**-0.2


def thermal_speed(T, mass):
    r""":math:`v_T = \sqrt{2T/m}` [m/s] for temperature T [J], Eq. ``deftemp1``."""
    return np.sqrt(2 * positive("T", T) / positive("mass", mass))


def temperature_from_thermal_speed(v_T, mass):
    """Temperature T = m v_T^2 / 2 [J] for thermal speed v_T [m/s]."""
    return positive("mass", mass) * positive("v_T", v_T) ** 2 / 2


def delta(material, T0):
    r"""Dissipative parameter :math:`\delta = A\alpha^{2/5}(T_0/m)^{1/10}`, Eq. ``deltaprime``.

    The paper writes :math:`T_0^{1/10}` with m = 1; in SI units the temperature
    enters as :math:`T_0/m` (erratum E8).  Note :math:`\delta'(t=0) = 2^{1/10}\delta`.

    Parameters
    ----------
    material : Material
    T0 : float
        Initial temperature [J], > 0.

    Examples
    --------
    >>> m = Material(1e9, 0.3, 2500.0, 0.01, 1e-6)
    >>> T0 = temperature_from_thermal_speed(1.0, m.mass)
    >>> round(delta(m, T0), 4)
    0.0279
    """
    T0 = positive("T0", T0)
    return material.A * material.alpha**0.4 * (T0 / material.mass) ** 0.1


def delta_prime(material, T):
    r"""Time-dependent dissipative parameter :math:`\delta' = A\alpha^{2/5}(2T/m)^{1/10}`, Eq. ``deltaprime``.

    Equal to :math:`\delta\,(2T/T_0)^{1/10}`, i.e. :math:`A\alpha^{2/5}v_T^{1/5}`.

    Parameters
    ----------
    material : Material
        Including the dissipative constant A.
    T : float or array
        Temperature [J], > 0.

    Returns
    -------
    float or ndarray
        :math:`\delta'` [-].
    """
    T = positive("T", T)
    return material.A * material.alpha**0.4 * (2 * T / material.mass) ** 0.1


def delta_prime_reduced(delta, T_over_T0=1.0):
    r""":math:`\delta'(T) = 2^{1/10}\delta\,(T/T_0)^{1/10}` from the dissipative parameter :math:`\delta`
    at :math:`T_0`, Eq. ``deltaprime`` (:math:`\delta'(0) = 2^{1/10}\delta`): the reduced-unit form of
    :func:`delta_prime`.

    Examples
    --------
    >>> round(float(delta_prime_reduced(0.1)), 6)
    0.107177
    """
    return non_negative("delta", delta) * 2**0.1 * np.asarray(positive("T_over_T0", T_over_T0)) ** 0.1


def dissipation_for_delta(target_delta, material, T0):
    r"""The constant A [s] that gives dissipative parameter ``target_delta`` at temperature ``T0``.

    Inverts :math:`\delta = A\alpha^{2/5}(T_0/m)^{1/10}` (Eq. ``deltaprime``);
    the A already in ``material`` is ignored.

    Examples
    --------
    >>> m = Material(1e9, 0.3, 2500.0, 0.01)
    >>> T0 = temperature_from_thermal_speed(1.0, m.mass)
    >>> A = dissipation_for_delta(0.1, m, T0)
    >>> round(delta(m.with_A(A), T0), 12)
    0.1
    """
    target_delta = non_negative("delta", target_delta)
    T0 = positive("T0", T0)
    return target_delta / (material.alpha**0.4 * (T0 / material.mass) ** 0.1)
