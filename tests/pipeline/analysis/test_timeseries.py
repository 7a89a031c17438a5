"""From the sums LIGGGHTS reduces to T(t), a2(t), a3(t) (run_data.timeseries), and averages over seeds."""

import math

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.timeseries import ensemble, timeseries
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.initial_state import state_sums
from hcs_pipeline.rundata.tables import TIMESERIES_COLUMNS
from theory.sonine import sonine_coefficient

from factories import valid_config


def _setup():
    config = valid_config()
    return case_setup(config, config["cases"][0])


def test_sonine_coefficients_from_moments():
    # a2 from Eq. eq:SonineMoments and a3 from <c^6> = (105/8)(1 + 3 a2 - a3)
    a2, a3 = 0.03, -0.01
    x = np.array([1.0, 1.5, 15 / 4 * (1 + a2), 105 / 8 * (1 + 3 * a2 - a3)])
    assert sonine_coefficient(2, x) == pytest.approx(a2, abs=1e-14)
    assert sonine_coefficient(3, x) == pytest.approx(a3, abs=1e-14)
    assert sonine_coefficient(2, np.array([1.0, 1.5, 15 / 4])) == pytest.approx(0.0, abs=1e-15)


def _sums(v, setup):
    positions = np.random.default_rng(5).uniform(0, setup.box, size=v.shape)
    return state_sums(positions, v, setup.box)


def _moments_frame(v_list, setup):
    rows = []
    for i, v in enumerate(v_list, start=1):
        contacts = {"n_contact": 3, "contact_pairs": 2, "overlap_moment": 1e-13 * i, "overlaps_beyond": 0}
        rows.append({"sample": i, "step": i * setup.sample_every, **_sums(v, setup), **contacts})
    return pd.DataFrame(rows)


def test_timeseries_temperature_and_a2():
    setup = _setup()
    rng = np.random.default_rng(2)
    scale = math.sqrt(setup.T0 / setup.material.mass)
    v0 = rng.normal(size=(setup.particles, 3)) * scale
    v0 -= v0.mean(axis=0)
    v1 = v0 * math.sqrt(0.5)  # cooled to half the temperature, same shape
    ts = timeseries(_moments_frame([v1], setup), _sums(v0, setup), setup)
    T0_sample = setup.material.mass * np.mean(np.sum(v0 * v0, axis=1)) / 3
    assert ts["T_over_T0"].iloc[1] / ts["T_over_T0"].iloc[0] == pytest.approx(0.5, rel=1e-12)
    assert ts["T_over_T0"].iloc[0] == pytest.approx(T0_sample / setup.T0)
    v2 = np.sum(v0 * v0, axis=1)
    assert ts["a2"].iloc[0] == pytest.approx(0.6 * np.mean(v2**2) / np.mean(v2) ** 2 - 1, rel=1e-10)
    assert ts["a2"].iloc[1] == pytest.approx(ts["a2"].iloc[0], rel=1e-10)
    assert ts["t_over_tauc0"].iloc[1] == pytest.approx(setup.sample_every * setup.dt / setup.tauc0)
    assert ts["contact_fraction"].iloc[1] == pytest.approx(3 / setup.particles)
    # the elastic energy (2/5) rho_H sum xi^{5/2} over the kinetic energy, none at t = 0
    kinetic = setup.material.mass * np.sum(v1 * v1) / 2
    share = 0.4 * setup.material.rho_hertz * 1e-13 / kinetic
    assert ts["contact_energy_fraction"].tolist()[:2] == [0, pytest.approx(share, rel=1e-12)]
    assert ts["T_total_over_T0"].iloc[1] == pytest.approx(ts["T_over_T0"].iloc[1] * (1 + share), rel=1e-12)


def test_ensemble_mean_and_standard_error():
    grid = np.linspace(0, 1, 5)
    runs = [
        pd.DataFrame(
            {
                "t": grid,
                "t_over_tauc0": grid,
                "T_over_T0": 1 - k * grid,
                "a2": k * grid,
                "a3": 0 * grid,
                "contact_fraction": 0 * grid,
                "contact_energy_fraction": 0 * grid,
                "T_total_over_T0": 1 - k * grid,
                "shear_signal": 1 + k * grid,
                "density_signal": 1 - k * grid,
            }
        ).reindex(columns=TIMESERIES_COLUMNS, fill_value=0.0)  # the diagnostics: zero
        for k in (0.1, 0.2, 0.3)
    ]
    df = ensemble(runs)
    assert df["shear_signal_max"].to_numpy() == pytest.approx(1 + 0.3 * grid)  # the worst seed
    assert df["density_signal_max"].to_numpy() == pytest.approx(1 - 0.1 * grid)
    assert df["T_over_T0"].to_numpy() == pytest.approx(1 - 0.2 * grid)
    assert df["a2_err"].to_numpy() == pytest.approx(0.1 * grid / math.sqrt(3))
    assert (df["n_seeds"] == 3).all()
    with pytest.raises(ValueError, match="share the time grid"):
        ensemble([runs[0], runs[1].iloc[:3]])


def test_two_dimensional_normalisations():
    # in 2D: T = m <v^2> / 2, v_T^2 = <v^2>, a2 = <c^4>/<c^4>_0 - 1 with <c^4>_0 = 2 (d(d+2)/4)
    import dataclasses

    setup = dataclasses.replace(_setup(), dimension=2)
    rng = np.random.default_rng(4)
    v = rng.normal(size=(setup.particles, 2)) * math.sqrt(setup.T0 / setup.material.mass)
    v -= v.mean(axis=0)
    ts = timeseries(_moments_frame([v * math.sqrt(0.5)], setup), _sums(v, setup), setup)
    v2 = np.sum(v * v, axis=1)
    assert ts["T_over_T0"].iloc[0] == pytest.approx(setup.material.mass * v2.mean() / 2 / setup.T0, rel=1e-12)
    assert ts["T_over_T0"].iloc[1] / ts["T_over_T0"].iloc[0] == pytest.approx(0.5, rel=1e-12)
    c4 = np.mean((v2 / v2.mean()) ** 2)
    assert ts["a2"].iloc[0] == pytest.approx(c4 / 2 - 1, rel=1e-10)
