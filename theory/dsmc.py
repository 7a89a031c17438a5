r"""DSMC of the spatially homogeneous Boltzmann (Enskog) equation for smooth inelastic spheres or disks.

An exact reference for the kinetic theory: no Sonine truncation, no expansion in :math:`\delta'`,
the restitution law a parameter (``theory.laws``).  Only velocities are simulated; the gas is
homogeneous by construction, collisions are instantaneous and uncorrelated (molecular chaos),
and the Enskog factor :math:`g_2` only sets the time unit.

Units: velocities in :math:`v_T(0) = \sqrt{2T_0/m}`, time in :math:`\tau_c(0)` (Eq. ``tau0``, with
the case's :math:`g_2`), so the output overlays the DEM runs directly.  A pair with relative
velocity :math:`\vec u` and unit vector :math:`\vec e` (from 1 to 2 at contact, :math:`\vec u\cdot\vec e<0`)
collides at the rate :math:`\frac{n\sigma^{d-1}g_2}{N}|\vec u\cdot\vec e|` per solid angle.  Integrated
over :math:`\vec e` and made dimensionless, a pair collides at the rate :math:`R\,u/N` per
:math:`\tau_c(0)` with :math:`R = k_d\sqrt{2\pi}/\Omega_d` (:math:`k_d = \pi` in 3D, 2 in 2D), so
that a particle of a Maxwell gas at :math:`T_0` collides once per :math:`\tau_c(0)`.

Algorithm (Bird's no-time-counter scheme as a uniformisation of the N-particle jump process):
in each step of length h, Poisson(:math:`\frac N2 R u_{max} h`) candidate pairs are drawn
uniformly; a candidate collides with probability :math:`u/u_{max}`; the direction :math:`\vec e`
is drawn with density :math:`\propto|\hat u\cdot\vec e|` (hard-sphere scattering); the collision rule
is Eq. ``eq:v1v2prime`` with :math:`\varepsilon(g)`, :math:`g = |\vec u\cdot\vec e|`.  With
:math:`u_{max}` above every pair's u this samples the N-particle master equation exactly, for any
h.  :math:`u_{max}` is the sum of the two largest speeds (a strict bound), renewed at every sample; a
pair found above it (``exceedances``) raises it.  The counters are part of the output.

Finite N: the N-particle process tends to the Boltzmann equation as N grows, with O(1/N)
corrections (``tests/theory/test_dsmc.py`` shows the convergence in N and in h).
"""

from dataclasses import dataclass

import numba
import numpy as np
import pandas as pd

from ._checks import finite, non_negative, positive
from .collision import delta_prime_reduced
from .dsmc_kernels import (
    candidate,
    collide_candidate,
    collide_pair,
    law_arguments,
    pair_rate_constant,
    poisson,
    uniform,
)
from .sonine import sonine_coefficient, velocities
from .statistics import standard_error

__all__ = ["run", "ensemble", "collide", "pair_rate_constant", "DsmcRun", "DEFAULT_STEP"]

#: Step h in tau_c(0); the scheme is exact for any h (uniformisation), h only groups candidates.
DEFAULT_STEP = 0.05
# counters of one run: collisions, candidates, largest acceptance ratio, exceedances, clipped x,
# the energy the collision rule removed, sum of (1 - eps^2) g^2 / 4 (mass 1), and the sums of the
# normal impact speed g, g^2, g^3 over the collisions
_N_COUNTERS = 9
_IMPACT_SUMS = slice(6, 9)


