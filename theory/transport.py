r"""Navier-Stokes transport coefficients of a dilute granular gas of viscoelastic particles.

.. math::
    \eta = \eta_0(1 + \tilde\eta_1\delta' + \tilde\eta_2\delta'^2), \quad
    \kappa = \kappa_0(1 + \tilde\kappa_1\delta' + \tilde\kappa_2\delta'^2), \\
    \mu = \frac{\kappa_0 T}{n}(\tilde\mu_1\delta' + \tilde\mu_2\delta'^2), \quad
    \zeta^{(0)} = \frac{nT}{\eta_0}(\tilde\zeta_1\delta' + \tilde\zeta_2\delta'^2)

(Eqs. ``etexpvisco1``-``eq:zetax``; 3D: ``eq:eta_fin``, ``eq:kappa_fin``,
``eq:mu_fin1``; 2D: ``eq:eta_2D_visco``-``eq:zeta0_2D_visco``), with
:math:`\delta' = A\alpha^{2/5}(2T/m)^{1/10}` (Eq. ``deltaprime``).  The paper
takes :math:`g_2(\sigma) = 1`; the cooling rate accepts a contact value.

Units: T [J], n [m^-3] (3D) or [m^-2] (2D); :math:`\eta` [Pa s] (3D) or
[Pa s m] (2D); :math:`\kappa` [1/(m s)] (3D, heat flux per temperature
gradient in J/m, :math:`k_B = 1`); :math:`\mu` [J m^2/s] (3D); :math:`\zeta` [1/s].
"""

from functools import cache
from math import pi

import numpy as np

from ._checks import dimension, finite, non_negative, open_interval, positive
from .coefficients import table
from .collision import Material, delta_prime
from .hcs import cooling_rate
from .laws import X_MAX, ExactLaw
from .structure import carnahan_starling, contact_value, henderson, mean_free_time

__all__ = [
    "eta0",
    "kappa0",
    "viscosity",
    "thermal_conductivity",
    "mu_coefficient",
    "cooling_coefficient",
    "reduced_coefficient",
    "enskog_viscosity_factor",
    "cooling_equivalent_restitution",
    "elastic_units",
]

_TABLES = {d: table(d) for d in (2, 3)}


def eta0(T, material, dim=3):
    r"""Elastic (Enskog, dilute) viscosity: :math:`\frac{5}{16\sigma^2}\sqrt{mT/\pi}` (3D, Eq. ``etaelastic``),
    :math:`\frac{1}{2\sigma}\sqrt{mT/\pi}` (2D, Eq. ``eq:eta012_2D_visco``)."""
    T, dim = positive("T", T), dimension(dim)
    sigma, m = material.diameter, material.mass
    return (5 / (16 * sigma**2) if dim == 3 else 1 / (2 * sigma)) * np.sqrt(m * T / pi)


def kappa0(T, material, dim=3):
    r"""Elastic thermal conductivity: :math:`\frac{75}{64\sigma^2}\sqrt{T/(\pi m)}` (3D, Eq. ``kapelastic``),
    :math:`\frac{2}{\sigma}\sqrt{T/(\pi m)}` (2D, Eq. ``eq:kappa012_2D_visco``)."""
    T, dim = positive("T", T), dimension(dim)
    sigma, m = material.diameter, material.mass
    return (75 / (64 * sigma**2) if dim == 3 else 2 / sigma) * np.sqrt(T / (pi * m))


#: Table I's reduced coefficients: name -> (first-order key, second-order key, elastic value).
_REDUCED = {
    "eta": ("eta1", "eta2", 1.0),
    "kappa": ("kappa1", "kappa2", 1.0),
    "mu": ("mu1", "mu2", 0.0),
    "zeta": ("zeta1", "zeta2", 0.0),
}


def elastic_units(dim=3):
    r"""The elastic first-Sonine :math:`\eta_0` (Eq. ``etaelastic``) and :math:`\kappa_0` (Eq. ``kapelastic``;
    2D: ``eq:eta012_2D_visco``, ``eq:kappa012_2D_visco``) in the DSMCs' units (:mod:`theory.dsmc`: m = 1,
    :math:`v_T(0) = 1`, time in :math:`\tau_c(0)`), at :math:`T_0`.

    Computed from :mod:`theory.transport` for a gas whose :math:`\tau_c(0)` (:func:`theory.structure.mean_free_time`,
    :math:`g_2 = 1`) is 1 s: :math:`\eta_0/(n m v_T(0)^2\tau_c(0))` and :math:`\kappa_0/(n v_T(0)^2\tau_c(0))`
    (dimensionless, the same for any material).

    Examples
    --------
    >>> [round(x, 6) for x in elastic_units(3)]
    [0.625, 2.34375]
    """
    dim = dimension(dim)
    material = Material(1e9, 0.3, 1000.0, 1e-3)
    T = 1e-9
    m = material.mass
    n = mean_free_time(1.0, material.diameter, m, T, g2=1.0, dim=dim)  # tau_c is 1/n at n = 1: n for 1 s
    v_t2 = 2 * T / m
    return float(eta0(T, material, dim) / (n * m * v_t2)), float(kappa0(T, material, dim) / (n * v_t2))


