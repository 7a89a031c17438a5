r"""DSMC of the Boltzmann equation in the DEM's own periodic box: the hydrodynamic fluctuations of a cooling gas.

A cube (square in 2D) of edge L, in cells of edge :math:`\Delta x`; each step of length h the particles stream
(periodic) and then collide with partners in their own cell, by the scheme and with the collision law of
:mod:`theory.dsmc_space` (its cell kernel, with no mode to count transfers for).  A pair in a cell collides
at the rate :math:`Ru/\bar N_c` per :math:`\tau_c(0)`, :math:`\bar N_c` the mean occupancy, so a cell at the
mean density collides as the homogeneous gas does, Enskog's contact value included (time is in the
:math:`\tau_c(0)` of the gas with its :math:`g_2`).  Every sample reduces the Fourier shells of the DEM
(:mod:`theory.fourier_shells`: the same modes, the same sums, the same estimators).

What it is a reference for. The gas is the Boltzmann gas: point particles with uncorrelated collisions, in a
box with the DEM's :math:`L/\lambda`. It carries the hydrodynamic fluctuations with whatever noise a cooling
Boltzmann gas has (not an assumed one, as :mod:`theory.hydrodynamics` does). The DEM's N gives too few
particles per cell, so it simulates N' particles at the same :math:`L/\lambda` (each stands for N/N' of the
DEM's): the excess of a mode over equipartition **per velocity component**, :math:`x = C - 1`, does not depend
on N (:mod:`theory.hydrodynamics`: its equation has no N), so the shells' energies over the kinetic energy,
:math:`\propto x/N`, scale to the DEM's N by N'/N (:func:`scaled_flow`;
:func:`theory.fourier_shells.component_excess` gives x); tests/theory/test_dsmc_box.py checks it at two N'.
Its own errors: the cell size adds :math:`(16/45\pi)(\Delta x/\lambda)^2` to the viscosity (Alexander, Garcia
& Alder 1998; 2.8 % at :math:`\Delta x = \lambda/2`), the time step's are :math:`O(h^2)`; the elastic gas must
keep every shell at equipartition (tested). Not in it: the DEM's excluded volume (its structure factor at
small k is 0.67 at :math:`\phi = 0.05` against 1 here, which the longitudinal modes feel through the
pressure), and Enskog's collisional transfer.

Units as in :mod:`theory.dsmc`: m = 1, :math:`v_T(0) = 1`, time in :math:`\tau_c(0)`, lengths in
:math:`\ell_0 = v_T(0)\tau_c(0)`.
"""

from dataclasses import dataclass

import numba
import numpy as np
import pandas as pd

from ._checks import dimension, finite, non_negative, positive
from .collision import delta_prime_reduced
from .dsmc_kernels import law_arguments, pair_rate_constant
from .dsmc_space import N_COUNTERS, _collide_cell, mean_free_path
from .fourier_shells import SHELLS, excess_fraction, modes, shell_columns
from .sonine import velocities

__all__ = ["BoxRun", "run", "cells_per_edge", "scaled_flow", "MIN_PER_CELL"]

#: Fewer particles per cell than this and a cell often holds none or one: its collisions are then missed.
MIN_PER_CELL = 4


@numba.njit(cache=True)
def _stream_and_sort(x, v, h, length, cells, x_out, v_out, starts):
    """Move every particle by v h (periodic), then write the particles into x_out, v_out in cell order
    (a counting sort over the cells' row-major index): cell c holds rows starts[c]:starts[c + 1]."""
    n, d = x.shape
    index = np.empty(n, dtype=np.int64)
    counts = np.zeros(starts.shape[0], dtype=np.int64)
    for i in range(n):
        c = 0
        for a in range(d):
            xi = (x[i, a] + v[i, a] * h) % length
            xi = 0.0 if xi >= length else xi  # a tiny negative x rounds to length
            x[i, a] = xi
            c = c * cells + min(int(xi / length * cells), cells - 1)
        index[i] = c
        counts[c + 1] += 1
    for c in range(counts.shape[0] - 1):
        counts[c + 1] += counts[c]
    starts[:] = counts
    for i in range(n):
        p = counts[index[i]]
        counts[index[i]] += 1
        x_out[p] = x[i]
        v_out[p] = v[i]


