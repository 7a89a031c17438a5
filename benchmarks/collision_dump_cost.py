"""What the collision diagnostics cost: one cooling run of a case with and without the contact dump,
side by side in alternating order, and the rule's reduction of the dump to sightings.

    python benchmarks/collision_dump_cost.py DIR [--case delta01] [--t-max 10] [--rounds 5]

Both runs read the same initial state and have the Fourier shells (they are part of every run); the
only difference is ``contact_stride`` (0: no dump).  Printed per round: LIGGGHTS's loop time of each,
then the median over the rounds of the ratio within a round, and the time the pipeline takes to read
one dump into sightings (collisions.read_contact_dump) and to rebuild the collisions.
"""

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "workflow")]

from hcs_pipeline.config.settings import case_setup  # noqa: E402
from hcs_pipeline.config.validation import validate_config  # noqa: E402
from hcs_pipeline.engine.hcs_run import run_variables  # noqa: E402
from hcs_pipeline.engine.initial_state import make_initial_state  # noqa: E402
from hcs_pipeline.engine.process import engine_command, loop_timing  # noqa: E402
from hcs_pipeline.rundata.moments import read_moments  # noqa: E402
from hcs_pipeline.rundata.rebuilt_collisions import (  # noqa: E402
    ContactForce,
    collisions,
    read_contact_dump,
    step_lengths,
    step_times,
)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=Path)
    parser.add_argument("--case", default="delta01")
    parser.add_argument("--t-max", type=float, default=10.0)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    validate_config(config)
    case = {**next(c for c in config["cases"] if c["name"] == args.case), "t_max": args.t_max}
    setup = case_setup(config, case)
    args.dir.mkdir(parents=True, exist_ok=True)
    make_initial_state(setup, 1, args.dir / "initial.data", args.dir / "initial.json")
    initial = json.loads((args.dir / "initial.json").read_text())
    variables = {**run_variables(setup, initial), "first": 1, "last": setup.samples, "resume": 0}
    script = ROOT / "liggghts_inputs" / "in.hcs"
    runs = {"dump": variables, "no dump": {**variables, "contact_stride": 0}}
    loops = {name: [] for name in runs}
    for k in range(args.rounds):
        for name in list(runs) if k % 2 == 0 else list(runs)[::-1]:
            argv = engine_command(script, {"inputs": script.parent, **runs[name]})
            subprocess.run(argv, cwd=args.dir, capture_output=True, check=True)
            loops[name].append(loop_timing((args.dir / "log.liggghts").read_text())[0])
        print(f"round {k + 1}: " + ", ".join(f"{n} {loops[n][-1]:.2f} s" for n in runs), flush=True)
    ratios = [a / b for a, b in zip(loops["dump"], loops["no dump"], strict=True)]
    spread = f"min {min(ratios):.3f}, max {max(ratios):.3f}"
    print(f"LIGGGHTS loop, dump / no dump: median {statistics.median(ratios):.3f} ({spread})")
    subprocess.run(
        engine_command(script, {"inputs": script.parent, **variables}), cwd=args.dir, capture_output=True, check=True
    )
    moments = read_moments(args.dir / "moments.txt", setup, initial)
    force = ContactForce.of(setup)
    start = time.perf_counter()
    sightings = read_contact_dump(args.dir / "contacts.txt", setup.box, force, step_lengths(moments))
    read = time.perf_counter() - start
    start = time.perf_counter()
    table = collisions(sightings, step_times(moments), force, setup.material, variables["contact_stride"])
    rebuild = time.perf_counter() - start
    size = (args.dir / "contacts.txt").stat().st_size / 1e6
    counts = f"{len(sightings)} sightings, {len(table)} collisions"
    print(f"dump {size:.1f} MB, {counts}: read {read:.2f} s, rebuilt {rebuild:.2f} s")


if __name__ == "__main__":
    main()
