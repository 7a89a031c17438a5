"""The instability study's analysis on synthetic runs whose seeded mode follows a known theory: it recovers
that theory, tells it from another, finds the peak where the theory puts it, and pairs twin boxes."""

import math

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy.integrate import solve_ivp

from hcs_pipeline.config.validation import SCHEMA, validate_config
from hcs_pipeline.config.wave_box import instability_settings, instability_wave
from hcs_pipeline.instability import growth as g
from hcs_pipeline.instability.flow_field import with_flow
from hcs_pipeline.instability.plot import plot_flow, plot_growth
from hcs_pipeline.report.builder import instability_section

from factories import flow_snapshots, valid_config

BOXES = [
    {"name": "visco", "delta": 0.3, "size": 1.1, "t_max": 400},
    {"name": "visco_half", "delta": 0.3, "size": 1.1, "t_max": 400, "amplitude": 0.125},
    {"name": "control", "restitution": "constant", "epsilon": 0.9, "size": 1.1, "t_max": 100},
]


@pytest.fixture(scope="module")
def study():
    config = valid_config()
    config["instability"] = {"boxes": BOXES}
    validate_config(config)
    return {b["name"]: (b, instability_wave(instability_settings(config, b["name"]), b["name"])) for b in BOXES}


def synthetic_runs(box, wave, coefficients, seeds=8, noise=0.01, rng=None):
    """Runs whose T(t) is the theory's own cooling and whose amplitude over U sqrt(T) is its growth from t = 0,
    times a per-seed noise that persists (as the mode's thermal noise does)."""
    rng = rng or np.random.default_rng(1)
    gas = g._gas(box, wave, coefficients)
    t = np.arange(0.0, box["t_max"] + 1e-9, 0.25)
    theta = np.exp(
        solve_ivp(lambda _, y: [-gas.cooling_rate(np.exp(y[0]))], (0, t[-1]), [0.0], t_eval=t, rtol=1e-11).y[0]
    )
    growth = np.exp(g.shear_amplitude(gas, g.mode_wavenumber(wave), t))
    runs = []
    for seed in range(1, seeds + 1):
        wobble = 1 + noise * rng.standard_normal() + noise * np.cumsum(rng.standard_normal(t.size)) / math.sqrt(t.size)
        runs.append(
            pd.DataFrame(
                {
                    "t_over_tauc0": t,
                    "T_over_T0": theta,
                    "seed": seed,
                    "amplitude": wave.amplitude * np.sqrt(theta) * growth * wobble,
                    "amplitude_cos": 0.0,
                }
            )
        )
    return runs


def test_the_growth_of_runs_that_follow_table_I_is_table_I_and_not_first_sonine(study):
    box, wave = study["visco"]
    runs = synthetic_runs(box, wave, "table_I")
    table = g.box_growth(runs, wave, box)
    row = g.box_summary(runs, wave, box, table)
    assert abs(row["final_z_table_I"]) < 3 and abs(row["final_z_table_I_along"]) < 3
    assert row["final_z_first_sonine"] < -10  # it can fail: first Sonine grows the mode further
    assert abs(row["peak_t"] - row["t_star_table_I"]) < 1.5 * (row["peak_t_high"] - row["peak_t_low"])
    exact = synthetic_runs(box, wave, "table_I", noise=0.0)
    assert g.box_summary(exact, wave, box, g.box_growth(exact, wave, box))["peak_t"] == pytest.approx(
        row["t_star_table_I"], abs=1.0
    )
    assert row["size_table_I"] == pytest.approx(1.1, rel=0.01)
    assert row["viscosity_factor_table_I"] == pytest.approx(1.0, abs=3 * row["viscosity_factor_table_I_err"])
    assert 0 < row["viscosity_factor_table_I_err"] < 0.05
    other = g.box_summary(synth := synthetic_runs(box, wave, "first_sonine"), wave, box, g.box_growth(synth, wave, box))
    assert abs(other["final_z_first_sonine"]) < 3 and other["final_z_table_I"] > 10


def test_the_control_grows_on_and_has_no_restabilisation(study):
    box, wave = study["control"]
    runs = synthetic_runs(box, wave, "first_sonine")
    row = g.box_summary(runs, wave, box, g.box_growth(runs, wave, box))
    assert g.theories(box) == ("first_sonine",)
    assert row["t_star_first_sonine"] == math.inf and math.isnan(row["T_star_first_sonine"])
    assert row["peak_t"] > 0.9 * box["t_max"] and abs(row["final_z_first_sonine"]) < 3


