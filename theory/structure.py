"""The dense gas's structure the kinetic theory needs: the contact value of the pair correlation
(Carnahan-Starling in 3D, Henderson in 2D), the packing fraction, and the mean free time (Enskog's
collision frequency)."""

from math import gamma, pi, sqrt

import numpy as np

from ._checks import dimension, non_negative, positive
from .collision import thermal_speed

__all__ = ["collision_units", "carnahan_starling", "henderson", "packing_fraction", "contact_value", "mean_free_time"]


def _packing(name, phi):
    phi = non_negative(name, phi)
    if np.any(np.asarray(phi) >= 1):
        raise ValueError(f"{name} must be < 1, got {phi!r}")
    return phi


def _surface(dim):
    return 2 * pi ** (dim / 2) / gamma(dim / 2)


def collision_units(dim):
    """B(0) tau_c(0) = sqrt(2 pi)/Omega_d."""
    return sqrt(2 * pi) / _surface(dim)


def carnahan_starling(phi):
    r"""Contact value :math:`g_2(\sigma) = (1-\phi/2)/(1-\phi)^3` of hard spheres (3D).

    Parameters
    ----------
    phi : float or array
        Packing fraction, in [0, 1).
    """
    phi = _packing("phi", phi)
    return (1 - phi / 2) / (1 - phi) ** 3


def henderson(phi):
    r"""Contact value :math:`g_2(\sigma) = (1-7\phi/16)/(1-\phi)^2` of hard disks (2D, Henderson 1975).

    Parameters
    ----------
    phi : float or array
        Area fraction, in [0, 1).
    """
    phi = _packing("phi", phi)
    return (1 - 7 * phi / 16) / (1 - phi) ** 2


def packing_fraction(n, diameter, dim=3):
    r"""Packing fraction :math:`\phi = n\pi\sigma^3/6` (3D) or :math:`n\pi\sigma^2/4` (2D)."""
    n, diameter, dim = positive("n", n), positive("diameter", diameter), dimension(dim)
    return n * pi * diameter**3 / 6 if dim == 3 else n * pi * diameter**2 / 4


#: Random close packing of spheres (3D) and of disks (2D): a denser state is no gas.
RANDOM_CLOSE_PACKING = {3: 0.64, 2: 0.82}


def contact_value(n, diameter, dim=3):
    """Default :math:`g_2(\\sigma)`: Carnahan-Starling in 3D, Henderson in 2D, for a gas below random close
    packing (:data:`RANDOM_CLOSE_PACKING`)."""
    dim = dimension(dim)
    phi = packing_fraction(n, diameter, dim)
    if np.any(np.asarray(phi) > RANDOM_CLOSE_PACKING[dim]):
        raise ValueError(
            f"n = {n!r} and diameter = {diameter!r} give a packing fraction of {phi!r}, beyond random close "
            f"packing ({RANDOM_CLOSE_PACKING[dim]} in {dim}D): no gas"
        )
    return carnahan_starling(phi) if dim == 3 else henderson(phi)


def mean_free_time(n, diameter, mass, T, g2=None, dim=3):
    r"""Mean time between collisions of one particle, :math:`\tau_c`, [s].

    :math:`\tau_c^{-1} = 4\sqrt\pi g_2 n\sigma^2\sqrt{T/m}` in 3D (the
    :math:`\tau_c(0)` of Eq. ``tau0``), :math:`2\sqrt\pi g_2 n\sigma\sqrt{T/m}` in 2D.

    Parameters
    ----------
    n : float
        Number density [m^-3] (3D) or [m^-2] (2D).
    diameter, mass : float
        [m], [kg].
    T : float or array
        Temperature [J].
    g2 : float, optional
        Contact value; default :func:`contact_value`.
    dim : int
    """
    dim = dimension(dim)
    g2 = contact_value(n, diameter, dim) if g2 is None else positive("g2", g2)
    B = thermal_speed(T, mass) * diameter ** (dim - 1) * g2 * positive("n", n)
    return collision_units(dim) / B
