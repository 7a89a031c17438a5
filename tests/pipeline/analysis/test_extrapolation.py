"""Families of cases and the extrapolation of DEM to the hard-sphere, dilute limit."""

import numpy as np
import pandas as pd
import pytest
import yaml

from hcs_pipeline.analysis.attribution import FAMILY_PARTS
from hcs_pipeline.analysis.compare import LIMIT_WINDOW
from hcs_pipeline.analysis.extrapolation import extrapolate, fit_family, values_at
from hcs_pipeline.config.families import FAMILY_AXES, FIT_AXES, expand_families
from hcs_pipeline.config.settings import ConfigError, case_setup
from hcs_pipeline.config.validation import SCHEMA, validate_config

from factories import valid_config
from tiny_run import TINY_COOLING, snakemake_run


def test_a_family_expands_into_a_star_of_members_around_its_case():
    family = {
        "youngs_modulus": [4e9, 1.6e10],
        "packing_fraction": [0.1],
        "particles": [400],
        "steps_per_collision": [100],
    }
    cases, families = expand_families([{"name": "d", "delta": 0.1, "family": family}, {"name": "other"}], 1e9)
    assert families == {"d": ["d", "d-Y1", "d-Y2", "d-phi1", "d-N1", "d-ndt1"]}
    assert [c["name"] for c in cases] == ["d", "d-Y1", "d-Y2", "d-phi1", "d-N1", "d-ndt1", "other"]
    assert cases[4] == {**cases[0], "name": "d-N1", "particles": 400}
    assert cases[5] == {**cases[0], "name": "d-ndt1", "steps_per_collision": 100}
    assert cases[0]["youngs_modulus"] == 1e9 and "family" not in cases[0]
    assert cases[2]["youngs_modulus"] == 1.6e10 and cases[3] == {**cases[0], "name": "d-phi1", "packing_fraction": 0.1}


def test_the_family_axes_are_the_schemas_and_each_fit_axis_has_its_attribution_part():
    family = yaml.safe_load(SCHEMA.read_text())["properties"]["cases"]["items"]["properties"]["family"]
    assert [axis.key for axis in FAMILY_AXES] == list(family["properties"])
    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    for axis in FIT_AXES:
        assert FAMILY_PARTS[axis.part] == axis.meaning and axis.label
        assert np.isfinite(axis.value(setup)) and axis.value(setup) > 0
    assert len({axis.tag for axis in FAMILY_AXES}) == len(FAMILY_AXES)


def test_members_differ_only_in_their_setting():
    config = valid_config()
    config["cases"][0]["family"] = {"youngs_modulus": [1.6e10], "packing_fraction": [0.1]}
    validate_config(config)
    validate_config(config)  # a second check (Snakemake's job processes) keeps the families
    assert config["families"] == {"a": ["a", "a-Y1", "a-phi1"]}
    base, stiff, dense = (case_setup(config, c) for c in config["cases"])
    assert stiff.material.youngs_modulus == 1.6e10 and stiff.delta == pytest.approx(base.delta, rel=1e-12)
    assert stiff.collision_to_free_time == pytest.approx(base.collision_to_free_time * 16**-0.4, rel=1e-9)
    assert dense.packing_fraction == 0.1 and dense.material == base.material


@pytest.mark.fault("configuration")
def test_a_member_too_stiff_for_the_time_step_guard_is_refused():
    # the Rayleigh guard's n_dt minimum grows as Y^(1/10): 13.54 at 1 GPa, 17.86 at 16 GPa
    config = {**valid_config(), "steps_per_collision": 14}
    config["cases"][0]["family"] = {"youngs_modulus": [1.6e10]}
    message = r"cases\[1\] \(a-Y1\): youngs_modulus = 16000000000.0: steps_per_collision = 14 is below the 17.86"
    with pytest.raises(ConfigError, match=message):
        validate_config(config)


