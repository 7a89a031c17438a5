"""Energy in contacts: the overlap histogram that in.hcs reduces inside LIGGGHTS against the overlaps
themselves, dumped from the same run at the end of every sample."""

import json

import numpy as np
import pytest

from hcs_pipeline.analysis.timeseries import timeseries
from hcs_pipeline.config.contact import elastic_energy, head_on_overlap
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.hcs_run import OVERLAP_RANGE_SPEEDS, run_variables
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.engine.process import run_engine
from hcs_pipeline.rundata.moments import read_moments

from cores import on_cores
from factories import valid_config
from paths import IN_HCS

BINS = 100  # in.hcs


def test_head_on_overlap_stores_the_impact_energy():
    material = case_setup(valid_config(), valid_config()["cases"][0]).material
    g = 2.0
    xi = head_on_overlap(material, g)
    assert elastic_energy(material, xi**2.5) == pytest.approx(material.effective_mass * g**2 / 2, rel=1e-12)
    assert head_on_overlap(material, 2 * g) == pytest.approx(xi * 2**0.8, rel=1e-12)


def _dumped_overlaps(path):
    lines = path.read_text().splitlines()
    n = int(lines[lines.index("ITEM: NUMBER OF ENTRIES") + 1])
    return np.array([float(x) for x in lines[len(lines) - n :]]) if n else np.zeros(0)


@pytest.mark.liggghts
def test_the_overlap_histogram_gives_the_elastic_energy_of_the_dumped_overlaps(tmp_path):
    config = valid_config()
    case = {**config["cases"][0], "particles": 500, "packing_fraction": 0.2, "t_max": 3}
    setup = case_setup(config, case)
    make_initial_state(setup, 5, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    variables = {**run_variables(setup, initial), "first": 1, "last": setup.samples, "resume": 0}
    run_engine(IN_HCS, {**variables, "overlap_dumps": 1}, tmp_path)
    moments = read_moments(tmp_path / "moments.txt", setup, initial)

    start_speed = np.concatenate([[initial["speed_max"]], moments["speed_max"].to_numpy()[:-1]])
    exact, bound, pairs = [], [], []
    for (_, row), v_max in zip(moments.iterrows(), start_speed, strict=True):
        xi = _dumped_overlaps(tmp_path / f"overlaps_{int(row['step'])}.txt")
        width = head_on_overlap(setup.material, OVERLAP_RANGE_SPEEDS * v_max) / BINS
        assert row["contact_pairs"] == len(xi) and np.all(xi < BINS * width)
        exact.append(np.sum(xi**2.5))
        # each overlap is counted at its bin's centre, at most half a bin away
        bound.append(np.sum(2.5 * width / 2 * (xi + width / 2) ** 1.5))
        pairs.append(len(xi))
    exact, bound = np.array(exact), np.array(bound)
    assert sum(pairs) > 100  # the test has contacts to check
    assert np.all(np.abs(moments["overlap_moment"] - exact) <= bound)
    # over the run the bin errors average out: the energy in contacts is resolved to a percent
    assert moments["overlap_moment"].sum() == pytest.approx(exact.sum(), rel=1e-2)
    share = timeseries(moments, initial, setup)["contact_energy_fraction"].to_numpy()[1:]
    exact_share = elastic_energy(setup.material, exact) / (setup.material.mass * moments["sum_v2"] / 2)
    assert share.mean() == pytest.approx(exact_share.mean(), rel=1e-2)


def _contact_share(case, youngs, seed, run):
    """The mean share of the energy in contacts of one run of ``case`` at Young's modulus ``youngs``."""
    setup = case_setup(valid_config(), {**case, "youngs_modulus": youngs})
    run.mkdir()
    make_initial_state(setup, seed, run / "initial.data", run / "initial.json")
    initial = json.loads((run / "initial.json").read_text())
    variables = {**run_variables(setup, initial), "first": 1, "last": setup.samples, "resume": 0}
    run_engine(IN_HCS, variables, run)
    ts = timeseries(read_moments(run / "moments.txt", setup, initial), initial, setup)
    return ts["contact_energy_fraction"].iloc[1:].mean()


@pytest.mark.liggghts
def test_the_elastic_share_scales_with_the_time_spent_in_contacts(tmp_path):
    # a Hertz contact stores on average a fixed fraction of its impact energy (the collision is
    # self-similar), so the share of the energy in contacts is proportional to the collision/free-time
    # ratio, here Y^(-2/5): 16 GPa against 1 GPa, from the same states.  Measured per seed at this size:
    # 0.316, 0.357, 0.383 for the expected 0.330 (pooled 0.352); 15 % is 2.5 standard errors of the pool.
    # The six runs share the cores (each run's numbers are those of a run alone).
    config = valid_config()
    case = {**config["cases"][0], "particles": 2000, "packing_fraction": 0.1, "t_max": 30}
    runs = [(youngs, seed) for youngs in (1e9, 1.6e10) for seed in (7, 8, 9)]
    means = on_cores(_contact_share, [(case, y, seed, tmp_path / f"Y{y:g}-{seed}") for y, seed in runs])
    shares = {youngs: sum(m for (y, _), m in zip(runs, means, strict=True) if y == youngs) for youngs in (1e9, 1.6e10)}
    ratios = {
        youngs: case_setup(config, {**case, "youngs_modulus": youngs}).collision_to_free_time for youngs in shares
    }
    assert ratios[1.6e10] / ratios[1e9] == pytest.approx(16**-0.4, rel=1e-9)
    assert shares[1.6e10] / shares[1e9] == pytest.approx(16**-0.4, rel=0.15)
