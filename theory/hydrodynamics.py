r"""Linear (fluctuating) hydrodynamics of the homogeneous cooling state in a periodic box.

The gas cools, :math:`dT/dt = -\zeta T`, and each Fourier mode :math:`\vec k = 2\pi\vec n/L` of its fields
relaxes by the Navier-Stokes equations with the paper's transport coefficients (Table I,
Eqs. ``etexpvisco1``-``eq:zetax``; 2D: ``eq:eta_2D_visco``-``eq:zeta0_2D_visco``) at the instantaneous
:math:`T`.  Velocities are measured in the thermal speed :math:`\sqrt{T/m}` of that instant, so a mode that
decays slower than the gas cools grows.  Per mode (a dot is :math:`d/dt`, :math:`c = \sqrt{T/m}`):

* **shear** (d - 1 transverse components :math:`\hat u_\perp`):
  :math:`\dot{\hat u}_\perp = (\zeta/2 - \nu k^2)\hat u_\perp`, :math:`\nu = \eta/(nm)`;
* **longitudinal** (density :math:`\rho = \delta n/n`, velocity :math:`\hat w`, temperature
  :math:`\theta = \delta T/T`; :math:`u_\parallel = i c\hat w`):

  .. math::
      \dot\rho &= kc\,\hat w, \\
      \dot{\hat w} &= -kc\,[(Z + \phi Z_\phi)\rho + Z\theta] + (\zeta/2 - \nu_l k^2)\hat w, \\
      \dot\theta &= \tfrac2d Z kc\,\hat w - D_T k^2\theta - D_0\tilde\mu k^2\rho
          - \zeta(a_n\rho + a_T\theta),

  with the pressure :math:`p = nTZ`, :math:`Z = 1 + 2^{d-2}(1+\alpha)\phi g_2`, the longitudinal viscosity
  :math:`\nu_l = 2(d-1)\nu/d` (no bulk viscosity), the heat diffusivity :math:`D_T = 2\kappa/(dn)`, the heat
  flux along the density gradient :math:`\mu = (\kappa_0T/n)\tilde\mu` (:math:`D_0 = 2\kappa_0/(dn)`), and the
  local cooling rate's response to density and temperature, :math:`a_n = \partial\ln\zeta/\partial\ln n =
  1 + \partial\ln g_2/\partial\ln\phi`, :math:`a_T = \partial\ln\zeta/\partial\ln T`.

**Stability.**  A mode grows while the largest real part of its rates is positive: the shear mode for
:math:`k < k_c = \sqrt{\zeta/(2\nu)}`, the longitudinal (clustering) mode below its own :math:`k_c`.  For a
constant restitution both :math:`\zeta` and :math:`\nu` scale as :math:`\sqrt T`, so :math:`k_c` is fixed; for
viscoelastic particles :math:`\zeta/\nu \propto \delta'(T)` falls as the gas cools, the critical size
:math:`L_c = 2\pi/k_c` grows, and a box just above :math:`L_c(0)` becomes stable again at :math:`T^*`
(:func:`restabilisation`).

**Fluctuations.**  The second moments :math:`C = N\langle XX^\dagger\rangle` of each mode obey
:math:`\dot C = MC + CM^T + Q` (M the matrix above).  The noise Q is the fluctuation-dissipation value at
the instantaneous T: it keeps the elastic gas at equipartition, :math:`C = \mathrm{diag}(S, 1, 2/d)` with S
the elastic structure factor at k -> 0 (:math:`1/\partial(\phi Z)/\partial\phi`) and 1 per velocity
component, and it is :math:`2\nu k^2`, :math:`2\nu_l k^2` and :math:`2D_Tk^2\cdot 2/d` on the diagonal.  This
assumes that the random stresses and heat fluxes of a granular gas are those of an elastic gas at its
temperature (white, Gaussian, no noise from the dissipation itself); the DSMC in the box
(:mod:`theory.dsmc_box`) carries whatever noise the Boltzmann gas really has, and is the test of it.  The
excess over equipartition of a velocity component, :math:`C - 1`, is what the Fourier shells measure
(:mod:`theory.fourier_shells`).

**Coefficients** (``coefficients``): ``"table_I"``, the paper's expansion in :math:`\delta'` (cooling rate Eq.
``zetavisco``); ``"first_sonine"``, the first-Sonine values without it
(:func:`theory.transport_quadrature.first_sonine`, the cooling rate :math:`\mu_2` at the adiabatic :math:`a_2`
by quadrature); ``"dilute_elastic"``, the elastic dilute viscosity with the first-Sonine cooling rate (the
homogeneity guard's estimate, which errs on the unstable side: every correction here raises :math:`\nu`; Table
I's cooling rate is 23 % below the first-Sonine one at :math:`\delta = 0.3`). A constant restitution takes the
first-Sonine dilute :math:`\eta(\alpha)` and Haff's cooling rate at the van Noije-Ernst :math:`a_2`; its
longitudinal modes are not given (the paper's :math:`\kappa`, :math:`\mu` are the viscoelastic law's). Dense
gas: the viscosity carries Enskog's factor (:func:`theory.transport.enskog_viscosity_factor` at the
cooling-equivalent restitution), the heat diffusivity only its leading :math:`1/g_2` (the collisional transfer
of heat, :math:`O(\phi)`, is left out), the pressure :math:`Z` above.

Units as in :mod:`theory.dsmc`: m = 1, :math:`v_T(0) = \sqrt{2T_0/m} = 1`, time in :math:`\tau_c(0)` (with
the gas's contact value), lengths in :math:`\ell_0 = v_T(0)\tau_c(0)`.
"""

