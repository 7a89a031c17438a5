r"""DSMC of the Boltzmann equation in one space dimension: transport coefficients from decaying modes.

A periodic box of length L along x, one wavelength of the mode, with d-dimensional velocities (d = 3 or 2).
Each step of length h the particles stream along x, then collide with partners in their own cell by the
scheme of :mod:`theory.dsmc` (no-time-counter candidates as a uniformisation, hard-sphere scattering, the
restitution law a parameter).  A pair in a cell holding :math:`N_c` particles collides at the rate
:math:`R u/\bar N_c` per :math:`\tau_c(0)`, :math:`\bar N_c` the mean occupancy: a cell at the mean density
collides as the homogeneous gas does.  The candidate bound of a cell is the sum of its two largest
speeds, a strict bound, so no pair is ever under-sampled.

Units as in :mod:`theory.dsmc`: m = 1, :math:`v_T(0) = \sqrt{2T_0/m} = 1`, time in :math:`\tau_c(0)`
(Eq. ``tau0`` with :math:`g_2 = 1`), lengths in :math:`\ell_0 = v_T(0)\tau_c(0)`.  The mean free path is
:math:`\lambda = \langle|v|\rangle\tau_c(0)`.

Modes (amplitude U, wave number k = 2π/L): a shear wave :math:`u_y = U\sin kx` (in 3D optionally circularly
polarized, with :math:`u_z = U\cos kx` beside it: a second, independent measurement of η in the same run, and
a viscous heating uniform in x), and a heat wave
:math:`T = T_0(1 + U\cos kx)` at uniform pressure, each started with its Navier-Stokes fluxes
(:func:`_initial_state`); and a density wave :math:`n = n_0(1 + U\cos kx)` at uniform :math:`T_0`, from local
equilibrium, whose sound waves move the temperature gradient against the density gradient.  Every sample
reads Fourier sums over the particles, of the fields and of the fluxes; :func:`constitutive_ratio` turns them
into the coefficient sample by sample, :func:`conduction_fit` the density mode's samples into
:math:`\kappa` and :math:`\mu`, :func:`hydrodynamic_limit` takes k to 0 (docs/transport.md).

The DSMC's own error from the cells is known (Alexander, Garcia & Alder, Phys. Fluids 10, 1540 (1998)):
collisions between partners at different x add :math:`(16/45\pi)(\Delta x/\lambda)^2` to the viscosity of
hard spheres.  The kernel counts this collisional transfer (``tests/theory/test_dsmc_space.py`` checks it against
the formula); the constitutive ratios use the kinetic fluxes, which do not contain it.
"""

from dataclasses import dataclass
from math import gamma, pi

import numba
import numpy as np
import pandas as pd

from ._checks import dimension, finite, non_negative, positive
from .collision import delta_prime_reduced
from .dsmc_kernels import candidate, collide_candidate, law_arguments, pair_rate_constant, poisson, uniform
from .sonine import velocities
from .statistics import weighted_least_squares
from .transport import elastic_units

__all__ = [
    "MODES",
    "POLARIZATIONS",
    "shared_fundamental",
    "SpaceRun",
    "run",
    "mean_free_path",
    "elastic_units",
    "constitutive_ratio",
    "conduction_fit",
    "hydrodynamic_limit",
]

MODES = ("shear", "heat", "density")
POLARIZATIONS = ("linear", "circular")
#: :func:`conduction_fit` refuses samples whose two gradients, each scaled to unit norm, have a larger condition
#: number: locked as in a heat mode at uniform pressure they give about 1e3; the density mode at delta = 0.3, k lambda
#: = 0.15 gave 13-39 in windows of 5 tau_c and 7 over 5-30 tau_c.
MAX_CONDITION = 100.0
_N_SUMS = 9
#: The counters of a run: collisions, candidates, energy removed, (unused), and in slot 4, where the shared
#: kernel (theory.dsmc_kernels) counts them, the impacts beyond the law's table.
_COLLISIONS, _CANDIDATES, _ENERGY_REMOVED, _CLIPPED = 0, 1, 2, 4
N_COUNTERS = 5
#: The collisional transfers counted per harmonic (columns of the transfer array).
_SHEAR_TRANSFER, _ENERGY_TRANSFER, _SHEAR_Z_TRANSFER = range(3)
#: The most harmonics one box carries, and the highest mode number.
MAX_HARMONICS, MAX_MODE_NUMBER = 8, 16


def mean_free_path(dim=3):
    r""":math:`\lambda/\ell_0 = \langle|v|\rangle/v_T(0)` of a Maxwell gas at :math:`T_0`:
    :math:`\Gamma((d+1)/2)/\Gamma(d/2)`, i.e. :math:`2/\sqrt\pi` (3D), :math:`\sqrt\pi/2` (2D)."""
    dim = dimension(dim)
    return gamma((dim + 1) / 2) / gamma(dim / 2)


