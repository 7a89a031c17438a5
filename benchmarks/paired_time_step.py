"""The adaptive time step against the fixed one, run by run from the same initial states: the paired
differences of T/T0 and a2 at 5, 10, 20 tau_c(0) and t_max, with standard errors over the seeds, and
the steps each run took.

    snakemake -d ADAPTIVE --configfile C                                   # the default: adaptive
    snakemake -d FIXED --configfile C --config adaptive_time_step=False
    python benchmarks/paired_time_step.py ADAPTIVE FIXED

Both folders must hold the same cases and seeds (the same initial states: the initial state does not
depend on the time-step setting).
"""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "workflow")]

from hcs_pipeline.analysis.attribution import attribution_times  # noqa: E402


def _same_start(adaptive, fixed, seeds):
    data = [s.with_name("initial.data") for s in seeds]
    return all((adaptive / d).read_bytes() == (fixed / d).read_bytes() for d in data)


def paired(adaptive, fixed):
    rows = []
    for case in sorted(p.name for p in (adaptive / "results/hcs").iterdir() if (p / "seed1").is_dir()):
        seeds = [
            s.relative_to(adaptive) for s in sorted((adaptive / "results/hcs" / case).glob("seed*/timeseries.csv"))
        ]
        if not _same_start(adaptive, fixed, seeds):
            raise SystemExit(f"{case}: the two folders start from different states")
        runs = {folder: [pd.read_csv(folder / s) for s in seeds] for folder in (adaptive, fixed)}
        stats = [json.loads((adaptive / s).with_name("run.json").read_text()) for s in seeds]
        saved = np.mean([1 - r["steps"] / r["steps_fixed_dt"] for r in stats])
        for t in attribution_times(runs[adaptive][0]["t_over_tauc0"].iloc[-1]):
            row = {"case": case, "t_over_tauc0": t, "seeds": len(seeds), "steps_saved": saved}
            for q in ("T_over_T0", "a2"):
                a, f = (np.array([np.interp(t, r["t_over_tauc0"], r[q]) for r in runs[x]]) for x in (adaptive, fixed))
                row[f"{q}_fixed"], row[f"{q}_seed_spread"] = f.mean(), f.std(ddof=1)
                row[f"{q}_diff"], row[f"{q}_diff_err"] = (a - f).mean(), (a - f).std(ddof=1) / len(f) ** 0.5
            rows.append(row)
    return pd.DataFrame(rows)


if __name__ == "__main__":
    table = paired(Path(sys.argv[1]), Path(sys.argv[2]))
    print(table.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