from dataclasses import dataclass
from functools import cached_property, lru_cache
from math import pi, sqrt

import numpy as np
import pandas as pd
import scipy  # its submodules load when first used: SciPy costs only the jobs that need it

from ._checks import dimension, open_interval, positive
from .collision import delta_prime_reduced
from .collision_quadrature import MomentTable
from .fourier_shells import SHELLS, modes
from .hcs import cooling_rate, van_noije_ernst_a2
from .laws import ConstantLaw, ExactLaw
from .structure import carnahan_starling, collision_units, henderson
from .transport import cooling_equivalent_restitution, elastic_units, enskog_viscosity_factor, reduced_coefficient
from .transport_quadrature import adiabatic_a2_of, first_sonine

__all__ = [
    "COEFFICIENTS",
    "CoolingGas",
    "box_edge",
    "wavenumbers",
    "shear_rate",
    "rates",
    "longitudinal_matrix",
    "growth_rate",
    "critical_wavenumber",
    "critical_size",
    "restabilisation",
    "restabilisation_time",
    "shear_amplitude",
    "scaled_time",
    "mode_excess",
    "shell_excess",
]

COEFFICIENTS = ("table_I", "first_sonine", "dilute_elastic")
#: Elastic first-Sonine eta0 / (n m v_T^2 tau_c) and kappa0 / (n v_T^2 tau_c) of a gas with g2 = 1.
_ELASTIC_UNITS = {d: elastic_units(d) for d in (2, 3)}
_STEP = 1e-4  # relative step of the numerical logarithmic derivatives


def _contact_value(phi, dim):
    return carnahan_starling(phi) if dim == 3 else henderson(phi)