@numba.njit(cache=True)
def _stream_and_sort(x, v, h, length, cells, x_out, v_out, starts):
    """Move every particle by v_x h (periodic), then write the particles into x_out, v_out in cell order
    (a counting sort): cell c holds x_out[starts[c]:starts[c + 1]].  Particles move a fraction of a cell
    per step, so the order stays nearly sorted and the copies run through memory in sequence."""
    n = x.shape[0]
    index = np.empty(n, dtype=np.int64)
    counts = np.zeros(cells + 1, dtype=np.int64)
    for i in range(n):
        xi = (x[i] + v[i, 0] * h) % length
        x[i] = 0.0 if xi >= length else xi  # a tiny negative x rounds to length
        c = min(int(x[i] / length * cells), cells - 1)
        index[i] = c
        counts[c + 1] += 1
    for c in range(cells):
        counts[c + 1] += counts[c]
    starts[:] = counts
    for i in range(n):
        p = counts[index[i]]
        counts[index[i]] += 1
        x_out[p] = x[i]
        v_out[p] = v[i]


@numba.njit(cache=True)
def _collide_cell(x, v, k, harmonics, first, n_c, rate_per_pair, h, law, counters, transfer, s, w, e):
    """Collisions over h among the particles first .. first + n_c - 1 (one cell); ``law`` is the tuple
    (code, constant epsilon, delta'(0), Chebyshev coefficients) of :func:`theory.dsmc.law_arguments`.

    counters (:data:`N_COUNTERS` slots): collisions, candidates, energy removed, impacts beyond the law's table.
    transfer[m]: what the collisions, between partners at different x, change in the sums of v_y sin(n k x), of
    v^2/2 cos(n k x) and (3D) of v_z cos(n k x), n = harmonics[m] (ascending): the collisional transfer of the
    shear, heat and circular shear modes, a cell-size artefact in a dilute gas.  sin and cos of n k x come from
    those of k x by the angle-addition recurrence, so the harmonics cost no further sines."""
    code, eps_const, dp0, cheb = law
    if n_c < 2:
        return
    d = v.shape[1]
    top1 = top2 = 0.0
    for i in range(first, first + n_c):
        speed2 = 0.0
        for c in range(d):
            speed2 += v[i, c] * v[i, c]
        if speed2 > top1:
            top1, top2 = speed2, top1
        elif speed2 > top2:
            top2 = speed2
    u_max = np.sqrt(top1) + np.sqrt(top2)  # |v_i - v_j| <= |v_i| + |v_j|: a strict bound in the cell
    if u_max == 0.0:
        return
    n_candidates = poisson(0.5 * n_c * (n_c - 1) * rate_per_pair * u_max * h, s)
    counters[_CANDIDATES] += n_candidates
    u_max2 = u_max * u_max
    for _ in range(n_candidates):
        a = int(uniform(s) * n_c)
        b = int(uniform(s) * (n_c - 1))
        if b >= a:
            b += 1
        i, j = first + a, first + b
        u2, collides = candidate(v, i, j, u_max2, w, s)
        if not collides:
            continue
        energy_i = 0.0
        for c in range(d):
            energy_i += v[i, c] * v[i, c]
        g, eps = collide_candidate(v, i, j, w, u2, code, eps_const, dp0, cheb, counters, e, s)
        loss = 0.25 * (1.0 - eps * eps) * g * g
        gain_i = -energy_i
        for c in range(d):
            gain_i += v[i, c] * v[i, c]
        gain_i *= 0.5  # the energy i gains (m = 1); j gains -gain_i - loss
        f = 0.5 * (1.0 + eps) * g
        counters[_COLLISIONS] += 1
        counters[_ENERGY_REMOVED] += loss
        if harmonics.size == 0:
            continue
        sin_i1, cos_i1, sin_j1, cos_j1 = np.sin(k * x[i]), np.cos(k * x[i]), np.sin(k * x[j]), np.cos(k * x[j])
        sin_i, cos_i, sin_j, cos_j = sin_i1, cos_i1, sin_j1, cos_j1
        m = 0
        for n in range(1, harmonics[-1] + 1):
            if n > 1:
                sin_i, cos_i = sin_i * cos_i1 + cos_i * sin_i1, cos_i * cos_i1 - sin_i * sin_i1
                sin_j, cos_j = sin_j * cos_j1 + cos_j * sin_j1, cos_j * cos_j1 - sin_j * sin_j1
            if n != harmonics[m]:
                continue
            cos_difference = cos_i - cos_j
            transfer[m, _SHEAR_TRANSFER] += f * e[1] * (sin_i - sin_j)
            transfer[m, _ENERGY_TRANSFER] += (gain_i + 0.5 * loss) * cos_difference  # the loss, half each, is local
            if d == 3:
                transfer[m, _SHEAR_Z_TRANSFER] += f * e[2] * cos_difference
            m += 1