@numba.njit(cache=True)
def _advance(x, v, length, cells, duration, step, rate_per_pair, law, counters, s):
    """Stream and collide for ``duration`` in steps of at most ``step``; x and v end in cell order."""
    n, d = v.shape
    n_steps = max(1, int(np.ceil(duration / step - 1e-9)))
    h = duration / n_steps
    x_out, v_out = np.empty_like(x), np.empty_like(v)
    starts = np.empty(cells**d + 1, dtype=np.int64)
    w, e = np.empty(d), np.empty(d)
    flat = np.zeros(n)  # the cell kernel's mode coordinate: no mode here, no harmonics, so it counts no transfer
    no_harmonics, no_transfer = np.zeros(0, dtype=np.int64), np.zeros((0, 3))
    for _ in range(n_steps):
        _stream_and_sort(x, v, h, length, cells, x_out, v_out, starts)
        x[:], v[:] = x_out, v_out
        for c in range(cells**d):
            n_c = starts[c + 1] - starts[c]
            _collide_cell(
                flat, v, 0.0, no_harmonics, starts[c], n_c, rate_per_pair, h, law, counters, no_transfer, s, w, e
            )


@numba.njit(cache=True)
def _shell_sums(x, v, wave_vectors, shell_of, n_shells):
    """Per shell: the sum over its modes of |P_k|^2 and of |k.P_k|^2 / k^2, P_k = sum_i v_i exp(i k.x_i)."""
    n, d = v.shape
    out = np.zeros((n_shells, 2))
    for m in range(wave_vectors.shape[0]):
        re, im = np.zeros(d), np.zeros(d)
        for i in range(n):
            phase = 0.0
            for a in range(d):
                phase += wave_vectors[m, a] * x[i, a]
            cos, sin = np.cos(phase), np.sin(phase)
            for a in range(d):
                re[a] += v[i, a] * cos
                im[a] += v[i, a] * sin
        k2 = 0.0
        along_re = along_im = 0.0
        for a in range(d):
            k2 += wave_vectors[m, a] * wave_vectors[m, a]
            along_re += wave_vectors[m, a] * re[a]
            along_im += wave_vectors[m, a] * im[a]
            out[shell_of[m], 0] += re[a] * re[a] + im[a] * im[a]
        out[shell_of[m], 1] += (along_re * along_re + along_im * along_im) / k2
    return out


def _wave_vectors(dim, length):
    vectors, shell_of = [], []
    for index, ns in enumerate(modes(dim).values()):
        for n in ns:
            vectors.append(2 * np.pi * np.asarray(n[:dim], dtype=float) / length)
            shell_of.append(index)
    return np.array(vectors).reshape(-1, dim), np.array(shell_of, dtype=np.int64)


def cells_per_edge(box, dim, cells_per_mfp):
    """The cells along an edge: lambda / dx = ``cells_per_mfp``, rounded, at least 3."""
    return max(3, int(round(box / mean_free_path(dim) * cells_per_mfp)))


@dataclass
class BoxRun:
    """One run: its box and the samples (see :func:`run`)."""

    dim: int
    particles: int
    box: float
    cells: int
    step: float
    samples: pd.DataFrame
    collisions: int
    candidates: int


