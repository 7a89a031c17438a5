"""The cross-check of the two DEM engines: the same case, the same initial states and seeds, run in LIGGGHTS
and in LAMMPS, compared seed by seed.

Both engines integrate the same force law with the same velocity Verlet from the same state, so their runs
agree to rounding at first and then part (a gas is chaotic): after some tens of collisions they are two
independent runs of one gas.  Pairing by seed removes the initial state's share of the scatter while the
runs still agree and costs nothing after.  Each quantity's difference, LAMMPS - LIGGGHTS (relative for T),
is averaged over the seeds with its standard error; its t statistic has n - 1 degrees of freedom.

:func:`paired` gives it at every sample time, :func:`summary` per window (the comparison's early and late
windows, each seed's mean over the window first) with the verdict: the engines agree when no window of any
quantity is beyond the two-sided 95 % point of Student's t (:data:`LEVEL`).  At single times the fraction
beyond that point is given too (5 % by chance alone; neighbouring times are correlated).
"""

import numpy as np
import pandas as pd
from scipy import stats

__all__ = ["QUANTITIES", "LEVEL", "PHASES", "paired", "summary", "costs", "job_costs"]

#: What is compared (timeseries.csv's columns): T relative, the others as differences.  The shares are part
#: (iv)'s measured shares (analysis.molecular_chaos), in per cent of T.
QUANTITIES = (
    "T_over_T0",
    "a2",
    "a3",
    "share_rate",
    "share_impact",
    "share_realised",
    "share_uncounted",
    "share_flow",
    "share_stored",
)
LEVEL = 0.95


def _differences(lammps, liggghts, quantity):
    """(seeds, times) LAMMPS - LIGGGHTS of ``quantity`` (T: the ratio minus one)."""
    a = np.stack([run[quantity].to_numpy(dtype=float) for run in lammps])
    b = np.stack([run[quantity].to_numpy(dtype=float) for run in liggghts])
    return a / b - 1 if quantity == "T_over_T0" else a - b


