"""The time step that follows the cooling (in.hcs, moments.steps_per_sample): it saves steps, keeps the
samples on the fixed-step time grid, and leaves the cooling unchanged within the seeds' errors.

Its accuracy at the fastest impacts is the binary-collision check: the sweep (test_pipeline_contact)
runs every impact speed g with dt = t_col(g) / n_dt, which is the resolution the adaptive step gives
the fastest impacts of the moment, g_max(t) = g_max(0) v_max(t) / v_max(0).
"""

import json

import numpy as np
import pytest
from scipy import stats

from hcs_pipeline.analysis.timeseries import timeseries
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.hcs_run import run_hcs
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.rundata.moments import read_moments, steps_per_sample

from cores import on_cores
from factories import valid_config
from paths import IN_HCS

SEEDS = range(1, 9)


def test_the_rule_follows_the_fastest_particle():
    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    S = setup.sample_every
    assert steps_per_sample(setup, 2.0, 2.0) == S  # t = 0: the fixed step exactly, despite rounding
    assert steps_per_sample(setup, 2.0 * (1 + 1e-15), 2.0) == S
    assert steps_per_sample(setup, 2.0 / 32, 2.0) == np.ceil(S / 2 - 1e-6)  # (1/32)^(1/5) = 1/2
    assert steps_per_sample(setup, 2.2, 2.0) > S  # a particle faster than at t = 0: shorter steps
    fixed = case_setup({**config, "adaptive_time_step": False}, config["cases"][0])
    assert steps_per_sample(fixed, 0.1, 2.0) == S


def _fixed_and_adaptive(case, seed, work):
    """{adaptive: (steps, timeseries)} of the runs of ``case`` from ``seed``'s state with and without the
    adaptive step."""
    config = valid_config()
    work.mkdir()
    make_initial_state(case_setup(config, case), seed, work / "i.data", work / "i.json")
    initial = json.loads((work / "i.json").read_text())
    runs = {}
    for adaptive in (True, False):
        setup = case_setup({**config, "adaptive_time_step": adaptive}, case)
        out = work / str(adaptive)
        run = run_hcs(IN_HCS, setup, work / "i.data", initial, out / "moments.txt", out / "log")
        runs[adaptive] = run["steps"], timeseries(read_moments(out / "moments.txt", setup, initial), initial, setup)
    return runs


@pytest.mark.liggghts
def test_the_adaptive_step_saves_steps_and_leaves_the_cooling_unchanged(tmp_path):
    # delta = 0.3 cools fastest, so the step grows most; every run is verified by read_moments, which
    # checks each sample's steps against the rule and the sample time against the common grid
    # (the seeds' runs share the cores; each run's numbers are those of a run alone)
    config = valid_config()
    case = {**config["cases"][0], "delta": 0.3, "particles": 500, "t_max": 30}
    pairs = on_cores(_fixed_and_adaptive, [(case, seed, tmp_path / f"seed{seed}") for seed in SEEDS])
    runs = {adaptive: [pair[adaptive] for pair in pairs] for adaptive in (True, False)}
    fixed_steps = case_setup(config, case).steps
    assert all(steps == fixed_steps for steps, _ in runs[False])
    saved = 1 - np.array([steps for steps, _ in runs[True]]) / fixed_steps
    T_end = runs[True][0][1]["T_over_T0"].iloc[-1]
    # the step grows as v_max^(-1/5), about (T/T0)^(-1/10): the saving lies between none and the end's
    assert 0.1 < saved.min() and saved.max() < 1 - T_end**0.1 + 0.02, (saved, T_end)
    for a, f in zip(runs[True], runs[False], strict=True):
        assert a[1]["t"].to_numpy() == pytest.approx(f[1]["t"].to_numpy(), rel=1e-15)  # one time grid
    bound = stats.t.ppf(0.9995, len(SEEDS) - 1)  # 99.9 % two-sided, for each of the four comparisons
    for quantity in ("T_over_T0", "a2"):
        for i in (len(runs[True][0][1]) // 3, -1):  # at 10 tau_c(0) and at the end
            pairs = zip(runs[True], runs[False], strict=True)
            d = np.array([a[1][quantity].iloc[i] - f[1][quantity].iloc[i] for a, f in pairs])
            assert abs(d.mean()) < bound * d.std(ddof=1) / np.sqrt(len(d)), (quantity, i, d)