@numba.njit(cache=True)
def _advance(x, v, k, harmonics, length, cells, duration, step, rate_per_pair, law, counters, transfer, s):
    """Stream and collide for ``duration`` in steps of at most ``step``; x and v end in cell order.

    Returns the Fourier sums (:func:`_fourier_sums`) and the cell sums (:func:`_cell_sums`) of the last step
    before its collisions: a flux streams from its post-collision value to its pre-collision one, so the mean
    of the two is its step average."""
    n, d = v.shape
    n_steps = max(1, int(np.ceil(duration / step - 1e-9)))
    h = duration / n_steps
    x_out, v_out = np.empty_like(x), np.empty_like(v)
    starts = np.empty(cells + 1, dtype=np.int64)
    w = np.empty(d)
    e = np.empty(d)
    before, before_cells = np.zeros((harmonics.size, _N_SUMS)), np.zeros((cells, 3 + 2 * d))
    for step_index in range(n_steps):
        _stream_and_sort(x, v, h, length, cells, x_out, v_out, starts)
        x[:], v[:] = x_out, v_out
        if step_index == n_steps - 1:
            before, before_cells = _fourier_sums(x, v, k, harmonics), _cell_sums(x, v, length, cells)
        for c in range(cells):
            n_c = starts[c + 1] - starts[c]
            _collide_cell(x, v, k, harmonics, starts[c], n_c, rate_per_pair, h, law, counters, transfer, s, w, e)
    return before, before_cells


@numba.njit(cache=True)
def _fourier_sums(x, v, k, harmonics):
    """Per sample and harmonic n (row m of the result for n = harmonics[m], ascending), over the particles, with
    sin = sin(n k x), cos = cos(n k x): v^2; v_y sin; cos; v_x sin; v_x; v_y; v_x v_y cos; and in 3D v_z cos;
    v_x v_z sin (the circular shear wave's u_z and P_xz)."""
    out = np.zeros((harmonics.size, _N_SUMS))
    for i in range(x.shape[0]):
        v2 = 0.0
        for c in range(v.shape[1]):
            v2 += v[i, c] * v[i, c]
        sin1, cos1 = np.sin(k * x[i]), np.cos(k * x[i])
        sin, cos = sin1, cos1
        m = 0
        for n in range(1, harmonics[-1] + 1):
            if n > 1:
                sin, cos = sin * cos1 + cos * sin1, cos * cos1 - sin * sin1
            if n != harmonics[m]:
                continue
            out[m, 0] += v2
            out[m, 1] += v[i, 1] * sin
            out[m, 2] += cos
            out[m, 3] += v[i, 0] * sin
            out[m, 4] += v[i, 0]
            out[m, 5] += v[i, 1]
            out[m, 6] += v[i, 0] * v[i, 1] * cos
            if v.shape[1] == 3:
                out[m, 7] += v[i, 2] * cos
                out[m, 8] += v[i, 0] * v[i, 2] * sin
            m += 1
    return out


@numba.njit(cache=True)
def _cell_sums(x, v, length, cells):
    """Per cell: the count; the sums of v_j (j < d); of v^2; of v^2 v_x; of v_x v_j (j < d)."""
    d = v.shape[1]
    out = np.zeros((cells, 3 + 2 * d))
    for i in range(x.shape[0]):
        c = min(int(x[i] / length * cells), cells - 1)
        v2 = 0.0
        for j in range(d):
            v2 += v[i, j] * v[i, j]
        out[c, 0] += 1.0
        for j in range(d):
            out[c, 1 + j] += v[i, j]
            out[c, 3 + d + j] += v[i, 0] * v[i, j]
        out[c, 1 + d] += v2
        out[c, 2 + d] += v2 * v[i, 0]
    return out


def _cell_heat_flux(sums, dim):
    """Each cell's heat flux, the sum of |c|^2 c_x / 2 over its particles with c = v - u and u the cell's
    mean velocity, from its sums (:func:`_cell_sums`; m = 1), exactly."""
    n = np.maximum(sums[:, 0], 1.0)
    u = sums[:, 1 : 1 + dim] / n[:, None]
    u2 = (u * u).sum(axis=1)
    cross = (u * sums[:, 3 + dim : 3 + 2 * dim]).sum(axis=1)  # sum over j of u_j sum(v_x v_j)
    return 0.5 * (sums[:, 2 + dim] - u[:, 0] * sums[:, 1 + dim] - 2 * cross + 2 * n * u[:, 0] * u2)


def _local_fields(after, before, particles, dim, k, length):
    r"""The heat mode's fields from the cells, not to first order in U: the Fourier amplitudes (cosine) of
    :math:`T/\bar T` and of :math:`\frac23(T/\bar T)^{3/2}` (the heat flux of a conductivity
    :math:`\propto\sqrt T` is :math:`-\kappa(\bar T)\,\partial_x` of it times :math:`\bar T`), and of the heat
    flux (sine, the step average of its values before and after the last collisions, per particle as the
    other fluxes).  Read to first order in U instead, from the Fourier sums, :math:`T_k` and :math:`q_k` are
    off by :math:`O(U^2)`: 1.6 % each at U = 0.25 for the start's profile."""
    cells = after.shape[0]
    centres = (np.arange(cells) + 0.5) * length / cells
    cos, sin = np.cos(k * centres), np.sin(k * centres)
    n = after[:, 0]
    kinetic = after[:, 1 + dim] - (after[:, 1 : 1 + dim] ** 2).sum(axis=1) / np.maximum(n, 1.0)
    T_mean = kinetic.sum() / (dim * np.maximum(n - 1, 0.0).sum())  # the (n - 1)-weighted mean of the cells' T
    T = np.where(n >= 2, kinetic / (dim * np.maximum(n - 1, 1.0)), T_mean) / T_mean  # unbiased per cell
    q = 0.5 * (_cell_heat_flux(after, dim) + _cell_heat_flux(before, dim)) * cells / particles
    return {
        "temperature": 2 * float(np.mean(T * cos)),
        "conduction": 2 * float(np.mean(2 / 3 * T**1.5 * cos)),
        "heat_flux": 2 * float(np.mean(q * sin)),
        **_local_shear(after, before, particles, dim, k, length, T),
    }


