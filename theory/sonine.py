r"""Sonine expansion of velocity distributions: coefficients from moments, and samples with a given a2.

With :math:`x = c^2 = v^2/v_T^2`, :math:`v_T^2 = 2T/m`, the Sonine coefficients are the projections
of the distribution onto the Sonine (generalised Laguerre) polynomials :math:`S_p = L_p^{(d/2-1)}`:
:math:`a_p = \langle S_p(x)\rangle / \langle S_p(x)^2\rangle_0` (Eq. ``genSoninexp``); for p = 2 this is
Eq. ``eq:SonineMoments``, :math:`a_2 = \langle c^4\rangle/\langle c^4\rangle_0 - 1`.
"""

import math

import numpy as np
from scipy.optimize import brentq
from scipy.special import gammaln, genlaguerre

__all__ = ["sonine_coefficient", "velocities", "A2_RANGE"]

#: a2 that :func:`velocities` can give (its generalised-Gaussian family spans about -0.28 .. 0.84 in 3D).
A2_RANGE = (-0.25, 0.6)


def sonine_coefficient(p, moments, dim=3):
    """a_p from the moments <x^k> (k = 0..p) of x = c^2, in d dimensions.

    ``moments`` is an array (..., p+1) with moments[..., k] = <x^k>.

    Examples
    --------
    >>> round(float(sonine_coefficient(2, np.array([1.0, 1.5, 15 / 4]))), 12)  # Maxwell, 3D
    0.0
    """
    alpha = dim / 2 - 1
    coeffs = genlaguerre(p, alpha).coeffs[::-1]  # ascending powers
    norm = math.exp(gammaln(p + alpha + 1) - gammaln(p + 1) - gammaln(alpha + 1))
    return np.tensordot(np.asarray(moments)[..., : p + 1], coeffs, axes=([-1], [0])) / norm


def _generalized_gaussian_a2(q, dim):
    """a2 of the isotropic density exp(-c^q) in d dimensions: d/(d+2) G((d+4)/q) G(d/q) / G((d+2)/q)^2 - 1."""
    return dim / (dim + 2) * math.exp(gammaln((dim + 4) / q) + gammaln(dim / q) - 2 * gammaln((dim + 2) / q)) - 1


def _speeds_with_a2(n, a2, rng, dim):
    """Speeds from the isotropic density exp(-(c/s)^q), q chosen so that its a2 equals ``a2``.

    q = 2 is the Maxwellian; q > 2 gives a2 < 0, q < 2 gives a2 > 0.  Unlike phi(c)(1 + a2 S2),
    which is negative at large c for a2 < 0, this is a proper density for every a2 in range.
    """
    q = brentq(lambda x: _generalized_gaussian_a2(x, dim) - a2, 0.8, 20.0)
    return rng.gamma(dim / q, size=n) ** (1 / q)


def velocities(n_particles, mass, T0, rng, a2=0.0, dim=3):
    """Velocities (n_particles, dim) with zero total momentum and temperature exactly T0 [J].

    a2 = 0: Maxwell.  Otherwise isotropic with speeds from exp(-(c/s)^q) whose a2 is the requested
    one; the sample's a2 scatters around it with its sampling error.
    """
    if not A2_RANGE[0] <= a2 <= A2_RANGE[1]:
        raise ValueError(f"a2_initial must lie in [{A2_RANGE[0]}, {A2_RANGE[1]}], got {a2!r}")
    if a2 == 0.0:
        v = rng.normal(size=(n_particles, dim))
    else:
        direction = rng.normal(size=(n_particles, dim))
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        v = direction * _speeds_with_a2(n_particles, a2, rng, dim)[:, None]
    v -= v.mean(axis=0)
    T = mass * np.mean(np.sum(v * v, axis=1)) / dim
    return v * math.sqrt(T0 / T)