@dataclass(frozen=True)
class CoolingGas:
    """A homogeneous cooling gas: dimension, packing fraction, and either ``delta`` (viscoelastic, the
    paper's delta) or ``epsilon`` (constant restitution).  ``g2``: the contact value (default
    Carnahan-Starling, Henderson in 2D)."""

    dim: int
    packing_fraction: float
    delta: float | None = None
    epsilon: float | None = None
    coefficients: str = "table_I"
    g2: float | None = None

    def __post_init__(self):
        dimension(self.dim)
        open_interval("packing_fraction", self.packing_fraction, 0.0, 1.0)
        if (self.delta is None) == (self.epsilon is None):
            raise ValueError(
                f"give delta or epsilon, not both or neither: delta={self.delta!r}, epsilon={self.epsilon!r}"
            )
        if self.delta is not None and not 0 <= self.delta <= 0.6:
            raise ValueError(f"delta must lie in [0, 0.6], got {self.delta!r}")
        if self.epsilon is not None and not 0 < self.epsilon <= 1:
            raise ValueError(f"epsilon must lie in (0, 1], got {self.epsilon!r}")
        if self.coefficients not in COEFFICIENTS:
            raise ValueError(f"coefficients must be one of {COEFFICIENTS}, got {self.coefficients!r}")
        if self.g2 is not None:
            positive("g2", self.g2)

    @cached_property
    def contact(self):
        return _contact_value(self.packing_fraction, self.dim) if self.g2 is None else self.g2

    @property
    def viscoelastic(self):
        return self.delta is not None

    def delta_prime(self, theta):
        return delta_prime_reduced(self.delta, theta) if self.viscoelastic else 0.0

    def restitution(self, theta):
        """The restitution that dissipates as the gas does at T/T0 = theta."""
        if not self.viscoelastic:
            return self.epsilon
        return cooling_equivalent_restitution(self.delta_prime(theta))

    @cached_property
    def _constant_mu2(self):
        if self.epsilon == 1:  # no loss: exactly 0, where the quadrature leaves roundoff of either sign
            return 0.0
        law = ConstantLaw(self.epsilon)
        return MomentTable(law, 0.0, orders=(2, 4), dim=self.dim).moments(
            0.0, van_noije_ernst_a2(self.epsilon, self.dim)
        )[0]

    @cached_property
    def _exact_moments(self):
        """The exact law's mu_2 and mu_4 matrices tabulated up to delta'(T0) (the gas only cools)."""
        return MomentTable(ExactLaw(), self.delta_prime(1.0), orders=(2, 4), dim=self.dim)

    def cooling_rate(self, theta):
        r""":math:`\zeta\tau_c(0)` at T/T0 = theta (Eq. ``zetavisco``; first Sonine: :math:`\frac2d B\mu_2`)."""
        B = collision_units(self.dim) * sqrt(theta)
        if not self.viscoelastic:
            return 2 / self.dim * B * self._constant_mu2
        dp = self.delta_prime(theta)
        if self.coefficients in ("first_sonine", "dilute_elastic") and dp > 0:
            M2, M4 = self._exact_moments.basis(dp)
            a2 = adiabatic_a2_of(M2, M4, self.dim)
            return 2 / self.dim * B * float(np.array([1.0, a2, 0.0]) @ M2 @ np.array([1.0, a2, 0.0]))
        return float(cooling_rate(B, dp, self.dim))

    def _reduced(self, name, theta):
        if self.coefficients == "dilute_elastic":
            return {"eta": 1.0, "kappa": 1.0, "mu": 0.0}[name]
        if not self.viscoelastic:
            if self.epsilon == 1:
                return {"eta": 1.0, "kappa": 1.0, "mu": 0.0}[name]
            if name != "eta":
                raise ValueError(
                    "the longitudinal modes of a constant-restitution gas need its kappa and mu, not in the paper"
                )
            a, d = self.epsilon, self.dim
            return 1 / (3 / (4 * d) * (1 - a + 2 * d / 3) * (1 + a) - (d + 2) / (8 * d) * (1 - a * a))
        dp = self.delta_prime(theta)
        if self.coefficients == "first_sonine":
            return float(first_sonine(name, dp, ExactLaw(), self.dim))
        return float(reduced_coefficient(name, dp, self.dim))

    def viscosity(self, theta):
        r"""The kinematic shear viscosity :math:`\nu\tau_c(0)/\ell_0^2` at T/T0 = theta."""
        unit = _ELASTIC_UNITS[self.dim][0] * self.contact * sqrt(theta)
        if self.coefficients == "dilute_elastic":
            return unit
        enskog = enskog_viscosity_factor(self.packing_fraction, self.contact, self.restitution(theta), self.dim)
        return unit * enskog * self._reduced("eta", theta)

    def heat_diffusivity(self, theta):
        r""":math:`D_T\tau_c(0)/\ell_0^2 = 2\kappa/(dn)` and :math:`D_0\tilde\mu` at T/T0 = theta."""
        unit = 2 / self.dim * _ELASTIC_UNITS[self.dim][1] * sqrt(theta)  # kappa0 / g2: the g2 of tau_c cancels
        return unit * self._reduced("kappa", theta), unit * self._reduced("mu", theta)

    def pressure(self, theta):
        """Z = p / (n T) and the isothermal d(phi Z)/d(phi) at T/T0 = theta."""
        phi, factor = self.packing_fraction, 2 ** (self.dim - 2) * (1 + self.restitution(theta))
        h = _STEP * phi
        g2_slope = (_contact_value(phi + h, self.dim) - _contact_value(phi - h, self.dim)) / (2 * h)
        Z = 1 + factor * phi * self.contact
        return Z, Z + factor * phi * (self.contact + phi * g2_slope)

    def cooling_response(self, theta):
        """(a_n, a_T): d ln zeta / d ln n and d ln zeta / d ln T."""
        phi, h = self.packing_fraction, _STEP
        a_n = 1 + (
            np.log(_contact_value(phi * (1 + h), self.dim)) - np.log(_contact_value(phi * (1 - h), self.dim))
        ) / (2 * h)
        up, down = self.cooling_rate(theta * (1 + h)), self.cooling_rate(theta * (1 - h))
        return float(a_n), float((np.log(up) - np.log(down)) / (2 * h)) if up > 0 else 0.5

    def structure_factor(self):
        """The elastic gas's S(k -> 0) = 1 / (d (phi Z) / d phi) at alpha = 1: the density noise's level."""
        elastic = CoolingGas(self.dim, self.packing_fraction, epsilon=1.0, g2=self.g2)
        return 1 / elastic.pressure(1.0)[1]