#: The cells' fields enter the shear wave's viscous drive through their harmonics up to this many times the
#: mode's: the wave (1), the heating's temperature and density (2), their products (3); cell noise beyond.
_DRIVE_HARMONICS = 4


def _local_shear(after, before, particles, dim, k, length, T):
    r"""The shear wave's fields from the cells, not to first order in U: the Fourier amplitude (sine) of the
    flow :math:`u_y` (each cell's mean velocity, not the momentum density :math:`n u_y/\bar n` of the Fourier
    sums), the cosine amplitude of the kinetic stress about each cell's own flow (step average, per particle as
    the other fluxes), and of the viscous drive :math:`\sqrt{T/\bar T}\,\partial_x u_y`, whose product with
    :math:`\eta(\bar T)` is the Navier-Stokes stress of a viscosity :math:`\propto\sqrt T` exactly.  The
    wave's viscous heating makes T and n vary as cos 2kx (and sound at 2k): read from the Fourier sums, the
    ratio of stress to flow carries them at O(U^2) (``T`` : the cells' T over the mean, from :func:`_local_fields`).
    The drive takes the cells' u_y and T through their harmonics up to :data:`_DRIVE_HARMONICS` times the mode's."""
    cells = after.shape[0]
    centres = (np.arange(cells) + 0.5) * length / cells
    n = np.maximum(after[:, 0], 1.0)
    u = after[:, 2] / n

    def stress(sums):
        return sums[:, 4 + dim] - sums[:, 1] * sums[:, 2] / np.maximum(sums[:, 0], 1.0)

    fundamental = 2 * pi / length
    q = fundamental * np.arange(1, int(round(_DRIVE_HARMONICS * k / fundamental)) + 1)
    cos_q, sin_q = np.cos(np.outer(q, centres)), np.sin(np.outer(q, centres))
    a, b = 2 * cos_q @ u / cells, 2 * sin_q @ u / cells
    gradient = (q * b) @ cos_q - (q * a) @ sin_q
    root = np.sqrt(np.maximum(T, 0.0))
    root = root.mean() + (2 * cos_q @ root / cells) @ cos_q + (2 * sin_q @ root / cells) @ sin_q
    cos, sin = np.cos(k * centres), np.sin(k * centres)
    return {
        "flow_y": 2 * float(np.mean(u * sin)),
        "cell_stress": 2 * float(np.mean(0.5 * (stress(after) + stress(before)) * cos)) * cells / particles,
        "viscous_drive": 2 * float(np.mean(root * gradient * cos)),
    }


def _sample(after, before, particles, dim, circular):
    """The rows of one sample, one per harmonic, from the Fourier sums (:func:`_fourier_sums`) after the last
    step's collisions and before them (m = 1): the global T and the fields from the state after; the fluxes as
    the mean of the two, their step average.  ``circular``: also the wave's u_z (cosine) and P_xz (sine).  T
    is the thermal one: the flow of every harmonic's shear wave (u_y and u_z) is removed."""
    sums, flux = after / particles, 0.5 * (after + before) / particles
    rows = []
    for m in range(sums.shape[0]):
        row = {"shear": 2 * sums[m, 1], "stress": 2 * flux[m, 6]}
        if circular:
            row |= {"shear_z": 2 * sums[m, 7], "stress_z": 2 * flux[m, 8]}
        rows.append(
            row
            | {
                "density": -2 * sums[m, 2],  # n = n0 (1 - density cos n k x)
                "flow_x": 2 * sums[m, 3],
                "momentum": float(np.hypot(sums[m, 4], sums[m, 5])),
            }
        )
    flow_energy = 0.0
    for row in rows:
        flow_energy += row["shear"] ** 2 / 2
        if circular:
            flow_energy += row["shear_z"] ** 2 / 2
    T = (sums[0, 0] - flow_energy) / dim  # m (<v^2> - <u^2>) / d
    return [{"T_over_T0": 2 * T, **row} for row in rows]


def _positions_by_rejection(particles, length, acceptance, rng):
    """Positions in [0, length) with density proportional to ``acceptance(x)`` (at most 1), by rejection from
    the uniform."""
    out = np.empty(0)
    while out.size < particles:
        x = rng.uniform(0.0, length, 2 * particles)
        keep = rng.uniform(0.0, 1.0, x.size) < acceptance(x)
        out = np.concatenate([out, x[keep]])
    return out[:particles]


