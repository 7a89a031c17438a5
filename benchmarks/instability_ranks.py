"""What MPI ranks buy an instability run: one seed of a box of config/instability.yaml (its N, dt, contact),
cut to ``T_MAX`` tau_c(0), with its flow field (engine.shear_wave_run.run_wave), on 1 or more ranks.

    python benchmarks/instability_ranks.py DIR BOX TASKS [T_MAX]   # one run in DIR; prints its wall time (T_MAX >= 15)

Time it with 1 and with 2 ranks side by side (paired, alternating) on an otherwise idle machine: the ratio
of the wall times is the speed-up of one run.  The study runs its jobs side by side, one rank each, so on 2
cores a second rank pays only where the last long job runs alone.
"""

import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "workflow")]

from hcs_pipeline.config.validation import validate_config  # noqa: E402
from hcs_pipeline.config.wave_box import instability_settings, instability_wave  # noqa: E402
from hcs_pipeline.engine.shear_wave_run import run_wave  # noqa: E402


def main(argv):
    folder, box, tasks = Path(argv[0]), argv[1], int(argv[2])
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    config.update(yaml.safe_load((ROOT / "config/instability.yaml").read_text()))
    for b in config["instability"]["boxes"]:
        b["t_max"] = float(argv[3]) if len(argv) > 3 else b["t_max"]
    validate_config(config)
    wave = instability_wave(instability_settings(config, box), box)
    folder.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    run_wave(ROOT / "liggghts_inputs/in.shear_wave", wave, 1, folder / f"seed{tasks}.csv", folder / "field.csv", tasks)
    wall = time.perf_counter() - start
    s = wave.case
    print(f"{box}: N = {s.particles}, {s.samples * s.sample_every} steps, {tasks} rank(s): {wall:.2f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
