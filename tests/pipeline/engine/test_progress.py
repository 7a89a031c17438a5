"""Progress lines of a running LIGGGHTS job, from its thermo output, at most every interval seconds."""

import dataclasses

import pytest

from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.progress import Progress

from factories import valid_config


def test_progress_lines_are_rate_limited_and_say_what_is_left(logged):
    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    setup = dataclasses.replace(setup, steps=10 * setup.sample_every)
    now = [0.0]
    logged.clear()
    progress = Progress(setup, interval=30.0, clock=lambda: now[0])
    ke0 = setup.particles * 3 / 2 * setup.T0  # T = T0
    for sample, t, ke in [(0, 0.0, ke0), (1, 10.0, ke0), (3, 31.0, ke0 / 2), (4, 40.0, ke0 / 2), (10, 90.0, ke0 / 4)]:
        now[0] = t
        progress(f"{100 * sample:>8} {setup.particles:>6} {ke:.6e} {sample} 4.2\n")
    progress("Loop time of 90 on 1 procs for 1000 steps with 300 atoms\n")  # not a thermo line
    lines = logged().splitlines()
    assert len(lines) == 2  # at 31 s (the first after 30 s) and at the last sample
    assert lines[0].startswith("progress: 30.0 % (sample 3 of 10, step 300)") and "T/T0 = 0.5," in lines[0]
    assert f"{300 * setup.particles / 31:.2g} particle-steps/s" in lines[0] and "about 1 min 12 s left" in lines[0]
    assert lines[1].startswith("progress: 100.0 %") and "T/T0 = 0.25," in lines[1] and "about 0 s left" in lines[1]


@pytest.mark.liggghts
def test_the_run_log_shows_progress(tiny_run):
    import pandas as pd

    log = (tiny_run / "logs/run_hcs/tiny_seed1.log").read_text()
    final = [line for line in log.splitlines() if line.startswith("progress: 100.0 %")]
    assert final, log[-2000:]
    T_end = float(final[0].split("T/T0 = ")[1].split(",")[0])
    ts = pd.read_csv(tiny_run / "results/hcs/tiny/seed1/timeseries.csv")
    assert T_end == pytest.approx(ts["T_over_T0"].iloc[-1], rel=1e-3)


@pytest.mark.liggghts
def test_progress_arrives_while_the_run_goes(tmp_path, logged):
    # LIGGGHTS fully buffers its stdout into a pipe; stdbuf makes it line-buffered, so progress lines come
    # during the run (several in a run of a few seconds) and the rate is LIGGGHTS's own, not inflated
    import json

    from hcs_pipeline.engine.hcs_run import run_hcs
    from hcs_pipeline.engine.initial_state import make_initial_state

    from paths import IN_HCS

    config = valid_config()
    setup = case_setup(config, {**config["cases"][0], "particles": 2000, "t_max": 6})
    make_initial_state(setup, 1, tmp_path / "i.data", tmp_path / "i.json")
    logged.clear()
    stats = run_hcs(
        IN_HCS,
        setup,
        tmp_path / "i.data",
        json.loads((tmp_path / "i.json").read_text()),
        tmp_path / "m.txt",
        tmp_path / "l.txt",
        progress_interval=0.3,
    )
    lines = [line for line in logged().splitlines() if line.startswith("progress:")]
    assert len(lines) >= 3, lines
    rate = float(lines[-1].split(" particle-steps/s")[0].split(", ")[-1])
    assert 0.5 < rate / stats["particle_steps_per_s"] < 2