def _initial_state(mode, particles, length, amplitude, dim, rng, circular=False, harmonics=(1,)):
    r"""The mode as Navier-Stokes has it, its fluxes included, so that the constitutive ratio holds from the
    start.

    Local equilibrium is sampled at positions :math:`x_0`, then each particle streams freely for a time
    :math:`\tau`: :math:`f = f_M(x - c_x\tau)` carries :math:`-\tau c_x\partial_x f_M`, which is the first-Sonine
    Chapman-Enskog perturbation, so :math:`\tau = \eta_0/p` gives :math:`P_{xy} = -\eta_0\partial_x u_y` and
    :math:`\tau = \kappa_0/(c_p p)` gives :math:`q = -\kappa_0\partial_x T` (:func:`elastic_units`,
    :math:`c_p = (d+2)/2`).  The heat mode is then put at uniform pressure to first order (free streaming blurs
    n and T differently: the velocities are rescaled to remove the pressure wave) and given the flow of its
    decay, :math:`u_x = -U D_T k\sin kx`, :math:`D_T = \kappa_0/(n c_p)` (continuity).

    Started instead from local equilibrium with :math:`n_0(1 - U\cos kx)` and no flow (zero fluxes, a pressure
    :math:`p_0(1 - U^2\cos^2kx)`), the heat mode's :math:`q_k/(kT_k)` took 5 :math:`\tau_c` to rise, then drifted by
    10 % over 30 :math:`\tau_c` at :math:`k\lambda = 0.1`, and the line in :math:`(k\lambda)^2` missed the exact elastic
    conductivity by 3.5 % (docs/transport.md)."""
    k = 2 * pi / length
    n = np.asarray(harmonics)[:, None]  # the shear wave: each harmonic n k carries the amplitude U

    def waves(trig, x):
        return trig(n * k * x).sum(axis=0)

    eta_unit, kappa_unit = elastic_units(dim)
    p0 = 0.5  # n0 = 1, T0 = m v_T(0)^2 / 2
    if mode == "shear":
        x = rng.uniform(0.0, length, particles)
        v = velocities(particles, 1.0, 0.5, rng, 0.0, dim)
        v[:, 1] += amplitude * waves(np.sin, x)
        if circular:
            v[:, 2] += amplitude * waves(np.cos, x)
        x = (x + v[:, 0] * eta_unit / p0) % length
    elif mode == "density":  # local equilibrium, n0 (1 + U cos kx) at T0: the heat mode and two sound waves
        x = _positions_by_rejection(particles, length, lambda x: (1 + amplitude * np.cos(k * x)) / (1 + amplitude), rng)
        v = velocities(particles, 1.0, 0.5, rng, 0.0, dim)
    else:
        c_p = (dim + 2) / 2
        # density 1/(1 + U cos kx): with T = T0 (1 + U cos kx) the pressure is uniform exactly, not only to first order
        x = _positions_by_rejection(particles, length, lambda x: (1 - amplitude) / (1 + amplitude * np.cos(k * x)), rng)
        v = velocities(particles, 1.0, 0.5, rng, 0.0, dim) * np.sqrt(1.0 + amplitude * np.cos(k * x))[:, None]
        x = (x + v[:, 0] * kappa_unit / (c_p * p0)) % length
        cos, v2 = np.cos(k * x), np.sum(v * v, axis=1)
        v *= np.sqrt(1.0 - 2 * np.mean(v2 * cos) / np.mean(v2) * cos)[:, None]  # p_k / p0 to zero
        v[:, 0] -= amplitude * kappa_unit / c_p * k * np.sin(k * x)
    v -= v.mean(axis=0)  # no drift: the modes' amplitudes are read in the box's rest frame
    x[x >= length] = 0.0  # a tiny negative x rounds to length
    return x, v


@dataclass
class SpaceRun:
    """One run: its parameters and the samples (see :func:`run`)."""

    mode: str
    dim: int
    k: float
    cell_width: float
    step: float
    samples: pd.DataFrame
    collisions: int
    candidates: int
    #: impacts whose x = delta'(0) g^(1/5) lay beyond the law's table (theory.laws.X_MAX) and were clipped to it
    clipped: int


