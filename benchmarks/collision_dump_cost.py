"""What the collision diagnostics cost, in each engine: one cooling run of a case with and without the contact
dump, in LIGGGHTS and in LAMMPS, side by side in rotating order, and each engine's dump read into sightings.

    python benchmarks/collision_dump_cost.py DIR [--case delta01] [--t-max 10] [--rounds 5]

Every run reads the same initial state with the same -var values and has the Fourier shells (they are part of
every run); the only differences are the engine and ``contact_stride`` (0: no dump).  Printed per round: each
engine's loop time both ways; then the medians over the rounds of the ratios within a round (dump / no dump per
engine, LAMMPS / LIGGGHTS both ways), and the time the pipeline takes to read one dump of each engine into
sightings (``Engine.read_contacts``) and to rebuild the collisions.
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
from hcs_pipeline.engine.engines import LAMMPS, LIGGGHTS  # noqa: E402
from hcs_pipeline.engine.hcs_run import run_variables  # noqa: E402
from hcs_pipeline.engine.initial_state import make_initial_state  # noqa: E402
from hcs_pipeline.engine.process import engine_command, loop_timing  # noqa: E402
from hcs_pipeline.rundata.moments import read_moments  # noqa: E402
from hcs_pipeline.rundata.rebuilt_collisions import ContactForce, collisions, step_lengths, step_times  # noqa: E402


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
    runs = {
        (engine, dump): {**variables, **engine.run_variables(setup), **({} if dump else {"contact_stride": 0})}
        for engine in (LIGGGHTS, LAMMPS)
        for dump in (True, False)
    }
    order = list(runs)
    loops = {run: [] for run in runs}
    for k in range(args.rounds):
        for engine, dump in order[k % 4 :] + order[: k % 4]:  # rotating: no run always first
            script = Path(engine.inputs(ROOT, "in.hcs")[0])
            argv = engine_command(script, {"inputs": script.parent, **runs[engine, dump]}, engine=engine)
            subprocess.run(argv, cwd=args.dir, capture_output=True, check=True)
            loops[engine, dump].append(loop_timing((args.dir / engine.log).read_text())[0])
        print(
            f"round {k + 1}: "
            + ", ".join(f"{e.title} {'dump' if d else 'no dump'} {loops[e, d][-1]:.2f} s" for e, d in runs),
            flush=True,
        )

    def median_ratio(a, b):
        ratios = [x / y for x, y in zip(loops[a], loops[b], strict=True)]
        return f"median {statistics.median(ratios):.3f} (min {min(ratios):.3f}, max {max(ratios):.3f})"

    for engine in (LIGGGHTS, LAMMPS):
        print(f"{engine.title} loop, dump / no dump: {median_ratio((engine, True), (engine, False))}")
    for dump in (True, False):
        print(
            f"LAMMPS / LIGGGHTS loop, {'dump' if dump else 'no dump'}: {median_ratio((LAMMPS, dump), (LIGGGHTS, dump))}"
        )
    force = ContactForce.of(setup)
    for engine in (LIGGGHTS, LAMMPS):
        script = Path(engine.inputs(ROOT, "in.hcs")[0])
        argv = engine_command(script, {"inputs": script.parent, **runs[engine, True]}, engine=engine)
        subprocess.run(argv, cwd=args.dir, capture_output=True, check=True)
        moments = read_moments(args.dir / "moments.txt", setup, initial)
        start = time.perf_counter()
        sightings = engine.read_contacts(args.dir, setup, force, step_lengths(moments))
        read = time.perf_counter() - start
        start = time.perf_counter()
        table = collisions(sightings, step_times(moments), force, setup.material, variables["contact_stride"])
        rebuild = time.perf_counter() - start
        size = sum(f.stat().st_size for f in args.dir.glob("contact*.txt")) / 1e6
        counts = f"{len(sightings)} sightings, {len(table)} collisions"
        print(f"{engine.title} dump {size:.1f} MB, {counts}: read {read:.2f} s, rebuilt {rebuild:.2f} s")
        for dump_file in args.dir.glob("contact*.txt"):
            dump_file.unlink()


if __name__ == "__main__":
    main()