def run(box, particles, seed, law, t_max, delta=0.0, dim=3, cells_per_mfp=2.0, step=0.05, sample_interval=0.25):
    r"""One run of the cooling gas in a periodic box.

    Parameters
    ----------
    box : float
        The edge :math:`L/\ell_0` (:func:`theory.hydrodynamics.box_edge` gives the DEM's).
    particles : int
        Simulated particles N', at least :data:`MIN_PER_CELL` per cell.
    seed : int
    law : ``theory.laws`` law
    t_max, step, sample_interval : float
        In :math:`\tau_c(0)`.
    delta : float
        Dissipative parameter δ (Eq. ``deltaprime``), for the viscoelastic laws.
    dim : int
    cells_per_mfp : float
        :math:`\lambda/\Delta x`; the cells per edge are rounded to a whole number.

    Returns
    -------
    BoxRun
        ``samples``: ``t_over_tauc0``, ``T_over_T0`` (:math:`\langle v^2\rangle/d` over its start), ``sum_v2``,
        the shell columns of :func:`theory.fourier_shells.shell_columns` (as in.hcs reduces them) and
        ``collisions`` (counted since the start).
    """
    dim = dimension(dim)
    box, t_max, step, sample_interval, cells_per_mfp = (
        positive(name, value)
        for name, value in (
            ("box", box),
            ("t_max", t_max),
            ("step", step),
            ("sample_interval", sample_interval),
            ("cells_per_mfp", cells_per_mfp),
        )
    )
    non_negative("delta", finite("delta", delta))
    cells = cells_per_edge(box, dim, cells_per_mfp)
    if isinstance(particles, bool) or not isinstance(particles, (int, np.integer)):
        raise ValueError(f"particles must be an integer, got {particles!r}")
    if particles < MIN_PER_CELL * cells**dim:
        raise ValueError(
            f"particles must be at least {MIN_PER_CELL} per cell ({MIN_PER_CELL * cells**dim} for {cells}^{dim} "
            f"cells), got {particles!r}"
        )
    code, eps_const, cheb = law_arguments(law)
    law_args = (code, eps_const, float(delta_prime_reduced(delta)), cheb)
    rng = np.random.default_rng(seed)
    x = rng.uniform(0.0, box, (int(particles), dim))
    v = velocities(int(particles), 1.0, 0.5, rng, 0.0, dim)  # T0 = m v_T(0)^2 / 2 with m = v_T(0) = 1
    state = rng.integers(1, 2**63, size=4, dtype=np.uint64)
    counters = np.zeros(N_COUNTERS)
    rate_per_pair = pair_rate_constant(dim) * cells**dim / particles
    vectors, shell_of = _wave_vectors(dim, box)
    n_samples = max(1, int(round(t_max / sample_interval)))
    interval = t_max / n_samples
    rows, v2_start = [], float(np.sum(v * v))
    for sample in range(n_samples + 1):
        if sample:
            _advance(x, v, box, cells, interval, step, rate_per_pair, law_args, counters, state)
        shells = _shell_sums(x, v, vectors, shell_of, len(SHELLS))
        sum_v2 = float(np.sum(v * v))
        row = {"t_over_tauc0": sample * interval, "T_over_T0": sum_v2 / v2_start, "sum_v2": sum_v2}
        for index, s in enumerate(SHELLS):
            row[f"shell{s}_all"], row[f"shell{s}_long"] = shells[index]
        rows.append({**row, "collisions": int(counters[0])})
    h = interval / max(1, int(np.ceil(interval / step - 1e-9)))  # the step _advance takes
    return BoxRun(dim, int(particles), box, cells, h, pd.DataFrame(rows), int(counters[0]), int(counters[1]))


def scaled_flow(samples, simulated, particles, dim):
    """The shells' energies beyond equipartition over the kinetic energy (``flow{s}``, ``flow{s}_transverse``
    of :func:`theory.fourier_shells.excess_fraction`) of the DSMC's N' = ``simulated`` particles, scaled to a gas
    of ``particles`` (the DEM's N) in the same box: times N'/N."""
    shells = {c: np.asarray(samples[c], dtype=float) for c in shell_columns()}
    flow = excess_fraction(shells, np.asarray(samples["sum_v2"], dtype=float), simulated, dim)
    return pd.DataFrame(
        {"t_over_tauc0": samples["t_over_tauc0"], **{c: f * simulated / particles for c, f in flow.items()}}
    )
