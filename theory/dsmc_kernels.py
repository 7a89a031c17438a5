"""The numba kernels both DSMCs share (theory.dsmc, homogeneous, and theory.dsmc_space, in cells): the
random stream, the number of candidate pairs of a step, the acceptance of a candidate and its collision
under a restitution law, and the pair rate constant.  Units as theory.dsmc's: velocities in v_T(0), time in
tau_c(0), mass 1."""

from math import gamma, pi, sqrt

import numba
import numpy as np

from .collision import series_epsilon
from .laws import X_MAX, ConstantLaw, ExactLaw, SeriesLaw

__all__ = [
    "uniform",
    "poisson",
    "candidate",
    "collide_candidate",
    "collide_pair",
    "law_arguments",
    "pair_rate_constant",
    "LAW_CODE",
]


LAW_CODE = {"exact": 0, "series": 1, "constant": 2}


def pair_rate_constant(dim):
    """R: a pair with relative speed u (in v_T(0)) collides at rate R u / N per tau_c(0)."""
    k_d = pi if dim == 3 else 2.0
    return k_d * sqrt(2 * pi) / (2 * pi ** (dim / 2) / gamma(dim / 2))


_U = np.uint64

_series_epsilon = numba.njit(cache=True)(series_epsilon)


@numba.njit(cache=True, inline="always")
def uniform(s):
    """xoshiro256+ (Blackman & Vigna 2018): a double in [0, 1); state s, four uint64, never all zero.

    Inline, because numba's np.random.random() costs 8 ns a call against 1 ns here.
    """
    result = s[0] + s[3]
    t = s[1] << _U(17)
    s[2] ^= s[0]
    s[3] ^= s[1]
    s[1] ^= s[2]
    s[0] ^= s[3]
    s[2] ^= t
    s[3] = (s[3] << _U(45)) | (s[3] >> _U(19))
    return (result >> _U(11)) * (1.0 / 9007199254740992.0)


#: Largest mean drawn by one inversion: its e^-mean (1e-217) stays far above the smallest double.
_POISSON_PIECE = 500.0


@numba.njit(cache=True)
def poisson(mean, s):
    """Poisson variate of ``mean``, exact for any mean: by inversion, a mean above 500 as the sum of
    independent Poisson variates of equal means of at most 500 (a sum of Poisson variates is one).  The
    cost, about ``mean`` steps, is that of the candidates the variate counts."""
    pieces = int(np.ceil(mean / _POISSON_PIECE)) if mean > _POISSON_PIECE else 1
    part, total = mean / pieces, 0
    for _ in range(pieces):
        k, p, target = 0, np.exp(-part), uniform(s)
        cumulative = p
        while target > cumulative and p > 0.0:
            k += 1
            p *= part / k
            cumulative += p
        total += k
    return total


@numba.njit(cache=True)
def _chebval(t, c):
    b1, b2 = 0.0, 0.0
    for k in range(len(c) - 1, 0, -1):
        b1, b2 = 2.0 * t * b1 - b2 + c[k], b1
    return t * b1 - b2 + c[0]


@numba.njit(cache=True)
def _restitution(g, law, eps_const, dp0, cheb, counters):
    """epsilon at normal impact speed g (in v_T(0)): x = delta'(0) g^(1/5) (theory.laws)."""
    if law == 2:
        return eps_const
    x = dp0 * g**0.2
    if x > X_MAX:
        counters[4] += 1
        x = X_MAX
    if law == 0:
        return _chebval(2.0 * x / X_MAX - 1.0, cheb)
    return _series_epsilon(x)


@numba.njit(cache=True)
def collide_pair(v, i, j, e, eps, g):
    """Collision rule, Eq. eq:v1v2prime: the normal relative speed g reverses with factor eps."""
    f = 0.5 * (1.0 + eps) * g
    for k in range(v.shape[1]):
        v[i, k] += f * e[k]
        v[j, k] -= f * e[k]


@numba.njit(cache=True)
def _scattering_direction(w, u, e, s):
    """Unit vector e with density ~ |w.e| over the half-space w.e < 0 (w = v_i - v_j, |w| = u).

    Returns mu = |w.e|/u.  In 3D mu = sqrt(U) (the density of mu is 2 mu) and the azimuth comes
    from a uniform point (p, q) in the unit disk, in an orthonormal frame (a, b) normal to w.
    """
    d = w.shape[0]
    if d == 3:
        mu = np.sqrt(uniform(s))
        w0, w1, w2 = w[0] / u, w[1] / u, w[2] / u
        if abs(w0) < 0.6:  # a = unit(w x x-hat) or unit(w x y-hat), whichever is better conditioned
            a0, a1, a2 = 0.0, w2, -w1
        else:
            a0, a1, a2 = -w2, 0.0, w0
        norm = np.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
        a0, a1, a2 = a0 / norm, a1 / norm, a2 / norm
        b0, b1, b2 = w1 * a2 - w2 * a1, w2 * a0 - w0 * a2, w0 * a1 - w1 * a0
        while True:
            p, q = 2.0 * uniform(s) - 1.0, 2.0 * uniform(s) - 1.0
            r2 = p * p + q * q
            if 0.0 < r2 <= 1.0:
                break
        scale = np.sqrt((1.0 - mu * mu) / r2)
        e[0] = -mu * w0 + scale * (p * a0 + q * b0)
        e[1] = -mu * w1 + scale * (p * a1 + q * b1)
        e[2] = -mu * w2 + scale * (p * a2 + q * b2)
    else:
        sin = 2.0 * uniform(s) - 1.0  # sine of the angle between -w and e, density ~ cos
        mu = np.sqrt(1.0 - sin * sin)
        e[0] = (-mu * w[0] - sin * w[1]) / u
        e[1] = (-mu * w[1] + sin * w[0]) / u
    return mu


@numba.njit(cache=True, inline="always")
def candidate(v, i, j, u_max2, w, s):
    """The no-time-counter test of the candidate pair (i, j): its u^2 (w = v_i - v_j is filled in) and whether
    it collides, with probability u / u_max, or always when above the bound (the caller raises the bound)."""
    u2 = 0.0
    for k in range(v.shape[1]):
        w[k] = v[i, k] - v[j, k]
        u2 += w[k] * w[k]
    if u2 > u_max2:
        return u2, True
    r = uniform(s)
    return u2, r * r * u_max2 < u2


@numba.njit(cache=True, inline="always")
def collide_candidate(v, i, j, w, u2, law, eps_const, dp0, cheb, counters, e, s):
    """Collide an accepted pair: hard-sphere scattering, epsilon at its normal impact speed g; returns g, eps."""
    u = np.sqrt(u2)
    g = u * _scattering_direction(w, u, e, s)
    eps = _restitution(g, law, eps_const, dp0, cheb, counters)
    collide_pair(v, i, j, e, eps, g)
    return g, eps


def law_arguments(law):
    if isinstance(law, ConstantLaw):
        return LAW_CODE["constant"], float(law.value), np.zeros(1)
    if isinstance(law, ExactLaw):
        return LAW_CODE["exact"], 0.0, law.chebyshev_coefficients()
    if isinstance(law, SeriesLaw):
        return LAW_CODE["series"], 0.0, np.zeros(1)
    raise ValueError(f"law must be a theory.laws law, got {law!r}")