def box_edge(particles, packing_fraction, dim=3, g2=None):
    r"""The periodic box's edge :math:`L/\ell_0` for N particles at :math:`\phi` (the DEM's box).

    :math:`\ell_0 = v_T\tau_c(0)` and :math:`\tau_c^{-1} = B/k_d`, :math:`B = v_T\sigma^{d-1}g_2n`, so
    :math:`L/\ell_0 = N^{1/d}(n\sigma^d)^{(d-1)/d}g_2/k_d` with :math:`k_d` of
    :func:`theory.structure.collision_units` and :math:`n\sigma^d = \phi/v_1`."""
    dim = dimension(dim)
    phi = open_interval("packing_fraction", packing_fraction, 0.0, 1.0)
    g2 = _contact_value(phi, dim) if g2 is None else positive("g2", g2)
    n_sigma = phi / (pi / 6 if dim == 3 else pi / 4)
    return positive("particles", particles) ** (1 / dim) * n_sigma ** ((dim - 1) / dim) * g2 / collision_units(dim)


def wavenumbers(box):
    r""":math:`k\ell_0` of each Fourier shell (:data:`theory.fourier_shells.SHELLS`) of a box of edge ``box``."""
    return {s: 2 * pi * sqrt(s) / positive("box", box) for s in SHELLS}


def shear_rate(gas, k, theta):
    r"""The shear mode's growth rate relative to the thermal speed, :math:`(\zeta/2 - \nu k^2)\tau_c(0)`."""
    return gas.cooling_rate(theta) / 2 - gas.viscosity(theta) * k * k


