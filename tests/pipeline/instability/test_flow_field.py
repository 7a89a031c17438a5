"""The instability boxes' coarse-grained flow (hcs_pipeline.instability.flow_field): the seeded mode and the rest
of snapshots built to hold known ones, and the columns the summary and the report take from them."""

import math

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.config.validation import validate_config
from hcs_pipeline.config.wave_box import box_gas, instability_settings, instability_wave
from hcs_pipeline.engine.shear_wave_run import FIELD
from hcs_pipeline.instability import flow_field as f
from hcs_pipeline.instability.growth import mode_wavenumber

from factories import flow_snapshots as field
from factories import valid_config

BOX = {"name": "visco", "delta": 0.3, "size": 1.1, "t_max": 100}


@pytest.fixture(scope="module")
def visco():
    config = valid_config()
    config["instability"] = {"boxes": [BOX]}
    validate_config(config)
    return BOX, instability_wave(instability_settings(config, "visco"), "visco")


BINS = FIELD["bins"]
SINC = math.sin(math.pi / BINS) / (math.pi / BINS)


def test_a_snapshot_gives_back_its_mode_and_its_noise_in_the_thermal_speed_then():
    rng = np.random.default_rng(1)
    values = np.array([f.mode_and_rest(field([5.0], lambda t: 0.3, 0.05, rng), T_over_T0=0.25) for _ in range(200)])
    # over v_T(t) = v_T(0) / 2: the mode 0.6 (its pencils' sinc divided out) and the noise 0.1
    assert values[:, 0].mean() == pytest.approx(0.6, abs=3 * values[:, 0].std() / math.sqrt(200))
    assert values[:, 1].mean() == pytest.approx(0.1, rel=0.02)
    # a second mode is not the seeded one: it shows in the rest (rms of 0.2 sin over a third of the components)
    other = f.mode_and_rest(field([5.0], lambda t: 0.0, 0.0, rng, extra=0.2), 1.0)
    assert other[0] == pytest.approx(0.0, abs=1e-12)
    assert other[1] == pytest.approx(0.2 * SINC / math.sqrt(2) / math.sqrt(3), rel=1e-9)


def test_the_thermal_noise_of_a_pencil_is_its_mean_of_n_spheres_at_one_sample_or_at_four():
    low, high = f.noise_range(BINS**2 * 50)
    assert high == pytest.approx(1 / math.sqrt(100)) and low == pytest.approx(high / math.sqrt(FIELD["repeat"]))


def test_the_hydrodynamic_excess_is_none_for_an_elastic_gas_and_the_white_noise_for_modes_all_above_it(
    visco, monkeypatch
):
    box, wave = visco
    t = np.linspace(0.0, 100.0, 21)
    k1, n = mode_wavenumber(wave), wave.case.particles
    elastic = {"name": "e", "restitution": "constant", "epsilon": 1.0, "size": 1.1, "t_max": 100}
    assert f.hydrodynamic_excess(box_gas(elastic, 0.1), k1, n, t, np.ones_like(t)) == pytest.approx(0, abs=1e-9)
    gas = box_gas(box, wave.case.packing_fraction, "table_I", g2=wave.case.g2)
    theta = 1 / (1 + 0.1 * t) ** 2
    growing = f.hydrodynamic_excess(gas, k1, n, t, theta)
    assert growing[0] == pytest.approx(0, abs=1e-9) and np.all(np.diff(growing[:10]) > 0)
    # every mode at twice its thermal energy: the excess is the white noise once more, 1 / (2 n) per pencil,
    # over the weights the sum keeps (|n| <= bins: 81 % of Parseval's bins^2, k = 0 out) less the seeded half
    constant = pd.DataFrame({"transverse": np.ones_like(t), "longitudinal": np.ones_like(t)})
    monkeypatch.setattr(f, "mode_excess", lambda *args, **kwargs: constant)
    one_d = np.sinc(np.arange(-BINS, BINS + 1) / BINS) ** 2
    kept = (one_d.sum() ** 2 - 1 - SINC**2 / 3) / BINS**2
    assert 0.78 < kept < 0.82
    white = f.noise_range(n)[1] ** 2
    assert f.hydrodynamic_excess(gas, k1, n, t, theta) == pytest.approx(white * kept, rel=1e-12)
    # a constant restitution's modes without the longitudinal ones: two thirds of the weight but the seeded half
    assert f.hydrodynamic_excess(gas, k1, n, t, theta, longitudinal=False) == pytest.approx(
        white * (kept - (one_d.sum() ** 2 - 1) / 3 / BINS**2), rel=1e-12
    )


def test_the_columns_take_the_snapshot_nearest_the_peak_and_the_last_one_and_their_seeds_errors(visco):
    rng = np.random.default_rng(2)
    times = np.arange(5.0, 101.0, 5.0)
    t = np.arange(0, 100.25, 0.25)
    runs = [pd.DataFrame({"t_over_tauc0": t, "T_over_T0": 1 / (1 + 0.05 * t) ** 2, "seed": s}) for s in (1, 2, 3, 4)]
    # the mode in v_T(t): 0.1 t / 50 up to t = 50, then falling; the field holds it in v_T(0)
    mode = lambda t: (0.1 * min(t, 100 - t) / 50) / (1 + 0.05 * t)  # noqa: E731
    fields = [field(times, mode, 0.02, rng, seed=s) for s in (1, 2, 3, 4)]
    row = f.flow_columns(fields, runs, 51.3, *visco)
    assert row["flow_t_peak"] == 50.0 and row["flow_t_end"] == 100.0
    assert row["flow_mode_peak"] == pytest.approx(0.1, abs=4 * row["flow_mode_peak_err"])
    assert 0 < row["flow_mode_peak_err"] < 0.02 and row["flow_mode_end"] == pytest.approx(0.0, abs=0.05)
    # the noise, fixed in v_T(0), is larger in the colder gas's thermal speed
    assert row["flow_rest_end"] == pytest.approx(0.02 * 6, rel=0.1) and row["flow_rest_peak"] < row["flow_rest_end"]
    with pytest.raises(ValueError, match="no sample at t = 50"):
        f.flow_columns(fields, [r[r["t_over_tauc0"] != 50.0] for r in runs], 50.0, *visco)
    # the prediction: above the noise by the modes' excess, more so as they grow
    assert row["flow_noise_low"] < row["flow_rest_predicted_peak_low"] < row["flow_rest_predicted_end_low"]
    assert row["flow_noise_high"] < row["flow_rest_predicted_peak_high"] < row["flow_rest_predicted_end_high"]