def _mean_err(d):
    n = np.sum(np.isfinite(d), axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.nanmean(d, axis=0), np.nanstd(d, axis=0, ddof=1) / np.sqrt(n), n


def _check_pairs(lammps, liggghts):
    if len(lammps) != len(liggghts) or len(lammps) < 2:
        raise ValueError(f"{len(lammps)} LAMMPS and {len(liggghts)} LIGGGHTS runs: the pairs need two seeds or more")
    times = liggghts[0]["t_over_tauc0"].to_numpy()
    for run in (*lammps, *liggghts):
        if not np.array_equal(run["t_over_tauc0"].to_numpy(), times):
            raise ValueError("the runs of a pair have different sample times: not the same case")
    return times


def paired(lammps, liggghts):
    """Per sample time: t_over_tauc0 and, per quantity q, q_diff, q_err and q_t (LAMMPS - LIGGGHTS,
    paired by seed: the lists hold the same seeds in the same order)."""
    out = {"t_over_tauc0": _check_pairs(lammps, liggghts)}
    for q in QUANTITIES:
        mean, err, _ = _mean_err(_differences(lammps, liggghts, q))
        with np.errstate(invalid="ignore", divide="ignore"):
            out.update({f"{q}_diff": mean, f"{q}_err": err, f"{q}_t": mean / err})
    return pd.DataFrame(out)


def summary(lammps, liggghts, windows):
    """Per quantity and window ({name: (start, end)} in tau_c(0)): the paired difference of the seeds'
    window means (diff, err, t), the 95 % point of t, whether it is beyond, and the fraction of the
    window's sample times beyond it (the first sample, t = 0, is the same state in both and left out)."""
    times = _check_pairs(lammps, liggghts)
    n = len(lammps)
    critical = stats.t.ppf(0.5 + LEVEL / 2, n - 1)
    rows = []
    for q in QUANTITIES:
        d = _differences(lammps, liggghts, q)
        mean_t, err_t, _ = _mean_err(d)
        for name, (start, end) in windows.items():
            inside = (times > 0) & (times >= start) & (times <= end)
            if not inside.any() or not np.isfinite(d[:, inside]).any():
                continue
            per_seed = np.nanmean(d[:, inside], axis=1)
            mean, err, _ = _mean_err(per_seed[:, None])
            t = float(mean[0] / err[0]) if err[0] > 0 else 0.0
            with np.errstate(invalid="ignore", divide="ignore"):
                beyond_times = np.abs(mean_t[inside] / err_t[inside]) > critical
            rows.append(
                {
                    "quantity": q,
                    "window": name,
                    "diff": float(mean[0]),
                    "err": float(err[0]),
                    "t": t,
                    "critical_t": critical,
                    "beyond": bool(abs(t) > critical),
                    "fraction_of_times_beyond": float(np.mean(beyond_times)),
                    "seeds": n,
                }
            )
    return pd.DataFrame(rows)


#: The phases of a run's job (run.json's phase_s, engine.hcs_run.Phases) beside the engine's own loop.
PHASES = ("engine_process", "contact_dump", "pair_distances", "checkpoint", "collisions")


def costs(lammps_stats, liggghts_stats, lammps_jobs, liggghts_jobs):
    """The cost of each engine, paired by seed: particle-steps per second of the engine's own loop (run.json)
    and the job's wall time (Snakemake's benchmark, seconds), means over the seeds, and the paired ratios
    LAMMPS / LIGGGHTS with their standard errors; and per engine where the job's time beyond the loop went:
    ``<engine>_overhead`` = job / loop - 1, and each phase's seconds (mean), of which ``engine_process``
    holds the loop."""
    stats = {"lammps": lammps_stats, "liggghts": liggghts_stats}
    jobs = {"lammps": np.asarray(lammps_jobs, dtype=float), "liggghts": np.asarray(liggghts_jobs, dtype=float)}
    rate = {engine: np.array([s["particle_steps_per_s"] for s in runs]) for engine, runs in stats.items()}
    out = {}
    for name, values in (("particle_steps_per_s", rate), ("job_s", jobs)):
        ratio, ratio_err, _ = _mean_err(values["lammps"] / values["liggghts"])
        out.update(
            {
                f"lammps_{name}": float(values["lammps"].mean()),
                f"liggghts_{name}": float(values["liggghts"].mean()),
                f"{name}_ratio": float(ratio),
                f"{name}_ratio_err": float(ratio_err),
            }
        )
    for engine, runs in stats.items():
        loop = np.array([s["wall_s"] for s in runs])
        out[f"{engine}_overhead"] = float(np.mean(jobs[engine] / loop - 1))
        for phase in PHASES:
            out[f"{engine}_{phase}_s"] = float(np.mean([s.get("phase_s", {}).get(phase, np.nan) for s in runs]))
    return out


def job_costs(runs):
    """Where the jobs of a study's runs spend their time beyond the engine's loop, per case, medians over its
    runs: ``runs`` holds (case, run.json's stats, the job's wall seconds from Snakemake's benchmark).  Columns:
    ``runs``, ``loop_s`` (the engine's loop), ``job_s``, ``overhead`` (job / loop - 1), ``engine_beyond_loop_s``
    (the engine's process less its loop: start, set-up, snapshots, restart), each other phase's seconds
    (:data:`PHASES`), and ``rest_s``, the job less all its phases (the Python process, imports, checks,
    provenance)."""
    rows = []
    for case, run, job in runs:
        phases = {phase: run["phase_s"].get(phase, 0.0) for phase in PHASES}
        row = {"case": case, "loop_s": run["wall_s"], "job_s": float(job), "overhead": job / run["wall_s"] - 1}
        row["engine_beyond_loop_s"] = phases.pop("engine_process") - run["wall_s"]
        row |= {f"{phase}_s": seconds for phase, seconds in phases.items()}
        row["rest_s"] = job - run["wall_s"] - row["engine_beyond_loop_s"] - sum(phases.values())
        rows.append(row)
    table = pd.DataFrame(rows)
    medians = table.groupby("case", sort=False).median()
    return medians.assign(runs=table.groupby("case", sort=False).size()).reset_index()