@lru_cache(maxsize=4096)
def rates(gas, theta, longitudinal=True):
    """Everything the modes' equations take from the gas at T/T0 = theta, by name (module docstring); only
    the shear mode's with ``longitudinal=False``."""
    out = {"zeta": gas.cooling_rate(theta), "nu": gas.viscosity(theta)}
    if longitudinal:
        out["D_T"], out["D_mu"] = gas.heat_diffusivity(theta)
        out["Z"], out["compressibility"] = gas.pressure(theta)
        out["a_n"], out["a_T"] = gas.cooling_response(theta)
    return out


def _matrix(r, dim, k, theta):
    nu_l = 2 * (dim - 1) / dim * r["nu"]
    kc = k * sqrt(theta / 2)  # c = sqrt(T/m) = v_T / sqrt(2), v_T(0) = 1
    return np.array(
        [
            [0.0, kc, 0.0],
            [-kc * r["compressibility"], r["zeta"] / 2 - nu_l * k * k, -kc * r["Z"]],
            [
                -r["D_mu"] * k * k - r["zeta"] * r["a_n"],
                2 / dim * r["Z"] * kc,
                -r["D_T"] * k * k - r["zeta"] * r["a_T"],
            ],
        ]
    )


def longitudinal_matrix(gas, k, theta):
    """The 3 x 3 rate matrix M of (rho, w, theta) (module docstring), per tau_c(0)."""
    return _matrix(rates(gas, theta), gas.dim, k, theta)


def growth_rate(gas, k, theta, mode="shear"):
    """The largest real part of the mode's rates at k (per tau_c(0)): positive while it grows."""
    if mode == "shear":
        return shear_rate(gas, k, theta)
    if mode == "longitudinal":
        return float(np.max(np.linalg.eigvals(longitudinal_matrix(gas, k, theta)).real))
    raise ValueError(f"mode must be 'shear' or 'longitudinal', got {mode!r}")


def critical_wavenumber(gas, theta=1.0, mode="shear"):
    r""":math:`k_c\ell_0`: the mode grows for k below it; 0 if it never grows (the elastic gas)."""
    if gas.cooling_rate(theta) <= 0:
        return 0.0
    if mode == "shear":
        return sqrt(gas.cooling_rate(theta) / (2 * gas.viscosity(theta)))
    k_high = 2 * critical_wavenumber(gas, theta, "shear") + 1.0
    if growth_rate(gas, k_high, theta, mode) > 0:
        raise ValueError(f"the {mode} mode grows at every k up to {k_high}: no critical wave number")
    small = 1e-6 * k_high
    if growth_rate(gas, small, theta, mode) <= 0:
        return 0.0
    return scipy.optimize.brentq(lambda k: growth_rate(gas, k, theta, mode), small, k_high, xtol=1e-12 * k_high)


def critical_size(gas, theta=1.0, mode="shear"):
    r""":math:`L_c/\ell_0 = 2\pi/k_c`: a box with a larger edge has a growing mode (inf: none)."""
    k_c = critical_wavenumber(gas, theta, mode)
    return 2 * pi / k_c if k_c > 0 else float("inf")


def restabilisation(gas, box, mode="shear", theta_min=1e-8):
    """T*/T0 at which the box's longest mode stops growing (1 if it never grew, 0 if it still grows at
    ``theta_min``): the root of L_c(T*) = box."""
    if critical_size(gas, 1.0, mode) >= box:
        return 1.0
    if critical_size(gas, theta_min, mode) < box:
        return 0.0
    return float(
        np.exp(
            scipy.optimize.brentq(
                lambda x: critical_size(gas, np.exp(x), mode) - box, np.log(theta_min), 0.0, xtol=1e-10
            )
        )
    )