def test_the_fit_recovers_a_plane_and_its_intercept_error_comes_from_the_seeds():
    rng = np.random.default_rng(1)
    x = np.array([[0.01, 0.05], [0.005, 0.05], [0.003, 0.05], [0.02, 0.1]])
    truth = 0.5 + 2.0 * x[:, 0] - 0.3 * x[:, 1]
    offsets = rng.normal(0, 0.01, size=(8, 1))  # common random numbers: one offset per seed, all members
    per_seed = truth + offsets + rng.normal(0, 1e-4, size=(8, 4))
    fit = fit_family(x, per_seed)
    assert fit["params"][0] == pytest.approx(0.5 + offsets.mean(), abs=5e-4)
    assert fit["params_err"][0] == pytest.approx(offsets.std(ddof=1) / np.sqrt(8), rel=0.1)
    assert fit["params"][1:] == pytest.approx([2.0, -0.3], abs=0.05)
    assert fit["dof"] == 1 and fit["chi2_dof"] < 1  # member errors include the common offsets


def test_extrapolation_rows_and_shares():
    t = np.linspace(0, 10, 41)
    runs = {
        m: [
            pd.DataFrame({"t_over_tauc0": t, "T_over_T0": 1 / (1 + (0.1 + k * x) * t) + s * 1e-3, "a2": 0 * t + k * x})
            for s in range(3)
        ]  # fmt: skip
        for m, x, k in (("b", 0.01, 1.0), ("b-Y1", 0.004, 1.0))
    }
    dsmc = pd.DataFrame({"t_over_tauc0": t, "T_over_T0": 1 / (1 + 0.1 * t), "T_over_T0_err": 0 * t + 1e-4,
                         "a2": 0 * t, "a2_err": 0 * t + 1e-4})  # fmt: skip
    table = extrapolate("b", ["b", "b-Y1"], {"collision_to_free_time": [0.01, 0.004]}, runs, [5.0, 10.0], dsmc, 7.5)
    assert list(table["homogeneous"]) == [True, False, True, False]  # a member left the homogeneous state at 7.5
    assert list(table["quantity"]) == ["T_over_T0", "T_over_T0", "a2", "a2"]
    a2 = table[table["quantity"] == "a2"].iloc[0]
    assert a2["limit"] == pytest.approx(0, abs=1e-12) and a2["share_collision_to_free_time"] == pytest.approx(0.01)
    T = table.iloc[0]
    assert T["base"] == pytest.approx(T["limit"] + T["share_collision_to_free_time"], rel=1e-9)
    assert T["limit_minus_boltzmann"] == pytest.approx(1e-3, abs=3e-4)  # the seeds' mean offset, and curvature
    assert values_at(runs["b"], [2.5])["a2"].shape == (3, 1)
    # a member at another n_dt: its paired difference from the base, seed by seed
    finer = [r.assign(T_over_T0=r["T_over_T0"] + 2e-4 + 1e-5 * s) for s, r in enumerate(runs["b"])]
    table = extrapolate("b", ["b", "b-Y1"], {"collision_to_free_time": [0.01, 0.004]}, runs, [5.0], dsmc,
                        timestep=(100, finer))  # fmt: skip
    T = table.iloc[0]
    assert T["timestep_member_n_dt"] == 100 and T["timestep_effect"] == pytest.approx(2.1e-4, rel=1e-9)
    assert T["timestep_effect_err"] == pytest.approx(1e-5 / np.sqrt(3), rel=1e-6)
    assert table.iloc[1]["timestep_effect"] == pytest.approx(0, abs=1e-15)  # a2 unchanged