@numba.njit(cache=True)
def _advance(v, duration, step, rate, u_max, law, eps_const, dp0, cheb, counters, s):
    """Collision kernel: all collisions in ``duration`` (tau_c(0)); returns the (possibly raised) u_max.

    ``s`` is the generator state (:func:`uniform`), carried from call to call.
    """
    n, d = v.shape
    n_steps = max(1, int(np.ceil(duration / step - 1e-9)))
    h = duration / n_steps
    w = np.empty(d)
    e = np.empty(d)
    u_bound, largest_u2 = u_max, 0.0
    for _ in range(n_steps):
        n_candidates = poisson(0.5 * n * rate * u_max * h, s)
        counters[1] += n_candidates
        u_max2 = u_max * u_max
        for _ in range(n_candidates):
            i = int(uniform(s) * n)
            j = int(uniform(s) * (n - 1))
            if j >= i:
                j += 1
            u2, collides = candidate(v, i, j, u_max2, w, s)
            largest_u2 = max(largest_u2, u2)
            if not collides:
                continue
            if u2 > u_max2:  # above the bound: it collided; raise the bound
                counters[3] += 1
                u_max, u_max2 = np.sqrt(u2), u2
            g, eps = collide_candidate(v, i, j, w, u2, law, eps_const, dp0, cheb, counters, e, s)
            counters[0] += 1
            counters[5] += 0.25 * (1.0 - eps * eps) * g * g
            counters[6] += g
            counters[7] += g * g
            counters[8] += g * g * g
    counters[2] = max(counters[2], np.sqrt(largest_u2) / u_bound)  # largest u / u_max seen (> 1: exceedance)
    return u_max


def collide(v1, v2, e, epsilon):
    """Post-collision velocities of one pair (Eq. ``eq:v1v2prime``), for tests and examples."""
    v = np.array([v1, v2], dtype=float)
    e = np.asarray(e, dtype=float)
    g = -float((v[0] - v[1]) @ e)
    if g <= 0:
        raise ValueError("the pair is not approaching along e (need (v1 - v2).e < 0)")
    collide_pair(v, 0, 1, e, float(epsilon), g)
    return v[0], v[1]


@numba.njit(cache=True)
def _reduce(v):
    """One pass over the particles: sum of x, x^2, x^3 (x = |v|^2), |total momentum|, and the sum of
    the two largest speeds (a strict bound on every pair's relative speed)."""
    n, d = v.shape
    s1 = s2 = s3 = 0.0
    p = np.zeros(d)
    top1 = top2 = 0.0
    for i in range(n):
        x = 0.0
        for k in range(d):
            x += v[i, k] * v[i, k]
            p[k] += v[i, k]
        s1 += x
        s2 += x * x
        s3 += x * x * x
        if x > top1:
            top1, top2 = x, top1
        elif x > top2:
            top2 = x
    return s1, s2, s3, np.sqrt(np.sum(p * p)), np.sqrt(top1) + np.sqrt(top2)


@dataclass
class DsmcRun:
    """One DSMC run: the samples and the counters."""

    samples: pd.DataFrame
    collisions: int
    candidates: int
    max_acceptance: float
    exceedances: int
    clipped: int
    energy_removed: float  # by the collision rule, in units of m v_T(0)^2 (mass 1)
    energy_lost: float  # measured change of the kinetic energy, same units


