r"""Sonine expansion of velocity distributions: coefficients from moments, and samples with a given a2.

With :math:`x = c^2 = v^2/v_T^2`, :math:`v_T^2 = 2T/m`, the Sonine coefficients are the projections
of the distribution onto the Sonine (generalised Laguerre) polynomials :math:`S_p = L_p^{(d/2-1)}`:
:math:`a_p = \langle S_p(x)\rangle / \langle S_p(x)^2\rangle_0` (Eq. ``genSoninexp``); for p = 2 this is
Eq. ``eq:SonineMoments``, :math:`a_2 = \langle c^4\rangle/\langle c^4\rangle_0 - 1`.
"""

import math

import numpy as np
import scipy  # its submodules load when first used: SciPy costs only the jobs that need it

__all__ = ["sonine_coefficient", "velocities", "speed_family", "A2_RANGE"]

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
    coeffs = scipy.special.genlaguerre(p, alpha).coeffs[::-1]  # ascending powers
    norm = math.exp(
        scipy.special.gammaln(p + alpha + 1) - scipy.special.gammaln(p + 1) - scipy.special.gammaln(alpha + 1)
    )
    return np.tensordot(np.asarray(moments)[..., : p + 1], coeffs, axes=([-1], [0])) / norm


def _family_sonine(q, k, dim):
    """(a2, a3) of the isotropic density with speeds ~ c^(d-1+k) exp(-c^q): <c^2n> ~ G((d+k+2n)/q)/G((d+k)/q)."""
    m = np.exp([scipy.special.gammaln((dim + k + 2 * n) / q) - scipy.special.gammaln((dim + k) / q) for n in range(4)])
    x = m / (2 * m[1] / dim) ** np.arange(4)  # <x^n>, x = c^2 / v_T^2
    return float(sonine_coefficient(2, x, dim)), float(sonine_coefficient(3, x, dim))


def speed_family(a2, dim=3):
    """(q, k) of the speed density c^(d-1+k) exp(-(c/s)^q) whose a2 is ``a2``, with a3 = 0 where possible.

    Two parameters set a2 and a3 = 0 together (the theory assumes a3 = 0); this exists for a2 from
    about -0.14 to 0.6 in 3D (-0.14 to 0.3 in 2D).  Elsewhere k = 0, the one-parameter family exp(-c^q),
    which fixes a3 with a2 (a3 = -0.05 at a2 = -0.1 in 3D).  q = 2, k = 0 is the Maxwellian.

    Examples
    --------
    >>> q, k = speed_family(0.1)
    >>> [round(v, 10) for v in _family_sonine(q, k, 3)]
    [0.1, 0.0]
    """
    solution = scipy.optimize.root(lambda p: np.array(_family_sonine(p[0], p[1], dim)) - [a2, 0.0], [2.0, 0.0])
    q, k = solution.x
    if solution.success and q > 0 and dim + k > 0 and np.allclose(_family_sonine(q, k, dim), [a2, 0.0], atol=1e-10):
        return float(q), float(k)
    return float(scipy.optimize.brentq(lambda x: _family_sonine(x, 0.0, dim)[0] - a2, 0.8, 20.0)), 0.0


def _speeds_with_a2(n, a2, rng, dim):
    """Speeds of :func:`speed_family`: (c/s)^q ~ Gamma((d+k)/q).  Unlike phi(c)(1 + a2 S2), which is
    negative at large c for a2 < 0, this is a proper density for every a2 in range."""
    q, k = speed_family(a2, dim)
    return rng.gamma((dim + k) / q, size=n) ** (1 / q)


def velocities(n_particles, mass, T0, rng, a2=0.0, dim=3):
    """Velocities (n_particles, dim) with zero total momentum and temperature exactly T0 [J].

    a2 = 0: Maxwell.  Otherwise isotropic with speeds from :func:`speed_family` (a3 = 0 where that
    family reaches the requested a2); the sample's a2 and a3 scatter with their sampling errors.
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