def restabilisation_time(gas, box, mode="shear", t_max=1e6):
    """t*/tau_c(0) at which the gas, cooling by its own rate from T0, reaches :func:`restabilisation`'s T*
    (0 if the box never grew, inf if it still grows at ``t_max``)."""
    theta_star = restabilisation(gas, box, mode)
    if theta_star == 1.0:
        return 0.0
    if theta_star == 0.0:
        return float("inf")
    reached = lambda _, y: y[0] - np.log(theta_star)  # noqa: E731
    reached.terminal = True
    ode = scipy.integrate.solve_ivp(
        lambda _, y: [-gas.cooling_rate(np.exp(y[0]))], (0.0, t_max), [0.0], events=reached, rtol=1e-10
    )
    return float(ode.t_events[0][0]) if ode.t_events[0].size else float("inf")


def shear_amplitude(gas, k, t, theta=None):
    r"""ln of a shear mode's amplitude over the thermal speed, :math:`\int_{t_0}^t(\zeta/2 - \nu k^2)dt'`
    from the first time :math:`t_0` of ``t`` (deterministic: no noise), along ``theta`` (T/T0 at t) or the
    gas's own cooling.  Along a given curve the cooling is the curve's (:math:`\zeta = -d\ln T/dt`), so only
    :math:`\nu` is the theory's."""
    t = np.asarray(t, dtype=float)
    if theta is None:
        ode = scipy.integrate.solve_ivp(
            lambda _, y: [-gas.cooling_rate(np.exp(y[0])), shear_rate(gas, k, np.exp(y[0]))],
            (0.0, t[-1]),
            [0.0, 0.0],
            t_eval=np.concatenate([[0.0], t]) if t[0] > 0 else t,
            rtol=1e-10,
            atol=1e-12,
        )
        log_amplitude = ode.y[1][-t.size :]
        return log_amplitude - log_amplitude[0]
    theta = np.asarray(theta, dtype=float)
    nu = np.array([gas.viscosity(x) for x in theta])
    viscous = np.concatenate([[0.0], np.cumsum(np.diff(t) * (nu[1:] + nu[:-1]) / 2)]) * k * k
    return -0.5 * np.log(theta / theta[0]) - viscous


def scaled_time(t, theta):
    r"""The scaled time :math:`\tau = \int_0^t\sqrt{T/T_0}\,dt'` (collisions per particle, in units of those at
    :math:`T_0`) that removes the cooling from a constant-restitution gas's rates."""
    t, root = np.asarray(t, dtype=float), np.sqrt(np.asarray(theta, dtype=float))
    return np.concatenate([[0.0], np.cumsum(np.diff(t) * (root[1:] + root[:-1]) / 2)])


def _temperature_history(gas, t, theta):
    """log(theta) as a smooth function of t and the cooling rate along it: the given curve, or the gas's own."""
    t = np.asarray(t, dtype=float)
    if theta is None:
        grid = np.linspace(0.0, t[-1], 400)
        ode = scipy.integrate.solve_ivp(
            lambda _, y: [-gas.cooling_rate(np.exp(y[0]))], (0.0, t[-1]), [0.0], t_eval=grid, rtol=1e-9
        )
        return scipy.interpolate.PchipInterpolator(grid, ode.y[0])
    return scipy.interpolate.PchipInterpolator(t, np.log(np.asarray(theta, dtype=float)))


#: Points per decade of T/T0 at which :func:`mode_excess` tabulates the rates (interpolated linearly in
#: log T between them: the rates are powers of T times slowly varying functions of delta').
_TABLE_DENSITY = 40


def _rate_table(gas, log_theta, longitudinal):
    """The rates on a grid of log T/T0 covering ``log_theta``'s range, and a function that interpolates them."""
    low, high = float(np.min(log_theta)), float(np.max(log_theta))
    grid = np.linspace(low, high, max(2, int(np.ceil((high - low) / np.log(10) * _TABLE_DENSITY)) + 1))
    table = [rates(gas, float(np.exp(x)), longitudinal) for x in grid]
    columns = {name: np.array([row[name] for row in table]) for name in table[0]}
    return lambda x: {name: float(np.interp(x, grid, values)) for name, values in columns.items()}


