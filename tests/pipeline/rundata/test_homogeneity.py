"""The homogeneity guard: box-scale Fourier modes of momentum and density, reduced inside LIGGGHTS."""

import json

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.compare import compare
from hcs_pipeline.analysis.timeseries import ensemble, timeseries
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.config.validation import validate_config
from hcs_pipeline.engine.hcs_run import run_hcs
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.rundata.homogeneity import FALSE_ALARM, homogeneous_until, limits, mode_sums, signals
from hcs_pipeline.rundata.moments import read_moments
from hcs_pipeline.rundata.tables import TIMESERIES_COLUMNS

from factories import valid_config
from paths import IN_HCS


def test_signals_of_a_homogeneous_gas_are_about_one_and_rarely_cross_the_limits():
    rng = np.random.default_rng(4)
    shear, density = [], []
    for _ in range(2000):
        x, v = rng.uniform(0, 1, size=(500, 3)), rng.normal(size=(500, 3))
        s = mode_sums(x, v, 1.0)
        sig = signals(s["shear_modes"], s["density_modes"], np.sum(v * v), 500, 3)
        shear.append(sig[0])
        density.append(sig[1])
    assert np.mean(shear) == pytest.approx(1, abs=0.03) and np.mean(density) == pytest.approx(1, abs=0.03)
    assert max(shear) < limits(3)[0] and max(density) < limits(3)[1]
    # the threshold of a mean of 6 exponentials at FALSE_ALARM = 1e-6: a plane shear flow of amplitude u
    # gives a shear signal growing as N u^2 / (2 d(d-1) T/m) above 1
    x, v = rng.uniform(0, 1, size=(500, 3)), rng.normal(size=(500, 3))
    v[:, 0] += 0.5 * np.sin(2 * np.pi * x[:, 1])
    s = mode_sums(x, v, 1.0)
    assert signals(s["shear_modes"], s["density_modes"], np.sum(v * v), 500, 3)[0] > limits(3)[0]
    assert FALSE_ALARM == 1e-6


def test_the_comparison_leaves_out_what_follows_an_instability():
    t = np.linspace(0, 10, 11)
    runs = [
        pd.DataFrame(
            {
                "t": t,
                "t_over_tauc0": t,
                "T_over_T0": 1 / (1 + 0.1 * t) + k / 10,
                "a2": k + 0 * t,
                "a3": 0 * t,
                "contact_fraction": 0 * t,
                "contact_energy_fraction": 0 * t,
                "T_total_over_T0": 1 / (1 + 0.1 * t) + k / 10,
                "shear_signal": np.where(t > 6.5, 20.0, 1.0) + k,
                "density_signal": 1 + 0 * t,
            }
        ).reindex(columns=TIMESERIES_COLUMNS, fill_value=0.0)  # the diagnostics: zero  # fmt: skip
        for k in (0, 0.01)
    ]
    ens = ensemble(runs)
    assert homogeneous_until(ens, 3) == 7.0
    theory = pd.DataFrame({"t_over_tauc0": t, "T_over_T0_x": 1 / (1 + 0.1 * t), "a2_x": 0 * t})
    rows = compare("c", ens, theory.rename(columns={"T_over_T0_x": "T_over_T0_haff", "a2_x": "a2_haff"}), 5, 6,
                   homogeneous_until(ens, 3))  # fmt: skip
    late = rows[rows["window"] == "late"].iloc[0]
    assert late["t_to"] == 7.0 and late["n_points"] == 1  # t = 6 only; 7 to 10 left out


def test_a_box_beyond_the_critical_size_is_warned_about_before_any_job():
    config = valid_config()
    assert not any("critical size" in w for w in validate_config(config))  # 24 diameters, critical 49
    config = valid_config()
    config["cases"] = [{"name": "u", "restitution": "constant", "epsilon": 0.5, "packing_fraction": 0.25,
                        "particles": 4000, "seeds": [1, 2], "t_max": 20, "dimension": 2}]  # fmt: skip
    warnings = [w for w in validate_config(config) if "critical size" in w]
    assert len(warnings) == 1 and "the box (112 diameters) is 1105% of" in warnings[0]
    # near the estimate, where measured boxes went unstable, too: delta = 0.1, N = 8000, 44 of 49 diameters
    config = valid_config()
    config["cases"][0].update(particles=8000, packing_fraction=0.05, t_max=60)
    (warning,) = [w for w in validate_config(config) if "critical size" in w]
    assert "the box (44 diameters) is 90% of the linear-stability estimate of the critical size (49" in warning


@pytest.mark.liggghts
def test_a_run_made_to_go_unstable_is_caught(tmp_path):
    # strong dissipation (constant eps = 0.5) in a large, dense quasi-2D box (112 diameters, phi = 0.25): the
    # shear mode grows; measured, the shear signal passes its 2D limit 8.3 at about 10 tau_c(0)
    config = valid_config()
    config["cases"] = [{"name": "u", "restitution": "constant", "epsilon": 0.5, "packing_fraction": 0.25,
                        "particles": 4000, "seeds": [1, 2], "t_max": 20, "dimension": 2}]  # fmt: skip
    validate_config(config)
    setup = case_setup(config, config["cases"][0])
    make_initial_state(setup, 1, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    run_hcs(IN_HCS, setup, tmp_path / "initial.data", initial, tmp_path / "moments.txt", tmp_path / "log.liggghts")
    ts = timeseries(read_moments(tmp_path / "moments.txt", setup, initial), initial, setup)
    assert ts["shear_signal"].iloc[0] < 3 and ts["shear_signal"].iloc[-1] > 2 * limits(2)[0]
    assert 2 < homogeneous_until(ensemble([ts]), 2) < 20


@pytest.mark.liggghts
def test_the_default_runs_stay_homogeneous(tiny_run):
    ens = pd.read_csv(tiny_run / "results/hcs/tiny/ensemble.csv")
    assert homogeneous_until(ens, 3) == np.inf
    assert 0.2 < ens["shear_signal_max"].median() < limits(3)[0]
