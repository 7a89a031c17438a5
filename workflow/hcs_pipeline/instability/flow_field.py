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
"""

import math

import numpy as np
import pandas as pd

from theory.statistics import standard_error

from ..engine.shear_wave_run import FIELD

__all__ = ["snapshot", "mode_and_rest", "noise_range", "flow_columns", "with_flow"]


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


def flow_columns(fields, runs, peak_t, particles):
    """A box's summary columns: at the snapshot nearest the measured peak ``peak_t`` and at the last one, the
    time, the mode and the rest (seed mean and standard error), and the thermal noise's range for N =
    ``particles``.  ``fields`` and ``runs``: the seeds' snapshots and wave tables, in the same order."""
    row = {}
    last = float(fields[0]["t_over_tauc0"].max())
    for when, t in (("peak", peak_t), ("end", last)):
        values = []
        for field, run in zip(fields, runs, strict=True):
            snap, at = snapshot(field, t)
            T = run.loc[np.isclose(run["t_over_tauc0"], at, rtol=1e-9, atol=1e-9), "T_over_T0"]
            if len(T) != 1:
                raise ValueError(f"the wave table of seed {int(run['seed'].iloc[0])} has no sample at t = {at:g}")
            values.append(mode_and_rest(snap, float(T.iloc[0])))
        mode, rest = np.array(values).T
        row.update(
            {
                f"flow_t_{when}": at,
                f"flow_mode_{when}": mode.mean(),
                f"flow_mode_{when}_err": standard_error(mode),
                f"flow_rest_{when}": rest.mean(),
                f"flow_rest_{when}_err": standard_error(rest),
            }
        )
    row["flow_noise_low"], row["flow_noise_high"] = noise_range(particles)
    return row


def with_flow(summary, fields, runs):
    """The study's summary (instability.growth.study_tables) with each box's :func:`flow_columns`.
    ``fields``, ``runs``: {box: the seeds' snapshots}, {box: the seeds' wave tables}."""
    rows = [flow_columns(fields[r.box], runs[r.box], r.peak_t, r.particles) for r in summary.itertuples()]
    return pd.concat([summary, pd.DataFrame(rows, index=summary.index)], axis=1)