def run(
    mode,
    k_lambda,
    amplitude,
    particles,
    seed,
    law,
    t_max,
    delta=0.0,
    dim=3,
    cells_per_mfp=8,
    step=0.05,
    sample_interval=0.5,
    polarization="linear",
    harmonics=(1,),
):
    r"""One run of a decaying mode.

    Parameters
    ----------
    mode : {"shear", "heat", "density"}
    k_lambda : float
        :math:`k\lambda` of the mode, in (0, 2]; the box is one wavelength, :math:`L = 2\pi/k`.
    amplitude : float
        U: the flow speed in :math:`v_T(0)` (shear), the relative temperature amplitude (heat) or the relative
        density amplitude (density: :math:`n_0(1 + U\cos kx)` at uniform :math:`T_0`), in (0, 0.5].
    particles : int
        Simulated particles, at least 20 per cell.
    seed : int
    law : ``theory.laws`` law
    t_max, sample_interval, step : float
        In :math:`\tau_c(0)`.
    delta : float
        Dissipative parameter δ (Eq. ``deltaprime``), for the viscoelastic laws.
    dim : int
    cells_per_mfp : float
        :math:`\lambda/\Delta x`; the number of cells is rounded to a whole number per box.
    polarization : {"linear", "circular"}
        Of the shear wave: ``circular`` adds :math:`u_z = U\cos kx` (3D only), an independent second
        measurement of η (its thermal noise, :math:`P_{xz}`, is uncorrelated with :math:`P_{xy}`'s), whose
        viscous heating, :math:`\propto (\partial_x u_y)^2 + (\partial_x u_z)^2`, is uniform in x.
    harmonics : tuple of int
        The mode numbers n the box carries at once, each a wave of wave number n k and amplitude U (the box is
        one wavelength of k, the fundamental; the shear mode only; ascending, at most
        :data:`MAX_HARMONICS`, each at most :data:`MAX_MODE_NUMBER`).  In linear order the modes are
        independent, so one box measures every n k at the cost of one run; they couple at second order in U.

    Returns
    -------
    SpaceRun
        ``samples``: ``t_over_tauc0``, ``T_over_T0`` (thermal: the shear flow's energy removed), and the
        Fourier amplitudes (:math:`\frac2N\sum\ldots`) of the fields: ``shear`` (:math:`u_y`, sine; starts
        near U), ``density`` (:math:`-n_k/n_0`, cosine; starts near U in the heat mode), ``temperature``
        (:math:`T_k/\bar T`, cosine, from the cells' temperatures) and ``conduction`` (the mode of
        :math:`\frac23(T/\bar T)^{3/2}`), ``flow_x`` (:math:`u_x`, sine: the sound modes); of their fluxes:
        ``stress`` (:math:`P_{xy}`, cosine, kinetic part) and ``heat_flux`` (:math:`q_x`, sine, from the cells'
        exact heat fluxes); with ``polarization`` circular, ``shear_z`` (:math:`u_z`, cosine) and
        ``stress_z`` (:math:`P_{xz}`, sine); ``momentum``
        (|total momentum| / N), ``collisions`` (counted since the start), ``shear_transfer`` and
        ``energy_transfer`` (what collisions between partners at different x changed ``shear`` and
        :math:`\frac2N\sum\frac{v^2}2\cos kx` by since the start; ``shear_z_transfer`` the same of
        ``shear_z``),
        ``delta_prime`` (:math:`\delta'` at the sample's T, Eq. ``deltaprime``), ``k`` and ``harmonic``
        (n): one row per sample and harmonic, the Fourier amplitudes at n k.
    """
    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
    dim = dimension(dim)
    if polarization not in POLARIZATIONS:
        raise ValueError(f"polarization must be one of {POLARIZATIONS}, got {polarization!r}")
    circular = polarization == "circular"
    if circular and (mode != "shear" or dim != 3):
        raise ValueError(f"polarization 'circular' needs the shear mode in 3D, got mode {mode!r} in {dim}D")
    harmonics = _harmonics(harmonics, mode)
    k_lambda, t_max, step, sample_interval, cells_per_mfp = (
        positive(name, value)
        for name, value in (
            ("k_lambda", k_lambda),
            ("t_max", t_max),
            ("step", step),
            ("sample_interval", sample_interval),
            ("cells_per_mfp", cells_per_mfp),
        )
    )
    amplitude = positive("amplitude", amplitude)
    if k_lambda > 2 or amplitude > 0.5:
        raise ValueError(f"need k_lambda <= 2 and amplitude <= 0.5, got {k_lambda!r} and {amplitude!r}")
    if k_lambda * harmonics[-1] > 2:
        raise ValueError(f"harmonics: need k_lambda * {int(harmonics[-1])} <= 2, got k_lambda {k_lambda!r}")
    non_negative("delta", finite("delta", delta))
    lam = mean_free_path(dim)
    k = k_lambda / lam
    length = 2 * pi / k
    cells = max(1, int(round(length / lam * cells_per_mfp)))
    if isinstance(particles, bool) or not isinstance(particles, (int, np.integer)) or particles < 20 * cells:
        raise ValueError(f"particles must be an integer >= 20 per cell ({20 * cells}), got {particles!r}")
    code, eps_const, cheb = law_arguments(law)
    law_args = (code, eps_const, float(delta_prime_reduced(delta)), cheb)
    rng = np.random.default_rng(seed)
    x, v = _initial_state(mode, int(particles), length, amplitude, dim, rng, circular, harmonics)
    state = rng.integers(1, 2**63, size=4, dtype=np.uint64)
    counters, transfer = np.zeros(N_COUNTERS), np.zeros((harmonics.size, 3))
    rate_per_pair = pair_rate_constant(dim) * cells / particles
    n_samples = max(1, int(round(t_max / sample_interval)))
    rows = []
    # the start: no step before
    before, before_cells = _fourier_sums(x, v, k, harmonics), _cell_sums(x, v, length, cells)
    for s in range(n_samples + 1):
        if s:
            interval = t_max / n_samples
            before, before_cells = _advance(
                x, v, k, harmonics, length, cells, interval, step, rate_per_pair, law_args, counters, transfer, state
            )
        after, after_cells = _fourier_sums(x, v, k, harmonics), _cell_sums(x, v, length, cells)
        for m, row in enumerate(_sample(after, before, particles, dim, circular)):
            n = int(harmonics[m])
            row |= _local_fields(after_cells, before_cells, particles, dim, n * k, length)
            transfers = {
                "shear_transfer": 2 * transfer[m, _SHEAR_TRANSFER] / particles,
                "energy_transfer": 2 * transfer[m, _ENERGY_TRANSFER] / particles,
            }
            if circular:
                transfers["shear_z_transfer"] = 2 * transfer[m, _SHEAR_Z_TRANSFER] / particles
            collisions = int(counters[_COLLISIONS])
            rows.append(
                {"t_over_tauc0": s * t_max / n_samples, **row, **transfers, "collisions": collisions, "harmonic": n}
            )
    samples = pd.DataFrame(rows)
    samples["delta_prime"] = delta_prime_reduced(delta, samples["T_over_T0"].clip(lower=1e-12))
    samples["k"] = samples["harmonic"] * k
    interval = t_max / n_samples
    h = interval / max(1, int(np.ceil(interval / step - 1e-9)))
    totals = (int(counters[i]) for i in (_COLLISIONS, _CANDIDATES, _CLIPPED))
    return SpaceRun(mode, dim, k, length / cells, h, samples, *totals)


