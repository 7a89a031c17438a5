"""Configuration: schema (types, ranges, defaults) and the cross-field checks, each bad input named."""

import copy
import dataclasses

import pytest
import yaml
from snakemake.utils import update_config, validate

from hcs_pipeline.config.cost_model import DSMC_COLLISIONS_PER_CORE_SECOND, PARTICLE_STEPS_PER_CORE_SECOND
from hcs_pipeline.config.restitution import VISCOELASTIC, Restitution
from hcs_pipeline.config.settings import CASE_KEYS, RUN_KEYS, ConfigError, case_settings, case_setup, run_settings
from hcs_pipeline.config.validation import SCHEMA, validate_config
from hcs_pipeline.rundata.moments import steps_per_sample
from theory.contact_lines import tsuji_argument
from theory.laws import ConstantLaw, ExactLaw

from factories import valid_config
from paths import ROOT

SCHEMA = str(SCHEMA)


def test_defaults_filled_in():
    config = valid_config()
    assert config["initial_thermal_speed"] == 1.0 and config["steps_per_collision"] == 50
    assert config["comparison"] == {"early_window": 5.0, "late_window_start": 20.0, "cooling_window": 10.0}
    assert config["binary_collisions"]["timestep_study"] == [25, 50, 100]
    assert config["cases"][0]["a2_initial"] == 0.0
    assert validate_config(config) == []


@pytest.mark.parametrize("shipped", sorted(p.name for p in (ROOT / "config").glob("*.yaml")))
def test_shipped_configs_are_valid(shipped):
    # as Snakemake reads a --configfile: onto the Snakefile's own config/config.yaml
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    update_config(config, yaml.safe_load((ROOT / "config" / shipped).read_text()))
    validate(config, SCHEMA)
    validate_config(config)


def _schema_error(mutate):
    config = valid_config()
    mutate(config)
    with pytest.raises(Exception) as info:
        validate(config, SCHEMA)
    return str(info.value) + str(getattr(info.value, "args", ""))


@pytest.mark.fault("configuration")
@pytest.mark.parametrize(
    "mutate, fragment",
    [
        (lambda c: c["material"].pop("density"), "'density' is a required property"),
        (lambda c: c["material"].update(youngs_modulus="1.0e9"), "'1.0e9' is not of type 'number'"),
        (lambda c: c["material"].update(poisson_ratio=0.5), "poisson_ratio"),
        (lambda c: c["cases"][0].update(particles=1), "1 is less than the minimum of 2"),
        (lambda c: c["cases"][0].update(packing_fraction=0.0), "packing_fraction"),
        (lambda c: c["cases"][0].update(packing_fraction=0.45), "0.45 is greater than the maximum of 0.3"),
        (lambda c: c["cases"][0].update(delta=-0.1), "-0.1 is less than the minimum of 0"),
        (lambda c: c["cases"][0].update(seeds=[1, 1]), "has non-unique elements"),
        (lambda c: c["cases"][0].update(name="a b;shell"), "does not match"),
        (lambda c: c["cases"][0].update(A=1e-7), "is valid under each of"),
        (lambda c: c["cases"][0].pop("delta"), "is not valid under any of the given schemas"),
        (lambda c: c.update(steps_per_collision=5), "5 is less than the minimum of 10"),
        (lambda c: c["cases"][0].update(tmax=3), "Additional properties are not allowed ('tmax' was unexpected)"),
    ],
)
def test_schema_rejects(mutate, fragment):
    assert fragment in _schema_error(mutate)


def test_duplicate_case_names():
    config = valid_config()
    config["cases"].append(copy.deepcopy(config["cases"][0]))
    with pytest.raises(ConfigError, match="cases: duplicate name 'a'"):
        validate_config(config)


def test_box_too_small_names_case_and_values():
    config = valid_config()
    config["cases"][0]["particles"] = 2
    with pytest.raises(ConfigError, match=r"cases\[0\] \(a\): particles = 2 at packing_fraction = 0.05"):
        validate_config(config)


def test_binary_speed_range():
    config = valid_config()
    config["binary_collisions"]["speed_min"] = 10.0
    with pytest.raises(ConfigError, match="speed_min"):
        validate_config(config)


