"""The engine cross-check: paired by seed, it finds a difference between the engines that is there, and none that
is not (synthetic runs: one gas, independent scatter per engine and seed)."""

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.engine_check import QUANTITIES, costs, job_costs, paired, summary

TIMES = np.arange(0, 60.25, 0.25)
WINDOWS = {"early": (0.0, 5.0), "late": (20.0, np.inf)}


def _runs(rng, seeds=8, T_shift=0.0, noise=0.01):
    runs = []
    for _ in range(seeds):
        T = (1 + TIMES / 10) ** -2 * (1 + noise * rng.standard_normal(len(TIMES))) * (1 + T_shift * (TIMES > 0))
        run = {q: noise * rng.standard_normal(len(TIMES)) for q in QUANTITIES}
        runs.append(pd.DataFrame({"t_over_tauc0": TIMES, **run, "T_over_T0": T}))
    return runs


def test_two_engines_of_one_gas_agree():
    rng = np.random.default_rng(1)
    table = summary(_runs(rng), _runs(rng), WINDOWS)
    assert set(table["quantity"]) == set(QUANTITIES) and set(table["window"]) == set(WINDOWS)
    assert table["beyond"].sum() <= 2  # 18 windows at 95 %: about one by chance
    assert table["critical_t"].iloc[0] == pytest.approx(2.3646, abs=1e-4)  # Student's t, 7 degrees of freedom


def test_a_one_per_cent_difference_in_T_is_found_and_measured():
    rng = np.random.default_rng(2)
    table = summary(_runs(rng, T_shift=0.01), _runs(rng), WINDOWS).set_index(["quantity", "window"])
    late = table.loc[("T_over_T0", "late")]
    assert late["beyond"] and late["diff"] == pytest.approx(0.01, abs=3 * late["err"])
    assert late["fraction_of_times_beyond"] > 0.2  # single times: t about 2 each, beyond 2.36 in 40 %; 5 % by chance
    assert not table.drop(index="T_over_T0", level=0)["beyond"].any()


def test_runs_on_different_time_grids_are_no_pair():
    rng = np.random.default_rng(3)
    other = [run.assign(t_over_tauc0=run["t_over_tauc0"] * 1.01) for run in _runs(rng)]
    with pytest.raises(ValueError, match="different sample times"):
        paired(_runs(rng), other)
    with pytest.raises(ValueError, match="two seeds"):
        paired(_runs(rng, seeds=1), _runs(rng, seeds=1))


def test_costs_are_paired_ratios_and_the_overhead_beyond_the_loop():
    stats = [{"particle_steps_per_s": r, "wall_s": 8.0, "phase_s": {"contact_dump": 1.0}} for r in (2.0, 4.0)]
    half = [{"particle_steps_per_s": r, "wall_s": 10.0} for r in (1.0, 2.0)]
    cost = costs(half, stats, [20.0, 40.0], [10.0, 20.0])
    assert cost["particle_steps_per_s_ratio"] == 0.5 and cost["particle_steps_per_s_ratio_err"] == 0.0
    assert cost["job_s_ratio"] == 2.0 and cost["lammps_job_s"] == 30.0
    assert cost["liggghts_overhead"] == pytest.approx(0.875) and cost["lammps_overhead"] == pytest.approx(2.0)
    assert cost["liggghts_contact_dump_s"] == 1.0 and np.isnan(cost["lammps_contact_dump_s"])


def test_a_jobs_time_beyond_the_loop_is_split_into_its_phases_and_the_rest_per_case():
    def stats(loop, engine, dump):
        phases = {"engine_process": engine, "contact_dump": dump, "pair_distances": 0.5, "checkpoint": 0.0}
        return {"wall_s": loop, "phase_s": phases | {"collisions": 1.0}}

    runs = [
        ("a", stats(10.0, 11.0, 1.0), 15.0),
        ("a", stats(20.0, 21.5, 2.0), 27.0),
        ("b", stats(40.0, 41.0, 1.0), 44.0),
    ]
    table = job_costs(runs).set_index("case")
    assert table.loc["a", "runs"] == 2 and table.loc["b", "runs"] == 1
    assert table.loc["a", "overhead"] == pytest.approx(np.median([0.5, 0.35]))
    assert table.loc["a", "engine_beyond_loop_s"] == pytest.approx(1.25)
    assert table.loc["b", "rest_s"] == pytest.approx(44.0 - 41.0 - 1.0 - 0.5 - 1.0)  # the job less every phase
    assert table.loc["b", "contact_dump_s"] == 1.0 and table.loc["a", "pair_distances_s"] == 0.5
