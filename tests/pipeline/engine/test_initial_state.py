"""Initial state: positions without overlaps, exact T0, zero momentum, requested a2(0), determinism."""

import filecmp
import json
import math

import numpy as np
import pytest

from hcs_pipeline.config.box import box_length
from hcs_pipeline.engine.initial_state import (
    a2_standard_error,
    random_positions,
    sample_sonine,
    velocities,
    write_data_file,
)

SIGMA = 1e-3


@pytest.mark.parametrize("phi", [0.01, 0.1, 0.3])
def test_no_overlaps_in_periodic_box(phi):
    pos, L = random_positions(800, SIGMA, phi, np.random.default_rng(3))
    assert L == pytest.approx(box_length(800, SIGMA, phi))
    assert 800 * math.pi * SIGMA**3 / 6 / L**3 == pytest.approx(phi)
    assert np.all((pos >= 0) & (pos < L))
    d = pos[:, None, :] - pos[None, :, :]
    d -= L * np.round(d / L)
    dist = np.sqrt(np.sum(d * d, axis=-1)) + np.eye(len(pos)) * 10 * L
    assert dist.min() >= SIGMA


def test_uniform_positions():
    pos, L = random_positions(4000, SIGMA, 0.05, np.random.default_rng(5))
    counts = np.histogram(pos[:, 0], bins=10, range=(0, L))[0]
    chi2 = np.sum((counts - 400) ** 2 / 400)
    assert chi2 < 30  # 9 degrees of freedom: P(chi2 > 30) ~ 4e-4


@pytest.mark.fault("configuration")
@pytest.mark.parametrize(
    "phi, message", [(0.35, "random insertion cannot reach"), (0.0, "packing_fraction"), (-0.1, "packing_fraction")]
)
def test_refuses_unreachable_packing(phi, message):
    with pytest.raises(ValueError, match=message):
        random_positions(100, SIGMA, phi, np.random.default_rng(0))


@pytest.mark.fault("configuration")
def test_refuses_tiny_box():
    with pytest.raises(ValueError, match="too small"):
        random_positions(2, SIGMA, 0.05, np.random.default_rng(0))


@pytest.mark.parametrize("a2", [0.0, -0.2, 0.1, 0.4])
def test_velocities_exact_temperature_zero_momentum_and_a2(a2):
    m, T0 = 1.3e-6, 6.5e-7
    v = velocities(20000, m, T0, np.random.default_rng(7), a2)
    assert np.abs(v.sum(axis=0)).max() < 1e-12 * np.abs(v).sum()
    assert m * np.mean(np.sum(v * v, axis=1)) / 3 == pytest.approx(T0, rel=1e-12)
    assert abs(sample_sonine(v, 2) - a2) < 4 * a2_standard_error(v)


def test_a2_standard_error_matches_theory_for_maxwell():
    v = velocities(50000, 1.0, 1.0, np.random.default_rng(1))
    assert a2_standard_error(v) == pytest.approx(math.sqrt(8 / 15 / 50000), rel=0.05)


@pytest.mark.fault("configuration")
def test_bad_a2_initial():
    with pytest.raises(ValueError, match="a2_initial must lie in"):
        velocities(10, 1.0, 1.0, np.random.default_rng(0), a2=0.9)


def test_same_seed_same_file(tmp_path):
    paths = []
    for name in ("a", "b"):
        rng = np.random.default_rng(42)
        pos, L = random_positions(300, SIGMA, 0.05, rng)
        v = velocities(300, 1.3e-6, 6.5e-7, rng)
        paths.append(tmp_path / f"{name}.data")
        write_data_file(paths[-1], pos, v, L, SIGMA, 2500.0)
    assert filecmp.cmp(*paths, shallow=False)
    text = paths[0].read_text()
    assert "300 atoms" in text and "np.float64" not in text