def shared_fundamental(k_lambda):
    """The box that carries every k lambda of ``k_lambda`` at once as harmonics (:func:`run`'s ``harmonics``):
    (its fundamental k lambda, the mode number n of each, k lambda = n times the fundamental), the largest
    fundamental min(k lambda) / q (q = 1, 2, ...) of which every k lambda is a whole multiple up to
    :data:`MAX_MODE_NUMBER`; None if there is none."""
    smallest = min(k_lambda)
    for q in range(1, MAX_MODE_NUMBER + 1):
        ratios = [value * q / smallest for value in k_lambda]
        numbers = [round(r) for r in ratios]
        if all(abs(r - n) < 1e-6 and n <= MAX_MODE_NUMBER for r, n in zip(ratios, numbers, strict=True)):
            return smallest / q, numbers
    return None


def _harmonics(harmonics, mode):
    """The harmonics as an ascending int64 array, checked (see :func:`run`)."""
    values = tuple(harmonics) if isinstance(harmonics, (tuple, list)) else (harmonics,)
    whole = all(isinstance(n, (int, np.integer)) and not isinstance(n, bool) for n in values)
    if (
        not values
        or not whole
        or len(values) > MAX_HARMONICS
        or list(values) != sorted(set(values))
        or not 1 <= values[0] <= values[-1] <= MAX_MODE_NUMBER
    ):
        raise ValueError(
            f"harmonics must be ascending distinct integers in 1..{MAX_MODE_NUMBER}, at most {MAX_HARMONICS}, "
            f"got {harmonics!r}"
        )
    if mode != "shear" and values != (1,):
        # with T = T0 (1 + U sum cos n k x) at uniform pressure, n ~ 1 / (1 + U sum cos n k x) couples the harmonics at
        # first order in U: at U = 0.2, n = 1 and 2, the density amplitudes started at 0.165 and 0.188, not 0.20
        raise ValueError(f"harmonics: only the shear mode carries several, got {harmonics!r} in the {mode} mode")
    return np.asarray(values, dtype=np.int64)


