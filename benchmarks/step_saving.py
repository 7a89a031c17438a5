"""Steps the adaptive time step saves, case by case: runs the pipeline on a configuration's cases, one
seed each and optionally fewer particles, and tabulates the steps taken against the steps at the time
step of t = 0.

    python benchmarks/step_saving.py DIR [--configfile config/full.yaml] [--particles 2000] [--cores 2]

The saving depends on how far the gas cools, T(t)/T0, which hardly depends on N; the column
``from_T`` is 1 - mean over the samples of (T/T0)^(1/10), the saving if the fastest particle's speed
followed the thermal speed exactly.
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "workflow")]

from hcs_pipeline.config.validation import validate_config  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path)
    parser.add_argument("--configfile", default=str(ROOT / "config/full.yaml"))
    parser.add_argument("--particles", type=int, default=None, help="instead of each case's N")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args(argv)
    config = yaml.safe_load(Path(args.configfile).read_text())
    for case in config["cases"]:
        case["seeds"] = case["seeds"][:1]
        if args.particles:
            case["particles"] = args.particles
    args.folder.mkdir(parents=True, exist_ok=True)
    path = args.folder / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    validate_config(config)  # the family members too
    targets = [f"results/hcs/{c['name']}/seed{c['seeds'][0]}/timeseries.csv" for c in config["cases"]]
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(args.folder)]
    subprocess.run(
        [*cmd, "--configfile", str(path), "--cores", str(args.cores), *targets, "--quiet", "all"], check=True
    )
    rows = []
    for case, target in zip(config["cases"], targets, strict=True):
        run = json.loads((args.folder / target).with_name("run.json").read_text())
        T = pd.read_csv(args.folder / target)["T_over_T0"].to_numpy()[1:]
        rows.append(
            {
                "case": case["name"],
                "N": case["particles"],
                "t_max": case["t_max"],
                "T_end/T0": T[-1],
                "steps_fixed_dt": run["steps_fixed_dt"],
                "steps": run["steps"],
                "saved": 1 - run["steps"] / run["steps_fixed_dt"],
                "from_T": 1 - (T**0.1).mean(),
            }
        )
    table = pd.DataFrame(rows)
    total = 1 - table["steps"].sum() / table["steps_fixed_dt"].sum()
    print(table.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    fixed = table["steps_fixed_dt"].sum()
    print(f"all cases: {table['steps'].sum()} steps instead of {fixed}, {100 * total:.1f}% saved")


if __name__ == "__main__":
    main()