def mode_excess(gas, k, t, theta=None, initial=None, noise=1.0, longitudinal=True):
    r"""The excess over equipartition of one mode's velocity components, ``transverse`` (per component) and
    ``longitudinal``, at the times t (:math:`\tau_c(0)`), from C = 1 (+ ``initial``: the excess at t = 0,
    {"transverse", "longitudinal"}) along the temperature ``theta`` (T/T0 at t; default the gas's own cooling).

    ``noise`` multiplies the fluctuation-dissipation value of Q (1: FDT at the local T)."""
    t = np.asarray(t, dtype=float)
    log_theta = _temperature_history(gas, t, theta)
    d_log_theta = log_theta.derivative()
    at = _rate_table(gas, log_theta(np.linspace(0.0, t[-1], 200)), longitudinal)
    initial = initial or {}
    d = gas.dim

    def rhs(s, y):
        x = float(log_theta(s))
        r = at(x)
        r["zeta_curve"] = -float(d_log_theta(s))  # the curve's cooling sets the thermal unit
        nu_k2 = r["nu"] * k * k
        out = [2 * (r["zeta_curve"] / 2 - nu_k2) * y[0] + 2 * noise * nu_k2]
        if longitudinal:
            C = y[1:].reshape(3, 3)
            M = _matrix(r, d, k, float(np.exp(x)))
            M[1, 1] += (r["zeta_curve"] - r["zeta"]) / 2
            Q = noise * 2 * k * k * np.diag([0.0, 2 * (d - 1) / d * r["nu"], r["D_T"] * 2 / d])
            out += list((M @ C + C @ M.T + Q).ravel())
        return out

    C0 = np.diag([gas.structure_factor(), 1.0 + initial.get("longitudinal", 0.0), 2 / d])
    y0 = [1.0 + initial.get("transverse", 0.0)] + (list(C0.ravel()) if longitudinal else [])
    ode = scipy.integrate.solve_ivp(rhs, (0.0, t[-1]), y0, t_eval=t, rtol=1e-8, atol=1e-10, method="LSODA")
    if not ode.success:
        raise RuntimeError(f"the mode's moment equations failed: {ode.message}")
    out = {"t_over_tauc0": t, "transverse": ode.y[0] - 1}
    out["longitudinal"] = ode.y[1 + 4] - 1 if longitudinal else np.full(t.size, np.nan)
    return pd.DataFrame(out)


def shell_excess(gas, box, particles, t, theta=None, initial=None, noise=1.0, longitudinal=True):
    """Per Fourier shell, the columns ``flow{s}`` and ``flow{s}_transverse`` of
    :func:`theory.fourier_shells.excess_fraction` predicted: the shell's energy beyond equipartition over the
    gas's kinetic energy, (2 / (d N)) modes(s) [(d - 1) x_perp + x_par].  ``initial``: {s: {"transverse",
    "longitudinal"}}, each the shell's measured excess per component at t = 0 (a seed's own start)."""
    d = gas.dim
    out = {"t_over_tauc0": np.asarray(t, dtype=float)}
    for s, k in wavenumbers(box).items():
        count = len(modes(d)[s])
        if count == 0:
            out[f"flow{s}"] = out[f"flow{s}_transverse"] = np.zeros(len(out["t_over_tauc0"]))
            continue
        x = mode_excess(gas, k, t, theta, (initial or {}).get(s), noise, longitudinal)
        scale = 2 / (d * particles) * count
        out[f"flow{s}_transverse"] = scale * (d - 1) * x["transverse"].to_numpy()
        out[f"flow{s}"] = out[f"flow{s}_transverse"] + scale * x["longitudinal"].to_numpy()
    return pd.DataFrame(out)