def constitutive_ratio(samples, mode, dim=3):
    r"""The coefficient from the constitutive law, sample by sample, over its elastic first-Sonine value at
    the sample's T (:func:`elastic_units`, :math:`\propto\sqrt T`); ``samples`` as :func:`run` makes them.

    Shear: :math:`\eta = -P_{xy,k}/D_k` from the cells (``cell_stress``, ``viscous_drive``: the stress about each
    cell's own flow over the mode of :math:`\sqrt{T/\bar T}\,\partial_x u_y`, :func:`_local_shear`); read from the
    Fourier sums instead, :math:`-P_{xy,k}/(k u_{y,k})` with the momentum density for :math:`u_{y,k}`, it carries the
    wave's heating (T and n at 2k, and its sound) at O(U^2): -1.3 % at U = 0.5, -0.16 % at U = 0.25 over
    5-30 :math:`\tau_c(0)` (2D elastic, k lambda = 0.1, 32 and 64 seeds, paired).  For a circular wave (columns
    ``shear_z``, ``stress_z``), whose heating is uniform, the Fourier sums' least-squares combination of both
    polarizations, :math:`\eta = (-P_{xy,k}u_{y,k} + P_{xz,k}u_{z,k})/
    (k(u_{y,k}^2 + u_{z,k}^2))` (:math:`u_z = A\cos kx` decays by :math:`P_{xz} = \eta kA\sin kx`).
    Heat: :math:`q_{x,k}/(k G_k)`, G the mode of
    :math:`\frac23\bar T(T/\bar T)^{3/2}` (``conduction``; to first order :math:`T_k`); with
    :math:`q = -\kappa\nabla T - \mu\nabla n` this is :math:`\kappa + \mu (n_k/n)/(T_k/T)\,n/T`: the
    elastic gas's :math:`\kappa` (:math:`\mu = 0`), and in a heat mode at uniform pressure
    (:math:`n_k/n = -T_k/T`) :math:`\kappa - \mu n/T`, the combination that mode can measure.
    The flux is the kinetic one: DSMC's collisions within a cell add a collisional transfer (the cell-size
    error of Alexander, Garcia & Alder, counted in ``shear_transfer`` and ``energy_transfer``) that it
    leaves out.  The first samples, before the fluxes have relaxed (a few
    :math:`\tau_c`), are not yet Navier-Stokes.
    """
    eta_unit, kappa_unit = elastic_units(dim)
    if mode == "shear" and "shear_z" in samples:
        flux = -samples["stress"] * samples["shear"] + samples["stress_z"] * samples["shear_z"]
        ratio = flux / (samples["k"] * (samples["shear"] ** 2 + samples["shear_z"] ** 2)) / eta_unit
    elif mode == "shear":
        ratio = -samples["cell_stress"] / samples["viscous_drive"] / eta_unit
    else:
        T = samples["T_over_T0"] / 2  # m v_T(0)^2 = 1: T0 = 1/2
        ratio = samples["heat_flux"] / (samples["k"] * samples["conduction"] * T) / kappa_unit
    return ratio / np.sqrt(samples["T_over_T0"])


def conduction_fit(samples, dim=3):
    r""":math:`\kappa/\kappa_0` and :math:`\mu/(\kappa_0 T/n)` at once, by least squares over one run's
    ``samples`` of

    .. math:: \frac{q_{x,k}}{k\,\kappa_0(\bar T)\,\bar T} = \frac{\kappa}{\kappa_0} G_k +
        \frac{\mu}{\kappa_0 T/n}\,\frac{n_k}{n_0},

    the Fourier form of :math:`q = -\kappa\nabla T - \mu\nabla n` with G the mode of
    :math:`\frac23(T/\bar T)^{3/2}` (``conduction``; :math:`\kappa\propto\sqrt T`) and :math:`n_k/n_0` =
    ``-density``.  The two gradients must move independently over the samples: in the density mode's sound
    waves they do, in the heat mode at uniform pressure they stay locked (:math:`n_k/n = -T_k/T`) and the fit
    is singular.  The flux relaxes to its gradients in a time of order :math:`\tau_c` while the sound moves
    them at a rate :math:`\propto k\lambda`, so the fit is off at first order in :math:`k\lambda`
    (:func:`hydrodynamic_limit` with ``power=1``).  Returns (kappa, mu) over their elastic first-Sonine
    units, each :math:`\propto\sqrt T` as in :func:`constitutive_ratio`."""
    _, kappa_unit = elastic_units(dim)
    T = samples["T_over_T0"] / 2  # m v_T(0)^2 = 1: T0 = 1/2
    y = samples["heat_flux"] / (samples["k"] * T * kappa_unit * np.sqrt(samples["T_over_T0"]))
    design = np.stack([samples["conduction"], -samples["density"]], axis=1)
    condition = np.linalg.cond(design / np.linalg.norm(design, axis=0))
    if not condition < MAX_CONDITION:
        raise ValueError(
            f"the temperature and density gradients move together over these {len(design)} samples (condition "
            f"number {condition:.3g} >= {MAX_CONDITION}): the fit cannot tell kappa from mu"
        )
    (kappa, mu), *_ = np.linalg.lstsq(design, y.to_numpy(), rcond=None)
    return float(kappa), float(mu)


def hydrodynamic_limit(k_lambda, value, error, power=2):
    r"""Weighted least-squares line in :math:`(k\lambda)^2` (Burnett order; ``power`` 1: in :math:`k\lambda`, for
    an error of first order): the value at :math:`k \to 0`.

    Returns ``(intercept, intercept_error, slope, chi2_per_dof)``; the error is the fit's, from the given
    standard errors (chi2 per degree of freedom says whether they and the line describe the points).
    """
    if power not in (1, 2):
        raise ValueError(f"power must be 1 or 2, got {power!r}")
    x = np.asarray(k_lambda, dtype=float) ** power
    y, err = np.asarray(value, dtype=float), np.asarray(error, dtype=float)
    if x.size < 2 or np.unique(x).size < 2 or np.any(~(err > 0)):
        raise ValueError("need at least two distinct k_lambda with positive errors")
    coef, cov, chi2 = weighted_least_squares(np.stack([np.ones_like(x), x], axis=1), y, err)
    return float(coef[0]), float(np.sqrt(cov[0, 0])), float(coef[1]), chi2