def reduced_coefficient(name, delta_prime, dim=3):
    r"""Table I's expansion of one coefficient in :math:`\delta'`: :math:`\eta/\eta_0` (``"eta"``),
    :math:`\kappa/\kappa_0` (``"kappa"``), :math:`\mu/(\kappa_0T/n)` (``"mu"``) or
    :math:`\zeta^{(0)}\eta_0/(nT)` (``"zeta"``), Eqs. ``etexpvisco1``-``eq:zetax`` (2D: ``eq:eta_2D_visco``-
    ``eq:zeta0_2D_visco``).

    Examples
    --------
    >>> round(float(reduced_coefficient("eta", 0.1)), 5)
    1.04932
    """
    if name not in _REDUCED:
        raise ValueError(f"name must be one of {sorted(_REDUCED)}, got {name!r}")
    first, second, elastic = _REDUCED[name]
    c = _TABLES[dimension(dim)]
    dp = np.asarray(delta_prime, dtype=float)
    return elastic + c[first] * dp + c[second] * dp**2


@cache
def _loss_nodes():
    """Gauss-Legendre nodes in z = (g^2/2)^(1/10) on [0, 2] (g^2/2 = 1024 at the end): x = delta' (2u)^(1/10) is
    then linear in z and the weight u e^-u du = 10 z^19 e^(-z^10) dz smooth, so the rule converges fast.  Made
    on first use: numpy's rule of 400 nodes takes half a second, which every import of theory would pay."""
    return np.polynomial.legendre.leggauss(400)


def cooling_equivalent_restitution(delta_prime, law=None):
    r"""The constant restitution :math:`\alpha` that dissipates as the law does at :math:`\delta'`: the mean
    of :math:`1-\varepsilon^2` over the collisions of a Maxwell gas, weighted by the energy they carry,

    .. math:: 1 - \alpha^2 = \frac{\int_0^\infty (1 - \varepsilon(\delta' g^{1/5})^2)\,g^3 e^{-g^2/2}\,dg}
        {\int_0^\infty g^3 e^{-g^2/2}\,dg},

    g the normal impact speed in units of :math:`v_T` (its collisions are distributed as
    :math:`g\,e^{-g^2/2}`, and each loses :math:`(1-\varepsilon^2)g^2`).  ``law`` is a ``theory.laws`` law,
    default the exact viscoelastic one; :math:`\delta' = 0` is elastic.  Takes an array of :math:`\delta'`.

    Examples
    --------
    >>> float(cooling_equivalent_restitution(0.0))
    1.0
    """
    dp = np.asarray(non_negative("delta_prime", delta_prime), dtype=float)
    law = ExactLaw() if law is None else law
    t, w = _loss_nodes()
    z = 1 + t  # [-1, 1] -> [0, 2]
    weight = w * 10 * z**19 * np.exp(-(z**10))
    x = np.minimum(dp[..., None] * 2**0.1 * z, X_MAX)  # beyond the law's table the weight is below 1e-80
    loss = np.sum(weight * (1 - law.epsilon(x) ** 2), axis=-1) / np.sum(weight)  # the mean over u e^-u du
    alpha = np.where(dp == 0, 1.0, np.sqrt(1 - np.clip(loss, 0.0, 1.0)))  # the exact law's table: 1 to 2e-11 at 0
    return float(alpha) if alpha.ndim == 0 else alpha