def snapshots(run, rng):
    """A run's flow field every 5 tau_c(0): its seeded mode the run's amplitude, and a thermal noise."""
    amplitude = run.set_index("t_over_tauc0")["amplitude"]
    return flow_snapshots(np.arange(5.0, run["t_over_tauc0"].max() + 1e-9, 5.0), amplitude.get, 0.01, rng)


def test_twin_boxes_are_paired_and_a_nonlinear_twin_is_found_and_the_report_says_so(study, tmp_path):
    runs = {
        name: synthetic_runs(box, wave, "table_I", rng=np.random.default_rng(i))
        for i, (name, (box, wave)) in enumerate(study.items())
    }
    growth, summary = g.study_tables(study, runs)
    half = summary.set_index("box").loc["visco_half"]
    assert half["paired_with"] == "visco" and abs(half["paired_difference"]) < 3 * half["paired_difference_err"]
    assert summary.set_index("box")["paired_with"].isna().sum() == 2
    plot_growth(growth, summary, tmp_path / "growth.png")
    fields = {name: [snapshots(run, np.random.default_rng(run["seed"][0])) for run in runs[name]] for name in runs}
    summary = with_flow(summary, fields, runs, study)
    plot_flow(fields, runs, summary, tmp_path / "flow.png")
    section = instability_section(summary, tmp_path / "growth.png", tmp_path / "flow.png")
    assert section["figure"]["name"] == "growth.png" and section["figure"]["data"]
    assert section["flow_figure"]["name"] == "flow.png" and section["flow_figure"]["data"]
    visco, twin, control = section["sentences"]
    assert f"t* = {summary['t_star_table_I'][0]:.0f} τc(0)" in visco and "Against" not in visco
    assert "Against visco (the same seeds at the larger U)" in twin
    assert "L_c does not move" in control and f"G = {summary['final_growth'][2]:.3f}" in control
    # the flow's seeded mode is the runs' amplitude over the thermal speed at the snapshot nearest the peak
    visco_row = summary.iloc[0]
    at = [run.set_index("t_over_tauc0").loc[visco_row["flow_t_peak"]] for run in runs["visco"]]
    expected = np.mean([a["amplitude"] / math.sqrt(a["T_over_T0"]) for a in at])
    assert visco_row["flow_mode_peak"] == pytest.approx(expected, abs=3 * visco_row["flow_mode_peak_err"])
    assert f"the seeded mode {visco_row['flow_mode_peak']:.3f} ± " in visco and "thermal noise" in control
    assert f"(predicted {visco_row['flow_rest_predicted_peak_low']:.3f}–" in visco
    assert instability_section(None, None, None) is None
    # the same seeds with the large amplitude's mode damped 5 % more by t_max: the pairing sees it
    damped = [run.assign(amplitude=run["amplitude"] * np.linspace(1, 0.95, len(run))) for run in runs["visco"]]
    _, summary = g.study_tables(study, {**runs, "visco": damped})
    half = summary.set_index("box").loc["visco_half"]
    assert half["paired_difference"] > 5 * half["paired_difference_err"]


def test_seeds_on_different_time_grids_are_refused(study):
    box, wave = study["control"]
    runs = synthetic_runs(box, wave, "first_sonine", seeds=2)
    runs[1] = runs[1].assign(t_over_tauc0=runs[1]["t_over_tauc0"] * 1.01)
    with pytest.raises(ValueError, match="time grid"):
        g.box_growth(runs, wave, box)


def test_the_schema_keeps_each_run_longer_than_the_growths_start_and_its_smoothing_window():
    schema = yaml.safe_load(SCHEMA.read_text())
    box = schema["properties"]["instability"]["properties"]["boxes"]["items"]["properties"]
    assert box["t_max"]["minimum"] == g.START + g.SMOOTH


def test_a_mode_damped_more_than_the_theorys_viscosity_gives_a_factor_above_one(study):
    box, wave = study["visco"]
    runs = synthetic_runs(box, wave, "table_I")
    t, theta = runs[0]["t_over_tauc0"].to_numpy(), runs[0]["T_over_T0"].to_numpy()
    along = g.shear_amplitude(g._gas(box, wave, "table_I"), g.mode_wavenumber(wave), t, theta)
    viscous = -0.5 * np.log(theta / theta[0]) - along  # k^2 int nu dt
    damped = [run.assign(amplitude=run["amplitude"] * np.exp(-0.1 * viscous)) for run in runs]
    row = g.box_summary(damped, wave, box, g.box_growth(damped, wave, box))
    assert row["viscosity_factor_table_I"] == pytest.approx(1.1, abs=3 * row["viscosity_factor_table_I_err"])
    assert row["viscosity_factor_table_I"] > 1 + 5 * row["viscosity_factor_table_I_err"]