def test_two_dimensional_initial_state(tmp_path):
    # spheres confined to a plane: positions and velocities in 2D, zero momentum, T = m <v^2> / 2 exactly,
    # no overlaps (periodic images included), the requested area fraction, and the sphere's mass in the data file
    from hcs_pipeline.config.settings import case_setup
    from hcs_pipeline.engine.initial_state import make_initial_state

    from factories import valid_config

    config = valid_config()
    case = {**config["cases"][0], "dimension": 2, "particles": 400, "packing_fraction": 0.1}
    setup = case_setup(config, case)
    rng = np.random.default_rng(5)
    pos, L = random_positions(400, 1e-3, 0.1, rng, dim=2)
    assert pos.shape == (400, 2) and 400 * np.pi * 1e-3**2 / 4 / L**2 == pytest.approx(0.1)
    d = pos[:, None, :] - pos[None, :, :]
    d -= L * np.round(d / L)
    dist = np.sqrt((d**2).sum(-1)) + np.eye(400)
    assert dist.min() >= 1e-3
    v = velocities(400, 2.0, 3.0, rng, dim=2)
    assert v.shape == (400, 2) and np.allclose(v.sum(axis=0), 0, atol=1e-12)
    assert 2.0 * np.mean((v**2).sum(axis=1)) / 2 == pytest.approx(3.0, rel=1e-12)
    make_initial_state(setup, 1, tmp_path / "i.data", tmp_path / "i.json")
    atoms = [line.split() for line in (tmp_path / "i.data").read_text().splitlines() if len(line.split()) == 7]
    density = float(atoms[0][3])
    assert np.pi * (setup.material.diameter / 2) ** 2 * density == pytest.approx(setup.material.mass, rel=1e-12)
    assert all(float(a[6]) == 0.0 for a in atoms)  # z = 0


@pytest.mark.fault("run data")
@pytest.mark.parametrize("dim", [3, 2])
def test_initial_json_is_checked_against_the_data_file_it_describes(tmp_path, dim):
    # once: initial.json's sum_v2 x 1.1 ran LIGGGHTS and moved a2's deviation from 0.016 to 0.138, silently;
    # a cut initial.data failed inside LIGGGHTS without naming the file
    from hcs_pipeline.config.settings import case_setup
    from hcs_pipeline.engine.initial_state import InitialStateError, check_initial_state, make_initial_state

    from factories import valid_config

    config = valid_config()
    setup = case_setup(config, {**config["cases"][0], "dimension": dim, "packing_fraction": 0.03})
    data, summary_path = tmp_path / "initial.data", tmp_path / "initial.json"
    make_initial_state(setup, 7, data, summary_path)
    summary = json.loads(summary_path.read_text())
    check_initial_state(data, summary, dim)  # the pair as made passes
    with pytest.raises(InitialStateError, match=r"initial.json: sum_v2 = .* initial.data gives .* next run makes"):
        check_initial_state(data, {**summary, "sum_v2": 1.1 * summary["sum_v2"]}, dim)
    assert not summary_path.exists()  # make_initial_state runs again
    lines = data.read_text().splitlines()
    data.write_text("\n".join(lines[: len(lines) - 5]) + "\n")  # cut short
    with pytest.raises(InitialStateError, match="initial.data: (.*expected 300 of each|not a whole data file)"):
        check_initial_state(data, summary, dim)


@pytest.mark.fault("run data")
def test_the_summary_of_another_seed_is_refused_and_removed_so_the_seed_is_made_again(tmp_path):
    # the tester's case: two seeds' folders swapped failed the same way on every rerun
    from hcs_pipeline.config.settings import case_setup
    from hcs_pipeline.engine.initial_state import InitialStateError, make_initial_state, read_summary

    from factories import valid_config

    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    data, summary_path = tmp_path / "initial.data", tmp_path / "initial.json"
    make_initial_state(setup, 3, data, summary_path)
    assert read_summary(summary_path, 3)["seed"] == 3
    with pytest.raises(InitialStateError, match="seed 3, expected 2; initial.json moved to initial.json.refused"):
        read_summary(summary_path, 2)
    assert not summary_path.exists() and (tmp_path / "initial.json.refused").exists()
    with pytest.raises(InitialStateError, match="not readable"):
        read_summary(summary_path, 2)