@pytest.mark.liggghts
def test_a_family_runs_end_to_end_and_its_limit_is_the_refit_intercept(tmp_path):
    members = {"youngs_modulus": [4.0e9], "packing_fraction": [0.1], "particles": [400], "steps_per_collision": [100]}
    family = {**TINY_COOLING["cases"][0], "family": members}
    proc = snakemake_run(tmp_path, {**TINY_COOLING, "cases": [family]})
    assert proc.returncode == 0, proc.stderr[-3000:]
    table = pd.read_csv(tmp_path / "results/hcs/extrapolation.csv")
    assert set(table["family"]) == {"tiny"} and list(table["t_over_tauc0"]) == pytest.approx([3.0, 3.0], abs=0.01)
    # refit by hand from the members' timeseries: T/T0 at t_max against (tau_col/tau_free, phi), per seed
    config = yaml.safe_load((tmp_path / "config.yaml").read_text())
    validate_config(config)
    T = table[table["quantity"] == "T_over_T0"].iloc[0]
    x, y = [], {}
    for case in config["cases"]:
        setup = case_setup(config, case)
        runs = [pd.read_csv(tmp_path / f"results/hcs/{case['name']}/seed{s}/timeseries.csv") for s in case["seeds"]]
        y[case["name"]] = np.array([np.interp(T["t_over_tauc0"], r["t_over_tauc0"], r["T_over_T0"]) for r in runs])
        x.append([1, setup.collision_to_free_time, setup.packing_fraction, 1 / setup.particles])
    fit = ["tiny", "tiny-Y1", "tiny-phi1", "tiny-N1"]  # the n_dt member is not in the fit
    intercepts = np.linalg.solve(np.array(x[:4]), np.array([y[m] for m in fit]))[0]  # four parameters
    assert T["limit"] == pytest.approx(intercepts.mean(), rel=1e-9)
    assert T["limit_err"] == pytest.approx(intercepts.std(ddof=1) / np.sqrt(2), rel=1e-6)
    assert table["homogeneous"].all()  # 200 particles, 3 tau_c(0): no mode grows
    # the n_dt = 100 member against the base, seed by seed from the same states
    difference = y["tiny-ndt1"] - y["tiny"]
    assert T["timestep_member_n_dt"] == 100 and T["timestep_effect"] == pytest.approx(difference.mean(), rel=1e-9)
    assert T["timestep_effect_err"] == pytest.approx(difference.std(ddof=1) / np.sqrt(2), rel=1e-6)
    # the comparison's limit window: the extrapolated T/T0 against DSMC in the combined standard error
    comparison = pd.read_csv(tmp_path / "results/hcs/comparison.csv")
    limit = comparison[(comparison["window"] == LIMIT_WINDOW) & (comparison["variant"] == "dsmc_exact")].iloc[0]
    z = abs(T["limit_minus_boltzmann"]) / T["limit_minus_boltzmann_err"]
    assert limit["case"] == "tiny" and limit["n_points"] == 1 and limit["T_max_z"] == pytest.approx(z, rel=1e-6)
    assert set(comparison[comparison["window"] == LIMIT_WINDOW]["case"]) == {"tiny"}  # not the members
    # the attribution of the family's base splits DEM - DSMC into the family's parts
    split = pd.read_csv(tmp_path / "results/hcs/attribution.csv").set_index("case").loc["tiny"]
    parts = sum(split[f"T_over_T0_{p}"] for p in FAMILY_PARTS)
    assert parts == pytest.approx(split["T_over_T0_beyond_boltzmann"], rel=1e-9)
    assert split["T_over_T0_beyond_limit"] * split["T_over_T0_paper"] == pytest.approx(T["limit_minus_boltzmann"])
    report = (tmp_path / "results/report/index.html").read_text()
    assert "DEM in the hard-sphere, dilute limit" in report and 'alt="extrapolation.png"' in report
    assert "(iv) split by the families (stiffness, density, size)" in report
    assert "the member at n_dt = 100, from the same states, differs from the base" in report


def test_the_report_quotes_the_last_time_at_which_every_member_was_homogeneous():
    from hcs_pipeline.report.builder import extrapolation_section

    row = {"family": "f", "quantity": "T_over_T0", "base": 0.5, "base_err": 0.01, "limit": 0.49, "limit_err": 0.01,
           "boltzmann": 0.48, "limit_minus_boltzmann": 0.01, "limit_minus_boltzmann_err": 0.01}  # fmt: skip
    table = pd.DataFrame([{**row, "t_over_tauc0": 10.0, "homogeneous": True},
                          {**row, "t_over_tauc0": 60.0, "homogeneous": False}])  # fmt: skip
    text = "".join(extrapolation_section(table, {})["sentences"])
    assert "at t = 10 tau_c(0)" in text and "Later times (homogeneous = False)" in text