def test_warnings_for_doubtful_cases():
    config = valid_config()
    config["cases"][0].update(delta=0.45, seeds=[3])
    warnings = validate_config(config)
    assert any("initial restitution coefficient" in w and "< 0.6" in w for w in warnings)
    assert any("one seed gives no error bars" in w for w in warnings)


def test_the_budget_warning_says_which_speeds_it_assumed():
    config = valid_config()
    config["budget"]["core_hours"] = 1e-4
    (warning,) = [w for w in validate_config(config) if "core-hours" in w]
    assert "more than budget.core_hours = 0.0001" in warning
    liggghts, dsmc = PARTICLE_STEPS_PER_CORE_SECOND, DSMC_COLLISIONS_PER_CORE_SECOND
    assert f"LIGGGHTS at {liggghts:.2g} particle-steps and the DSMC at {dsmc:.2g} collisions per core-second" in warning


def test_case_setup_time_step_and_sampling():
    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    assert setup.delta == pytest.approx(0.1)
    assert setup.steps % setup.sample_every == 0
    assert setup.sample_every * setup.dt / setup.tauc0 == pytest.approx(0.25, rel=1e-3)
    assert setup.steps * setup.dt / setup.tauc0 == pytest.approx(5, rel=1e-3)
    assert setup.collision_to_free_time < 0.01


def test_case_setup_reads_only_the_case_keys():
    # the params of every case rule carry CASE_KEYS: a setting case_setup reads beyond them would not
    # rerun the case when it changes
    class Recorder(dict):
        def __init__(self, *a):
            super().__init__(*a)
            self.read = set()

        def __getitem__(self, key):
            self.read.add(key)
            return super().__getitem__(key)

        def get(self, key, default=None):
            self.read.add(key)
            return super().get(key, default)

    config = valid_config()
    recorder = Recorder(config)
    full = case_setup(recorder, config["cases"][0])
    assert recorder.read == set(CASE_KEYS) | set(RUN_KEYS)
    assert case_setup(run_settings(config, config["cases"][0]), config["cases"][0]) == full
    # without the run keys (rules that neither run nor verify LIGGGHTS) the time-step rule is unknown
    partial = case_setup(case_settings(config, config["cases"][0]), config["cases"][0])
    assert partial == dataclasses.replace(full, adaptive=None)
    with pytest.raises(ValueError, match="adaptive_time_step not given"):
        steps_per_sample(partial, 1.0, 1.0)


def test_a_cases_restitution_gives_its_contact_dsmc_laws_and_law():
    control = case_setup(valid_config(), {**valid_config()["cases"][0], "restitution": "constant", "epsilon": 0.9})
    viscoelastic = case_setup(valid_config(), valid_config()["cases"][0])
    assert control.restitution == Restitution(0.9) and viscoelastic.restitution == VISCOELASTIC
    assert control.restitution.dsmc_laws == ("constant",) and viscoelastic.restitution.dsmc_laws == ("exact", "series")
    assert control.restitution.engine_variables() == {
        "constant_restitution": 1,
        "epsilon": 0.9,
        "tsuji_epsilon": tsuji_argument(0.9),  # LAMMPS's contact_constant.in
    }
    assert viscoelastic.restitution.engine_variables() == {}
    # the control's theory and DSMC use the epsilon its contact realises, when measured
    assert control.restitution.law(0.897) == ConstantLaw(0.897) and control.restitution.law() == ConstantLaw(0.9)
    assert isinstance(viscoelastic.restitution.law(0.897), ExactLaw)
    assert control.initial_restitution == 0.9 and 0.8 < viscoelastic.initial_restitution < 1


def test_a_cluster_jobs_validation_fills_in_expands_and_warns_as_the_submitting_runs_does():
    for name in ("limits.yaml", "config.yaml"):  # with families; with a warning (delta03's expansion)
        written = yaml.safe_load((ROOT / "config" / name).read_text())
        submitting, job = copy.deepcopy(written), copy.deepcopy(written)
        warnings = validate_config(submitting)
        assert validate_config(job, refusals=False) == warnings and job == submitting
    assert any("not converged" in w for w in warnings)
    bad = {**copy.deepcopy(written), "comparison": {"early_window": 30.0}}  # after late_window_start: refused
    with pytest.raises(ConfigError):
        validate_config(copy.deepcopy(bad))
    validate_config(bad, refusals=False)  # a job's Snakemake trusts the run that submitted it
