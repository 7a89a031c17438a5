"""What a checkpoint costs: one cooling run of N = 10^4 (delta = 0.1, phi = 0.05) cut into a given number
of segments, each ending with a LIGGGHTS restart file (hcs_pipeline.engine.hcs_run.run_hcs).

    python benchmarks/checkpoint_cost.py prepare DIR          # the initial state, once
    python benchmarks/checkpoint_cost.py run DIR SEGMENTS     # one run; prints wall time and restart size

Time the run with 1 and with S segments side by side (paired, alternating); the difference of the
medians over S - 1 is the cost of one checkpoint.  The restart file's size is printed by `run`.
"""

import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "workflow")]

from hcs_pipeline.config.cost_model import liggghts_seconds  # noqa: E402
from hcs_pipeline.config.settings import case_setup  # noqa: E402
from hcs_pipeline.config.validation import validate_config  # noqa: E402
from hcs_pipeline.engine import checkpoint  # noqa: E402
from hcs_pipeline.engine.hcs_run import run_hcs  # noqa: E402
from hcs_pipeline.engine.initial_state import make_initial_state  # noqa: E402

CONFIG = {
    "material": {"youngs_modulus": 1.0e9, "poisson_ratio": 0.3, "density": 2500.0, "diameter": 1.0e-3},
    "cases": [
        {"name": "bench", "delta": 0.1, "packing_fraction": 0.05, "particles": 10000, "seeds": [1, 2], "t_max": 2}
    ],
}


def setup():
    config = json.loads(json.dumps(CONFIG))
    validate_config(config)
    return case_setup(config, config["cases"][0])


def main(argv):
    s = setup()
    folder = Path(argv[1])
    if argv[0] == "prepare":
        folder.mkdir(parents=True, exist_ok=True)
        make_initial_state(s, 1, folder / "initial.data", folder / "initial.json")
        return
    segments = int(argv[2])
    minutes = liggghts_seconds(s) / segments / 60
    initial = json.loads((folder / "initial.json").read_text())
    out = folder / f"run{segments}"
    sizes = []
    commit = checkpoint.CheckpointFolder.commit

    def measured_commit(self, sample, restart, rows, log_text):
        sizes.append(Path(restart).stat().st_size)
        return commit(self, sample, restart, rows, log_text)

    checkpoint.CheckpointFolder.commit = measured_commit
    start = time.perf_counter()
    stats = run_hcs(
        ROOT / "liggghts_inputs/in.hcs",
        s,
        folder / "initial.data",
        initial,
        out / "moments.txt",
        out / "log.liggghts",
        checkpoint_minutes=minutes,
    )
    wall = time.perf_counter() - start
    print(
        f"N = {s.particles}, {stats['steps']} steps in {stats['segments']} segments: {wall:.2f} s "
        f"(LIGGGHTS loop {stats['wall_s']:.2f} s), restart file {sizes[-1] / 1e6:.2f} MB"
    )


if __name__ == "__main__":
    main(sys.argv[1:])
