"""What a cooling run costs, and what the adaptive time step saves: one case, one seed, run several ways
side by side, in rotating order, for several rounds.

    python benchmarks/hcs_cost.py DIR [--case delta01] [--rounds 3] [--configfile config/config.yaml]
                                      [--engine liggghts|lammps] [--baseline OTHER_CHECKOUT] [--output FILE.json]

- ``bare``: the engine alone on its in.hcs, with the -var arguments the rule passes, at the fixed time step
  (``engine_command``; no Python around it);
- ``fixed``: the pipeline's rule run_hcs through Snakemake (``--forcerun run_hcs``), with
  ``adaptive_time_step: false``;
- ``adaptive``: the same rule with the adaptive time step (the default);
- ``baseline`` (with ``--baseline``): the rule with the adaptive step from another checkout of the project
  (its own Snakefile, decks and code, in DIR/baseline): what a change costs or saves, measured beside it.

DIR becomes a Snakemake working directory holding the one case (``--engine``: run in that engine); the
initial state is made by the pipeline once.  Printed per run: the wall time of the whole command (for a
rule, the snakemake process: start-up, DAG, the job), of the rule's job (Snakemake's benchmark of run_hcs)
and of the engine's loop; the steps and the particle-steps per second of the loop; for a rule, the seconds
of each phase of the job (run.json's ``phase_s``).  Then, each the median over the rounds of the ratio
within a round: the rule's job over the bare engine (the rule's overhead per run), the whole snakemake
command over the bare engine (with the once-per-command start-up), each rule's job over its own loop, and
adaptive over fixed (time and steps) and over the baseline (job and loop).  ``--output``: every run's figures
and both checkouts' commits as JSON, which ``tools/results_document.py --cost`` tabulates.
"""

import argparse
import json
import math
import statistics
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "workflow")]

from hcs_pipeline.config.settings import case_setup  # noqa: E402
from hcs_pipeline.config.validation import validate_config  # noqa: E402
from hcs_pipeline.engine.engines import ENGINES, engine_named  # noqa: E402
from hcs_pipeline.engine.hcs_run import run_variables  # noqa: E402
from hcs_pipeline.engine.process import engine_command, loop_timing  # noqa: E402

MODES = ("bare", "fixed", "adaptive")


def _snakemake(root, folder, config, *args):
    path = folder / f"config_{config['adaptive_time_step']}.yaml"
    path.write_text(yaml.safe_dump(config))
    cmd = [sys.executable, "-m", "snakemake", "-s", str(root / "Snakefile"), "-d", str(folder)]
    cmd += ["--configfile", str(path), "--cores", "1", *args, "--quiet", "all"]
    subprocess.run(cmd, check=True, capture_output=True, text=True)


def prepare(root, folder, configfile, name, engine=None):
    """The config of the one case (in ``engine``, if given), both ways, and its initial state (seed 1), made by
    the checkout ``root`` in ``folder``."""
    config = yaml.safe_load(Path(configfile).read_text())
    case = {**next(c for c in config["cases"] if c["name"] == name), "seeds": [1]}
    config["cases"] = [{**case, "engine": engine} if engine else case]
    folder.mkdir(parents=True, exist_ok=True)
    configs = {}
    for adaptive in (False, True):
        configs[adaptive] = {**config, "adaptive_time_step": adaptive}
    _snakemake(root, folder, configs[True], f"results/hcs/{name}/seed1/initial.json")
    _snakemake(root, folder, configs[True], f"results/hcs/{name}/seed1/moments.txt")  # a warm-up
    return configs


def run_bare(folder, config, name):
    """The case's engine on its in.hcs by hand: the fixed time step, all samples in one segment."""
    checked = json.loads(json.dumps(config))
    validate_config(checked)
    setup = case_setup(checked, checked["cases"][0])
    engine = engine_named(setup.engine)
    seed = folder / f"results/hcs/{name}/seed1"
    work = folder / "bare"
    work.mkdir(exist_ok=True)
    (work / "initial.data").write_bytes((seed / "initial.data").read_bytes())
    initial = json.loads((seed / "initial.json").read_text())
    variables = {**run_variables(setup, initial), "adaptive": 0, "first": 1, "last": setup.samples}
    script = Path(engine.inputs(ROOT, "in.hcs")[0])
    argv = engine_command(script, {"inputs": script.parent, **variables}, engine=engine)
    subprocess.run(argv, cwd=work, check=True, capture_output=True)
    loop, steps, atoms, _ = loop_timing((work / engine.log).read_text())
    return steps, atoms * steps / loop, math.nan, loop, {}


