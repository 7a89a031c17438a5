"""The coarse-grained flow of an instability box (engine.shear_wave_run.read_field): how much of it is the
seeded mode and how much is something else, at the mode's measured peak and at the end of the runs.

A snapshot is the mean velocity of each of bins x bins pencils along z, over the last ``repeat`` samples.  Its
seeded mode is u_y's sin(2 pi x / L) component; averaging sin over a pencil's width shrinks it by
sinc(pi / bins), which is divided out, so the mode is the amplitude of the flow (what wave.txt reduces).  The
rest is the rms, over the pencils and the three components, of the field with the mode taken out.  Both are
in the thermal speed at the snapshot, v_T(t) = v_T(0) sqrt(T/T0).  Thermal noise alone gives each pencil's
component an rms of 1/sqrt(2 n) v_T(t) for n spheres in a pencil at one sample, and 1/sqrt(2 n repeat) if
the samples were independent: a rest within that range is noise, above it a structure beyond the seeded
mode (other modes grown, or the mode turned nonlinear).

Fluctuating hydrodynamics predicts that structure.  A pencil spans the box in z, so it sees the modes with
k_z = 0, each weighed by S(n)^2 = sinc^2(n_x / bins) sinc^2(n_y / bins) (k = 2 pi n / L); summed over them
all with their thermal energy the weights give the white noise above (Parseval), and the modes' excess
over equipartition (theory.hydrodynamics.mode_excess: x_perp per transverse component and x_par, noise at
its fluctuation-dissipation value, from equipartition at t = 0) adds, per component and in v_T(t)^2,

    H = (1 / (6 N)) [sum_n S(n)^2 (2 x_perp + x_par) - S(1, 0)^2 x_perp(1)],

the last term the seeded mode's half of its wave vector, which the mode takes out.  So the rest should lie
between sqrt(low^2 + H) and sqrt(high^2 + H), with Table I's coefficients along the seeds' mean T(t).
"""

import math

import numpy as np
import pandas as pd

from theory.hydrodynamics import mode_excess
from theory.statistics import standard_error

from ..config.wave_box import box_gas, box_law
from ..engine.shear_wave_run import FIELD
from .growth import mode_wavenumber

__all__ = ["snapshot", "mode_and_rest", "noise_range", "hydrodynamic_excess", "flow_columns", "with_flow"]


def snapshot(field, t):
    """The pencils of the snapshot nearest to t [tau_c(0)] (one seed's field), with its time."""
    times = np.unique(field["t_over_tauc0"])
    nearest = times[int(np.argmin(np.abs(times - t)))]
    return field[field["t_over_tauc0"] == nearest], float(nearest)


def _grid(snap, column):
    """A snapshot's column as a (bins, bins) array indexed [ix, iy]."""
    bins = FIELD["bins"]
    grid = np.full((bins, bins), np.nan)
    grid[snap["ix"].to_numpy(), snap["iy"].to_numpy()] = snap[column].to_numpy()
    return grid


def mode_and_rest(snap, T_over_T0):
    """(the seeded mode's amplitude, the rest's rms), both over v_T(t) (module docstring)."""
    bins = FIELD["bins"]
    x = (np.arange(bins) + 0.5) / bins
    sin = np.sin(2 * np.pi * x)[:, None]
    uy = _grid(snap, "uy")
    projection = 2 * float(np.mean(uy * sin))
    mode = projection / (math.sin(math.pi / bins) / (math.pi / bins))
    rest = np.stack([_grid(snap, "ux"), uy - projection * sin, _grid(snap, "uz")])
    scale = math.sqrt(T_over_T0)
    return mode / scale, float(np.sqrt(np.mean(rest**2))) / scale


def noise_range(particles):
    """The rms of a pencil's mean velocity component from thermal noise alone, over v_T(t): (samples
    independent, samples identical)."""
    n = particles / FIELD["bins"] ** 2
    return 1 / math.sqrt(2 * n * FIELD["repeat"]), 1 / math.sqrt(2 * n)