def enskog_viscosity_factor(packing_fraction, g2=None, restitution=1.0, dim=3):
    r"""Enskog's shear viscosity at :math:`\phi` over the dilute gas's at the same restitution :math:`\alpha`
    (first Sonine, a2 neglected), in d dimensions:

    .. math:: E = \frac{1}{g_2}\left(1 - \tfrac{2^{d-2}}{d+2}(1+\alpha)(1-3\alpha)\phi g_2\right)
        \left(1 + \tfrac{2^{d-1}}{d+2}(1+\alpha)\phi g_2\right) + \tfrac{d}{d+2}\gamma^* D(\alpha),

    :math:`\gamma^* = \frac{2^{2d+1}}{\pi(d+2)}\phi^2 g_2(1+\alpha)` the collisional transfer and
    :math:`D(\alpha) = \nu_\eta^* - \zeta^*/2` the dilute :math:`\eta_0/\eta(\alpha)`, with
    :math:`\nu_\eta^* = \frac{3}{4d}(1-\alpha+\frac{2d}{3})(1+\alpha)`, :math:`\zeta^* = \frac{d+2}{4d}(1-\alpha^2)`
    (3D: :math:`1 - \frac14(1-\alpha)^2 - \frac5{24}(1-\alpha^2)`).  Not in the paper, whose gas is dilute
    (:math:`g_2 = 1`): Garzo & Dufty, Phys. Rev. E 59, 5895 (1999).  At :math:`\alpha = 1` it is Enskog's elastic
    :math:`\frac{1}{g_2}(1 + \frac85\phi g_2)^2 + \frac{768}{25\pi}\phi^2 g_2` in 3D (Chapman & Cowling, 3rd ed.,
    sec. 16.41, whose :math:`0.7614\,(b\rho)^2\chi` is the last term with the exact dilute viscosity as unit) and
    :math:`\frac{1}{g_2} + 2\phi + (1 + \frac8\pi)\phi^2 g_2` for hard disks (Gass, J. Chem. Phys. 54, 1898
    (1971)).  ``g2`` defaults to ``theory.structure.contact_value``'s (Carnahan-Starling, Henderson); for a
    viscoelastic gas ``restitution`` is :func:`cooling_equivalent_restitution`.

    Examples
    --------
    >>> round(enskog_viscosity_factor(0.05), 4)
    1.0744
    """
    phi = open_interval("packing_fraction", packing_fraction, 0.0, 1.0)
    dim = dimension(dim)
    g2 = (carnahan_starling(phi) if dim == 3 else henderson(phi)) if g2 is None else positive("g2", g2)
    a = np.asarray(finite("restitution", restitution), dtype=float)
    if np.any(a < 0) or np.any(a > 1):
        raise ValueError(f"restitution must lie in [0, 1], got {restitution!r}")
    d = dim
    kinetic = (
        (1 - 2 ** (d - 2) / (d + 2) * (1 + a) * (1 - 3 * a) * phi * g2)
        * (1 + 2 ** (d - 1) / (d + 2) * (1 + a) * phi * g2)
        / g2
    )
    dilute = 3 / (4 * d) * (1 - a + 2 * d / 3) * (1 + a) - (d + 2) / (8 * d) * (1 - a * a)
    transfer = 2 ** (2 * d + 1) / (pi * (d + 2)) * phi**2 * g2 * (1 + a)
    factor = kinetic + d / (d + 2) * transfer * dilute
    return float(factor) if factor.ndim == 0 else factor


def _series(T, material, dim, name):
    return reduced_coefficient(name, delta_prime(material, T), dim)


def viscosity(T, material, dim=3):
    r"""Shear viscosity :math:`\eta(T)`, Eqs. ``eq:eta_fin`` (3D), ``eq:eta_2D_visco`` (2D).

    Parameters
    ----------
    T : float or array
        Temperature [J], > 0.
    material : theory.collision.Material
    dim : int

    Examples
    --------
    >>> from theory.collision import Material
    >>> m = Material(1e9, 0.3, 2500.0, 0.01, 1e-6)
    >>> round(float(viscosity(1e-3, m) / eta0(1e-3, m)), 4)
    1.0152
    """
    return eta0(T, material, dim) * _series(T, material, dim, "eta")


def thermal_conductivity(T, material, dim=3):
    r"""Thermal conductivity :math:`\kappa(T)`, Eqs. ``eq:kappa_fin`` (3D), ``eq:kappa_2D_visco`` (2D).

    Parameters
    ----------
    T : float or array
        Temperature [J], > 0.
    material : theory.collision.Material
    dim : int

    Returns
    -------
    float or ndarray
        [1/(m s)] in 3D, [1/s] in 2D (heat flux per temperature gradient, :math:`k_B = 1`).
    """
    return kappa0(T, material, dim) * _series(T, material, dim, "kappa")


def mu_coefficient(T, n, material, dim=3):
    r"""Coefficient :math:`\mu` of the heat flux along the density gradient, Eqs. ``eq:mu_fin1``, ``eq:MU12_2D_visco``.

    Uses :math:`\tilde\mu_2` with the corrected sign of its :math:`\omega_1` term in 3D (erratum E2).
    """
    n = positive("n", n)
    return kappa0(T, material, dim) * T / n * _series(T, material, dim, "mu")


def cooling_coefficient(T, n, material, dim=3, g2=None):
    r"""Cooling coefficient :math:`\zeta^{(0)}(T)` [1/s] of Eq. ``zetavisco`` (``eq:zeta0_2D_visco`` in 2D).

    :math:`\frac2d v_T n\sigma^{d-1}g_2(\omega_0\delta' - \omega_2\delta'^2)`, computed by
    ``theory.hcs.cooling_rate``; the Table I form of Eq. ``eq:zetax`` is the same number (tested).

    Parameters
    ----------
    T : float or array
        Temperature [J], > 0.
    n : float
        Number density [m^-3] (3D) or [m^-2] (2D).
    material : theory.collision.Material
    dim : int
    g2 : float, optional
        Contact value; default ``theory.structure.contact_value`` (Carnahan-Starling, Henderson), as in
        ``theory.hcs``. The paper's transport section takes 1.
    """
    n, dim = positive("n", n), dimension(dim)
    g2 = contact_value(n, material.diameter, dim) if g2 is None else positive("g2", g2)
    B = np.sqrt(2 * positive("T", T) / material.mass) * material.diameter ** (dim - 1) * g2 * n
    return cooling_rate(B, delta_prime(material, T), dim)