def run_rule(root, folder, config, name):
    target = f"results/hcs/{name}/seed1/moments.txt"
    _snakemake(root, folder, config, target, "--forcerun", "run_hcs")  # targets first
    stats = json.loads((folder / f"results/hcs/{name}/seed1/run.json").read_text())
    job = pd.read_csv(folder / f"results/benchmarks/run_hcs/{name}_seed1.tsv", sep="\t")["s"].iloc[0]
    return stats["steps"], stats["particle_steps_per_s"], float(job), stats["wall_s"], stats.get("phase_s", {})


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path)
    parser.add_argument("--case", default="delta01")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--configfile", default=str(ROOT / "config/config.yaml"))
    parser.add_argument("--engine", choices=sorted(ENGINES), help="run the case in this engine (default: its own)")
    parser.add_argument("--baseline", type=Path, help="another checkout: its rule run_hcs joins the rotation")
    parser.add_argument("--output", type=Path, help="write every run's figures and the commits as JSON")
    args = parser.parse_args(argv)
    configs = prepare(ROOT, args.folder, args.configfile, args.case, args.engine)
    runners = {
        "bare": lambda: run_bare(args.folder, configs[False], args.case),
        "fixed": lambda: run_rule(ROOT, args.folder, configs[False], args.case),
        "adaptive": lambda: run_rule(ROOT, args.folder, configs[True], args.case),
    }
    if args.baseline:
        baseline = args.folder / "baseline"
        base_configs = prepare(args.baseline.resolve(), baseline, args.configfile, args.case, args.engine)
        runners["baseline"] = lambda: run_rule(args.baseline.resolve(), baseline, base_configs[True], args.case)
    modes = tuple(runners)
    results = {mode: [] for mode in modes}
    records = []
    for r in range(args.rounds):
        for mode in modes[r % len(modes) :] + modes[: r % len(modes)]:  # rotating order: no mode always runs first
            start = time.perf_counter()
            steps, rate, job, loop, phases = runners[mode]()
            wall = time.perf_counter() - start
            results[mode].append((wall, steps, rate, job, loop))
            records.append(
                {"round": r + 1, "mode": mode, "command_s": wall, "steps": steps, "particle_steps_per_s": rate}
                | {"job_s": job, "loop_s": loop, "phase_s": phases}
            )
            phase_text = ", ".join(f"{k} {v:.2f} s" for k, v in phases.items())
            print(
                f"round {r + 1} {mode:>8}: {wall:6.2f} s the command, {job:6.2f} s the job, {loop:6.2f} s the engine's "
                f"loop; {steps} steps, {rate:.3g} particle-steps/s" + (f"; {phase_text}" if phase_text else ""),
                flush=True,
            )

    def median_ratio(a, b, i=0, j=None):
        """Median over the rounds of field i of mode a over field j (default i) of mode b."""
        j = i if j is None else j
        return statistics.median(x[i] / y[j] for x, y in zip(results[a], results[b], strict=True))

    print(f"case {args.case}, {args.rounds} rounds; medians of the ratios within a round:")
    print(f"  rule's job (fixed dt) / bare engine:        {median_ratio('fixed', 'bare', 3, 0):.3f}")
    print(f"  snakemake command (fixed dt) / bare:        {median_ratio('fixed', 'bare'):.3f}")
    for mode in modes[1:]:
        print(f"  rule's job / its loop ({mode}):{' ' * (19 - len(mode))}{median_ratio(mode, mode, 3, 4):.3f}")
    print(f"  adaptive / fixed dt, the job:               {median_ratio('adaptive', 'fixed', 3):.3f}")
    print(f"  adaptive / fixed dt, the engine's loop:     {median_ratio('adaptive', 'fixed', 4):.3f}")
    print(f"  adaptive / fixed dt, steps:                 {median_ratio('adaptive', 'fixed', 1):.3f}")
    if "baseline" in results:
        print(f"  adaptive / baseline, the job:               {median_ratio('adaptive', 'baseline', 3):.3f}")
        print(f"  adaptive / baseline, the engine's loop:     {median_ratio('adaptive', 'baseline', 4):.3f}")
    for mode in modes:
        wall, rate = (statistics.median(x[i] for x in results[mode]) for i in (0, 2))
        print(f"  {mode:>8}: median {wall:.2f} s, {rate:.3g} particle-steps/s")
    if args.output:
        engine = configs[True]["cases"][0].get("engine", configs[True].get("engine", "liggghts"))
        record = {"case": args.case, "configfile": Path(args.configfile).name, "engine": engine}
        record |= {"commit": _commit(ROOT), "baseline_commit": _commit(args.baseline) if args.baseline else None}
        record |= {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "runs": records}
        args.output.write_text(json.dumps(record, indent=1, default=float))


def _commit(checkout):
    out = subprocess.run(["git", "-C", str(checkout), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    return out.stdout.strip() or None


if __name__ == "__main__":
    main()