def hydrodynamic_excess(gas, k1, particles, t, theta, longitudinal=True):
    """H (module docstring) at the times ``t`` [tau_c(0)] (from 0) of a box of N = ``particles`` whose
    longest mode has k1 l0 = ``k1``, along T/T0 = ``theta`` at t; without ``longitudinal`` modes (a constant
    restitution: the paper has no kappa, mu for it) x_par is taken as 0.  The sum runs over |n_x|, |n_y| <=
    bins: beyond, S^2 < 0.015 and the modes are damped (twice the range moves H of delta03_110 at 100
    tau_c(0) by 0.14 %)."""
    bins = FIELD["bins"]
    n = np.arange(-bins, bins + 1)
    weight = np.outer(np.sinc(n / bins), np.sinc(n / bins)) ** 2
    squares = np.add.outer(n**2, n**2)
    total = np.zeros(len(t))
    excess = {}
    for n2 in np.unique(squares[squares > 0]):
        mode = mode_excess(gas, k1 * math.sqrt(n2), t, theta=theta, longitudinal=longitudinal)
        excess[n2] = mode["transverse"].to_numpy()
        along = mode["longitudinal"].to_numpy() if longitudinal else 0.0
        total += weight[squares == n2].sum() * (2 * excess[n2] + along)
    seeded = weight[bins + 1, bins] * excess[1]
    return (total - seeded) / (6 * particles)


def flow_columns(fields, runs, peak_t, box, wave):
    """A box's summary columns: at the snapshot nearest the measured peak ``peak_t`` and at the last one, the
    time, the mode and the rest (seed mean and standard error), the thermal noise's range, and the range
    fluctuating hydrodynamics predicts for the rest (:func:`hydrodynamic_excess`).  ``fields`` and ``runs``:
    the seeds' snapshots and wave tables, in the same order; ``box``, ``wave``: the study's box and its
    engine.shear_wave_run.ShearWave."""
    particles = wave.case.particles
    times = np.unique(fields[0]["t_over_tauc0"])
    at = {"peak": times[int(np.argmin(np.abs(times - peak_t)))], "end": times[-1]}
    temperatures = np.array([[_temperature(run, t) for t in times] for run in runs])
    low, high = noise_range(particles)
    gas = box_gas(box, wave.case.packing_fraction, "table_I", g2=wave.case.g2)
    grid = np.concatenate([[0.0], times])
    theta = np.concatenate([[1.0], temperatures.mean(0)])
    excess = hydrodynamic_excess(gas, mode_wavenumber(wave), particles, grid, theta, "delta" in box_law(box))
    row = {"flow_noise_low": low, "flow_noise_high": high}
    for when, t in at.items():
        i = int(np.searchsorted(times, t))
        mode, rest = np.array(
            [mode_and_rest(snapshot(field, t)[0], T[i]) for field, T in zip(fields, temperatures, strict=True)]
        ).T
        row.update(
            {
                f"flow_t_{when}": float(t),
                f"flow_mode_{when}": mode.mean(),
                f"flow_mode_{when}_err": standard_error(mode),
                f"flow_rest_{when}": rest.mean(),
                f"flow_rest_{when}_err": standard_error(rest),
                f"flow_rest_predicted_{when}_low": math.sqrt(low**2 + excess[i + 1]),
                f"flow_rest_predicted_{when}_high": math.sqrt(high**2 + excess[i + 1]),
            }
        )
    return row


def _temperature(run, t):
    """T/T0 of a seed's wave table at the snapshot's time t."""
    T = run.loc[np.isclose(run["t_over_tauc0"], t, rtol=1e-9, atol=1e-9), "T_over_T0"]
    if len(T) != 1:
        raise ValueError(f"the wave table of seed {int(run['seed'].iloc[0])} has no sample at t = {t:g}")
    return float(T.iloc[0])


def with_flow(summary, fields, runs, boxes):
    """The study's summary (instability.growth.study_tables) with each box's :func:`flow_columns`.
    ``fields``, ``runs``: {box: the seeds' snapshots}, {box: the seeds' wave tables}; ``boxes``: {box: (its
    configuration, its ShearWave)}."""
    rows = [flow_columns(fields[r.box], runs[r.box], r.peak_t, *boxes[r.box]) for r in summary.itertuples()]
    return pd.concat([summary, pd.DataFrame(rows, index=summary.index)], axis=1)