def run(delta, t_max, particles, seed, law, a2_0=0.0, dim=3, sample_interval=0.25, step=DEFAULT_STEP):
    r"""One DSMC run from a Maxwell (or Sonine-shaped, ``a2_0``) start at :math:`T_0`.

    Parameters
    ----------
    delta : float
        Dissipative parameter :math:`\delta` (Eq. ``deltaprime``); :math:`\delta'(0) = 2^{1/10}\delta`.
        Ignored by a constant law.
    t_max, sample_interval, step : float
        Run length, sampling interval and step, in :math:`\tau_c(0)`.
    particles : int
        N >= 2.
    seed : int
        Seed of ``numpy.random.default_rng`` (initial state) and of the compiled kernel.
    law : ``theory.laws`` law
    a2_0 : float
        Initial a2 (``theory.sonine.velocities``).
    dim : int

    Returns
    -------
    DsmcRun
        ``samples`` has ``t_over_tauc0, T_over_T0, a2, a3, collisions_per_particle, momentum``
        (|sum of velocities| / N, in v_T(0)), and per sample interval (ending at the row; 0 in the
        first row) the counted ``collisions``, the sums ``sum_g1, sum_g2, sum_g3`` of the normal impact
        speed's powers (in v_T(0)) and ``energy_removed`` (in m v_T(0)^2), the counts the collision
        statistics of the DEM runs are compared with (``theory.collision_quadrature.impact_statistics``).
    """
    delta = non_negative("delta", delta)
    t_max, sample_interval, step = (
        positive(n, x) for n, x in (("t_max", t_max), ("sample_interval", sample_interval), ("step", step))
    )
    if isinstance(particles, bool) or not isinstance(particles, (int, np.integer)) or particles < 2:
        raise ValueError(f"particles must be an integer >= 2, got {particles!r}")
    finite("a2_0", a2_0)
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, got {dim!r}")
    code, eps_const, cheb = law_arguments(law)
    rng = np.random.default_rng(seed)
    v = velocities(int(particles), 1.0, 0.5, rng, a2_0, dim)  # T0 = m v_T(0)^2 / 2 with m = v_T(0) = 1
    state = rng.integers(1, 2**63, size=4, dtype=np.uint64)
    counters = np.zeros(_N_COUNTERS)
    rate, dp0 = pair_rate_constant(dim), float(delta_prime_reduced(delta))
    n_samples = max(1, int(round(t_max / sample_interval)))
    rows = []
    for k in range(n_samples + 1):
        s1, s2, s3, momentum, u_bound = _reduce(v)
        before = counters.copy()
        if k == 0:
            energy0 = 0.5 * s1
        else:
            _advance(v, t_max / n_samples, step, rate, u_bound, code, eps_const, dp0, cheb, counters, state)
            s1, s2, s3, momentum, u_bound = _reduce(v)
        counted = counters - before
        vt2 = 2 * s1 / particles / dim  # v_T(t)^2 in units of v_T(0)^2, i.e. T/T0
        moments = np.array([1.0, s1 / particles / vt2, s2 / particles / vt2**2, s3 / particles / vt2**3])
        rows.append(
            {
                "t_over_tauc0": k * t_max / n_samples,
                "T_over_T0": vt2,
                "a2": float(sonine_coefficient(2, moments, dim)),
                "a3": float(sonine_coefficient(3, moments, dim)),
                "collisions_per_particle": 2 * counters[0] / particles,
                "momentum": momentum / particles,
                "collisions": int(counted[0]),
                **dict(zip(("sum_g1", "sum_g2", "sum_g3"), counted[_IMPACT_SUMS].tolist(), strict=True)),
                "energy_removed": float(counted[5]),
            }
        )
    return DsmcRun(
        pd.DataFrame(rows),
        int(counters[0]),
        int(counters[1]),
        float(counters[2]),
        int(counters[3]),
        int(counters[4]),
        float(counters[5]),
        energy0 - 0.5 * s1,
    )


def ensemble(
    delta, t_max, particles, seeds, law, a2_0=0.0, dim=3, sample_interval=0.25, step=DEFAULT_STEP, derived=None
):
    """Mean and standard error over independent seeds.

    Returns a DataFrame with ``t_over_tauc0``, ``X`` and ``X_err`` for T_over_T0, a2, a3, and
    ``collisions_per_particle``; ``.attrs`` holds the summed counters.  ``derived``, a function of a
    run's ``samples`` returning {column: values per sample}, adds those columns, averaged the same
    way.  Needs at least one seed (with one seed the errors are NaN).
    """
    seeds = list(seeds)
    if not seeds:
        raise ValueError("seeds must name at least one seed")
    runs = [run(delta, t_max, particles, s, law, a2_0, dim, sample_interval, step) for s in seeds]
    columns = {col: [r.samples[col].to_numpy() for r in runs] for col in ("T_over_T0", "a2", "a3")}
    if derived is not None:
        values = [derived(r.samples) for r in runs]
        columns.update({col: [np.asarray(v[col]) for v in values] for col in values[0]})
    out = {"t_over_tauc0": runs[0].samples["t_over_tauc0"].to_numpy()}
    for col, per_run in columns.items():
        stack = np.stack(per_run)
        out[col] = stack.mean(axis=0)
        out[f"{col}_err"] = standard_error(stack, axis=0)
    out["collisions_per_particle"] = np.mean([r.samples["collisions_per_particle"] for r in runs], axis=0)
    df = pd.DataFrame(out)
    df.attrs = {
        "collisions": sum(r.collisions for r in runs),
        "candidates": sum(r.candidates for r in runs),
        "max_acceptance": max(r.max_acceptance for r in runs),
        "exceedances": sum(r.exceedances for r in runs),
        "clipped": sum(r.clipped for r in runs),
        "max_momentum": max(float(r.samples["momentum"].max()) for r in runs),
    }
    return df
