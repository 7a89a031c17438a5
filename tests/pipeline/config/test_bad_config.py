"""Every impossible or pointless setting is refused before any job, naming the key and the value.

One parametrised table, run through the validation entry point that the Snakefile calls
(hcs_pipeline.validation.validate_config); a few go through 'snakemake -n' to show that no job ran.
"""

import copy
import os
import re
import subprocess
import sys
import time

import pytest
import yaml
from snakemake.exceptions import WorkflowError

from hcs_pipeline.config.box import MAX_PACKING_FRACTION
from hcs_pipeline.config.checks import DELTA_MAX, NAME_PATTERN, min_steps_per_collision
from hcs_pipeline.config.config_file import MAX_CONFIG_BYTES, check_config_file, duplicate_keys
from hcs_pipeline.config.contact import MIN_STEPS_PER_COLLISION
from hcs_pipeline.config.preflight import preflight
from hcs_pipeline.config.settings import ConfigError
from hcs_pipeline.config.validation import SCHEMA, validate_config
from theory.sonine import A2_RANGE

from paths import ROOT
from tiny_run import snakemake_run

BASE = {
    "material": {"youngs_modulus": 1e9, "poisson_ratio": 0.3, "density": 2500.0, "diameter": 1e-3},
    "cases": [{"name": "a", "delta": 0.1, "packing_fraction": 0.05, "particles": 300, "seeds": [1, 2], "t_max": 5}],
}
NAN, INF = float("nan"), float("inf")


def _set(path, value):
    def mutate(config):
        *keys, last = path
        target = config
        for key in keys:
            target = target.setdefault(key, {}) if isinstance(key, str) else target[key]
        target[last] = value

    return mutate


def _case(**kw):
    return lambda c: c["cases"][0].update(kw)


# (mutation, fragments the message must contain: the key and the value)
BAD = {
    # not finite
    "NaN Young's modulus": (_set(["material", "youngs_modulus"], NAN), ["material.youngs_modulus", "nan"]),
    "inf density": (_set(["material", "density"], INF), ["material.density", "inf"]),
    "NaN delta": (_case(delta=NAN), ["cases[0].delta", "nan"]),
    "-inf t_max": (_case(t_max=-INF), ["cases[0].t_max", "-inf"]),
    "NaN sampling interval": (_set(["sampling_interval"], NAN), ["sampling_interval", "nan"]),
    "inf thermal speed": (_set(["initial_thermal_speed"], INF), ["initial_thermal_speed", "inf"]),
    "NaN a2_initial": (_case(a2_initial=NAN), ["cases[0].a2_initial", "nan"]),
    "NaN in the time-step study": (
        _set(["binary_collisions", "timestep_study"], [25, NAN]),
        ["binary_collisions.timestep_study[1]", "nan"],
    ),
    "inf budget": (_set(["budget", "memory_gb"], INF), ["budget.memory_gb", "inf"]),
    # types and ranges (schema)
    "string modulus": (_set(["material", "youngs_modulus"], "1.0e9 Pa"), ["youngs_modulus", "'1.0e9 Pa'"]),
    "Poisson ratio 0.5": (_set(["material", "poisson_ratio"], 0.5), ["poisson_ratio", "0.5"]),
    "modulus beyond diamond": (_set(["material", "youngs_modulus"], 1e14), ["youngs_modulus", "100000000000000.0"]),
    "diameter 10 m": (_set(["material", "diameter"], 10.0), ["diameter", "10.0"]),
    "negative density": (_set(["material", "density"], -1.0), ["density", "-1.0"]),
    "thermal speed 1 km/s": (_set(["initial_thermal_speed"], 1000.0), ["initial_thermal_speed", "1000.0"]),
    "one particle": (_case(particles=1), ["particles", "1 is less than the minimum of 2"]),
    "1e8 particles": (_case(particles=10**8), ["particles", "100000000"]),
    "fractional particles": (_case(particles=300.5), ["particles", "300.5"]),
    "dense packing": (_case(packing_fraction=MAX_PACKING_FRACTION + 0.01), ["packing_fraction", "0.31"]),
    "zero packing": (_case(packing_fraction=0.0), ["packing_fraction", "0.0"]),
    "delta 0.8": (_case(delta=0.8), ["delta", "0.8"]),
    "negative delta": (_case(delta=-0.1), ["delta", "-0.1"]),
    "a2 out of range": (_case(a2_initial=A2_RANGE[1] + 0.1), ["a2_initial", "0.7"]),
    "duplicate seeds": (_case(seeds=[1, 1]), ["seeds", "[1, 1]"]),
    "negative seed": (_case(seeds=[-1]), ["seeds", "-1"]),
    "no seeds": (_case(seeds=[]), ["seeds", "[]"]),
    "typo in a key": (_case(tmax=3), ["tmax", "unexpected"]),
    "n_dt 5": (_set(["steps_per_collision"], 5), ["steps_per_collision", "5"]),
    "n_dt 1e6": (_set(["steps_per_collision"], 1e6), ["steps_per_collision", "1000000.0"]),
    "g_max 100": (_set(["g_max_over_thermal_speed"], 100.0), ["g_max_over_thermal_speed", "100.0"]),
    "mpi_ranks 0": (_set(["mpi_ranks"], 0), ["mpi_ranks", "0"]),
    "negative vtk": (_set(["vtk_every"], -5), ["vtk_every", "-5"]),
    "an unknown engine": (_set(["engine"], "yade"), ["engine", "yade"]),
    "a case's unknown engine": (_case(engine="LAMMPS"), ["['cases'][0]['engine']", "LAMMPS"]),
    "a cross-check of no case": (_set(["cross_check"], ["nope"]), ["cross_check[0] = 'nope'", "no case"]),
    "VTK dumps of a LAMMPS run": (
        lambda c: (c.update(vtk_every=100), c["cases"][0].update(engine="lammps")),
        ["vtk_every = 100", "LAMMPS"],
    ),
    "1000 binary speeds": (_set(["binary_collisions", "speeds"], 1000), ["speeds", "1000"]),
    "DSMC with 10 particles": (_set(["dsmc", "particles"], 10), ["particles", "10"]),
    "DSMC with one seed": (_set(["dsmc", "seeds"], 1), ["seeds", "1"]),
    "constant restitution without epsilon": (_case(restitution="constant"), ["restitution", "constant"]),
    "epsilon without restitution": (
        lambda c: (c["cases"][0].pop("delta"), c["cases"][0].update(epsilon=0.9)),
        ["epsilon", "restitution"],
    ),
    "epsilon 1.5": (
        lambda c: (c["cases"][0].pop("delta"), c["cases"][0].update(restitution="constant", epsilon=1.5)),
        ["epsilon", "1.5"],
    ),
    # whole-string names
    "name with a newline": (_case(name="a\n"), ["cases[0].name", "'a\\n'"]),
    "name with a semicolon": (_case(name="x;rm"), ["name", "'x;rm'"]),
    # cross-field and physics (check_config)
    "duplicate names": (lambda c: c["cases"].append(copy.deepcopy(c["cases"][0])), ["cases", "duplicate name 'a'"]),
    "A beyond delta 0.6": (
        lambda c: (c["cases"][0].pop("delta"), c["cases"][0].update(A=1e-4)),
        ["cases[0] (a): A = 0.0001", "delta = "],
    ),
    "n_dt below the Rayleigh guard": (_set(["steps_per_collision"], 10), ["steps_per_collision = 10", "13.54"]),
    "box too small": (_case(particles=2), ["particles = 2", "packing_fraction = 0.05"]),
    "t_max shorter than two samples": (_case(t_max=0.3), ["t_max = 0.3", "sampling intervals"]),
    "more steps than LIGGGHTS counts": (
        lambda c: (c.update(steps_per_collision=5000), c["cases"][0].update(t_max=9000)),
        ["t_max = 9000", "steps"],
    ),
    "too many samples": (
        lambda c: (c.update(sampling_interval=0.001), c["cases"][0].update(t_max=200)),
        ["sampling_interval = 0.001", "samples"],
    ),
    "too many VTK files": (_set(["vtk_every"], 1), ["vtk_every = 1", "VTK files"]),
    "memory beyond the budget": (_case(particles=5_000_000), ["particles = 5000000", "budget.memory_gb = 4.0"]),
    "tiny packing, huge box": (_case(packing_fraction=1e-7), ["packing_fraction = 1e-07", "GB"]),
    "speed range reversed": (
        lambda c: c.setdefault("binary_collisions", {}).update(speed_min=6.0),
        ["speed_min (6.0)", "speed_max"],
    ),
    "windows reversed": (_set(["comparison", "early_window"], 30.0), ["early_window (30.0)", "late_window_start"]),
    # the outside test's findings (second round): each passed the check, or failed with a traceback
    "float particles": (_case(particles=300.0), ["cases[0].particles = 300.0", "integer"]),
    "float dimension": (_case(dimension=2.0), ["cases[0].dimension = 2.0", "integer"]),
    "float DSMC seeds": (_set(["dsmc", "seeds"], 2.0), ["dsmc.seeds = 2.0", "integer"]),
    "float seeds": (_case(seeds=[1.0, 2.0]), ["cases[0].seeds[0] = 1.0", "integer"]),
    "a user's families": (_set(["families"], {"a": ["a", "b"]}), ["families", "set by the pipeline"]),
    "a family member equal to the base": (
        _case(family={"packing_fraction": [0.05]}),
        ["family.packing_fraction[0] = 0.05", "equals the case's own"],
    ),
    "a family of the control": (
        lambda c: (
            c["cases"][0].pop("delta"),
            c["cases"][0].update(restitution="constant", epsilon=0.9, family={"packing_fraction": [0.02]}),
        ),
        ["cases[0] (a).family", "constant-restitution"],
    ),
    "delta 0": (_case(delta=0.0), ["cases[0] (a).delta = 0.0", "does not cool"]),
    "A 0": (lambda c: (c["cases"][0].pop("delta"), c["cases"][0].update(A=0.0)), ["cases[0] (a).A = 0.0", "cool"]),
    "epsilon 1": (
        lambda c: (c["cases"][0].pop("delta"), c["cases"][0].update(restitution="constant", epsilon=1.0)),
        ["cases[0] (a).epsilon = 1.0", "does not cool"],
    ),
    "epsilon 0.05, LIGGGHTS's lower bound": (
        lambda c: (c["cases"][0].pop("delta"), c["cases"][0].update(restitution="constant", epsilon=0.05)),
        ["epsilon", "0.05"],
    ),
    "Young's modulus below LIGGGHTS's 5e6": (
        _set(["material", "youngs_modulus"], 1e6),
        ["youngs_modulus", "1000000.0"],
    ),
    "density 1e-300": (_set(["material", "density"], 1e-300), ["density", "1e-300"]),
    "a sampling interval below one step": (
        _set(["sampling_interval"], 1e-5),
        ["sampling_interval = 1e-05", "time step"],
    ),
    # found by the third outside test (issue 34): each once a traceback or accepted
    "a practically elastic delta": (_case(delta=1e-12), ["cases[0] (a): delta = 1e-12", "practically does not cool"]),
    "a practically elastic A": (
        lambda c: (c["cases"][0].pop("delta"), c["cases"][0].update(A=1e-300)),
        ["cases[0] (a): A = 1e-300", "practically does not cool"],
    ),
    "a 400-digit memory budget": (
        _set(["budget", "memory_gb"], int("9" * 400)),
        ["budget.memory_gb = an integer of 400 digits", "finite"],
    ),
    "a user's family of its base alone": (_set(["families"], {"a": ["a"]}), ["families = {'a': ['a']}", "pipeline"]),
    "delta and A in one case": (_case(A=1e-7), ["cases[0] (a): delta = 0.1 and A = 1e-07", "not both"]),
    "delta with restitution constant": (
        _case(restitution="constant", epsilon=0.9),
        ["cases[0] (a): delta = 0.1", "restitution: constant takes epsilon"],
    ),
    "epsilon on a viscoelastic case": (
        _case(restitution="viscoelastic", epsilon=0.9),
        ["cases[0] (a): epsilon = 0.9 without restitution: constant"],
    ),
    "an early window shorter than a sample": (
        _set(["comparison"], {"early_window": 0.1}),
        ["comparison.early_window = 0.1", "sampling_interval (0.25)"],
    ),
    "a cooling window shorter than a sample": (
        _set(["comparison"], {"cooling_window": 0.2}),
        ["comparison.cooling_window = 0.2", "sampling_interval (0.25)"],
    ),
    "family values that coincide": (
        _case(family={"packing_fraction": [0.02, 0.02 * (1 + 1e-12)]}),
        ["family.packing_fraction[1]", "coincides with another member's"],
    ),
    "k_lambda values that coincide": (
        _set(["transport"], {"k_lambda": [0.1, 0.1 + 1e-13], "gases": [{"name": "g", "delta": 0.1}]}),
        ["transport.k_lambda[1]", "coincides"],
    ),
    # the instability study
    "instability boxes named twice": (
        _set(["instability"], {"boxes": [{"name": "b", "delta": 0.3, "size": 1.1, "t_max": 50}] * 2}),
        ["instability.boxes", "unique"],
    ),
    "instability box with delta and epsilon": (
        _set(["instability"], {"boxes": [{"name": "b", "delta": 0.3, "epsilon": 0.9, "size": 1.1, "t_max": 50}]}),
        ["instability.boxes[0] (b)", "takes delta and no epsilon"],
    ),
    "instability constant box without epsilon": (
        _set(["instability"], {"boxes": [{"name": "b", "restitution": "constant", "size": 1.1, "t_max": 50}]}),
        ["instability.boxes[0] (b)", "restitution: constant takes epsilon"],
    ),
    "instability box too large": (
        _set(["instability"], {"boxes": [{"name": "b", "delta": 0.3, "size": 5, "t_max": 50}]}),
        ["instability", "size", "5"],
    ),
    # the transport study
    "transport without gases": (_set(["transport"], {}), ["gases"]),
    "transport cells under-filled": (
        _set(["transport"], {"particles": 20000, "k_lambda": [0.05, 0.1], "gases": [{"name": "g", "delta": 0.1}]}),
        ["transport.particles = 20000", "k_lambda = 0.05", "cells"],
    ),
    "transport window beyond its runs": (
        _set(["transport"], {"t_max": 10, "start": 8, "window": 5, "gases": [{"name": "g", "delta": 0.1}]}),
        ["transport.start + transport.window = 13", "t_max = 10"],
    ),
    "transport gases named twice": (
        _set(["transport"], {"gases": [{"name": "g", "delta": 0.1}, {"name": "g", "delta": 0.3}]}),
        ["transport.gases", "unique"],
    ),
    "transport gas name with a path": (
        _set(["transport"], {"gases": [{"name": "../x", "delta": 0.1}]}),
        ["../x", "does not match"],
    ),
    "transport particles a float": (
        _set(["transport"], {"particles": 1e6, "gases": [{"name": "g", "delta": 0.1}]}),
        ["transport.particles = 1000000.0", "integer"],
    ),
    "transport delta beyond 0.5": (_set(["transport"], {"gases": [{"name": "g", "delta": 0.7}]}), ["0.7"]),
    # the shear wave in LIGGGHTS
    "dem gas not among the gases": (
        _set(["transport"], {"gases": [{"name": "g", "delta": 0.1}], "dem": {"gases": ["h"]}}),
        ["transport.dem.gases", "'h'", "not among transport.gases"],
    ),
    "dem in 2D": (
        _set(["transport"], {"dimension": 2, "gases": [{"name": "g", "delta": 0.1}], "dem": {"gases": ["g"]}}),
        ["transport.dem.gases", "['g']", "2D gases", "3D only"],
    ),
    "dem of a 2D gas in a 3D study": (
        _set(["transport"], {"gases": [{"name": "g", "delta": 0.1, "dimension": 2}], "dem": {"gases": ["g"]}}),
        ["transport.dem.gases", "['g']", "2D gases", "3D only"],
    ),
    "transport cooling of an elastic gas only": (
        _set(["transport"], {"modes": ["cooling"], "gases": [{"name": "g", "delta": 0.0}]}),
        ["transport.modes = ['cooling']", "'g'", "nothing to run"],
    ),
    "transport gas in 4D": (
        _set(["transport"], {"gases": [{"name": "g", "delta": 0.1, "dimension": 4}]}),
        ["dimension", "4"],
    ),
    "dem box too narrow": (
        _set(
            ["transport"],
            {"gases": [{"name": "g", "delta": 0.1}], "dem": {"gases": ["g"], "particles": 500, "k_lambda": [0.05]}},
        ),
        ["transport.dem.k_lambda = 0.05", "transport.dem.particles = 500", "across"],
    ),
    "dem window beyond its runs": (
        _set(
            ["transport"],
            {"gases": [{"name": "g", "delta": 0.1}], "dem": {"gases": ["g"], "t_max": 10, "start": 5, "window": 8}},
        ),
        ["transport.dem.start + transport.dem.window = 13", "transport.dem.t_max = 10"],
    ),
    "dem amplitude beyond 0.5": (
        _set(["transport"], {"gases": [{"name": "g", "delta": 0.1}], "dem": {"gases": ["g"], "amplitude": 0.8}}),
        ["0.8"],
    ),
    "a gas named dem": (_set(["transport"], {"gases": [{"name": "dem", "delta": 0.1}]}), ["transport.gases", "'dem'"]),
}


@pytest.mark.fault("configuration")
@pytest.mark.parametrize("name", BAD)
def test_bad_configuration_is_refused_naming_key_and_value(name):
    mutate, fragments = BAD[name]
    config = copy.deepcopy(BASE)
    mutate(config)
    with pytest.raises((ConfigError, WorkflowError)) as err:
        validate_config(config)
    message = str(err.value)
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"


def test_at_least_forty_cases():
    assert len(BAD) >= 40


RAW_FILES = {
    "octal seeds": (
        "seeds: [010, 011]",
        "seeds[0] = 010: YAML 1.1 reads a number with a leading zero as 8 (octal); write 8, or 10 if that is meant",
    ),
    "a seed 08, a string to YAML 1.1": (
        "seeds: [08]",
        "seeds[0] = 08: YAML 1.1 reads a number with a leading zero as the string '08'; write 8",
    ),
    "a python tag": ("budget: !!python/name:os.system", "the tag tag:yaml.org,2002:python/name:os.system is refused"),
    "sexagesimal t_max": ("t_max: 1:00", "YAML 1.1 reads this as 60"),
    "expressions": ("__use_yte__: true", "__use_yte__"),
    "cases as a mapping": ("cases: {}", "cases = {}: must be a non-empty list"),
    "no cases": ("cases: []", "cases = []: must be a non-empty list"),
}


@pytest.mark.fault("configuration")
@pytest.mark.parametrize("name", RAW_FILES)
def test_a_configuration_file_is_checked_as_written(tmp_path, name):
    text, message = RAW_FILES[name]
    path = tmp_path / "c.yaml"
    if text.startswith(("seeds", "t_max")):
        text = (
            "cases:\n  - {name: a, delta: 0.1, packing_fraction: 0.05, particles: 300, " + text.replace(": ", "=") + "}"
        )
        text = text.replace("seeds=", "seeds: ").replace("t_max=", "t_max: ")
    path.write_text(text + "\n")
    with pytest.raises(ConfigError, match=re.escape(message)):
        check_config_file(path)
    check_config_file(ROOT / "config" / "config.yaml")  # the shipped files pass
    check_config_file(ROOT / "config" / "beyond.yaml")


def test_a_merge_key_is_a_valid_configuration(tmp_path):
    # '<<: *anchor' (YAML's merge key, which Snakemake reads) once died in duplicate_keys
    path = tmp_path / "c.yaml"
    path.write_text(
        "base: &base {delta: 0.1, packing_fraction: 0.05, particles: 300, seeds: [1, 2], t_max: 5}\n"
        "cases:\n  - {<<: *base, name: a}\n  - {<<: *base, name: b, delta: 0.2, delta: 0.3}\n"
    )
    check_config_file(path)
    assert duplicate_keys(path) == ["'delta' (line 4)"]  # the merged delta is overridden, not duplicated


@pytest.mark.fault("configuration")
def test_a_huge_configuration_file_is_refused_unread(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("x: " + "a" * (MAX_CONFIG_BYTES + 1))
    with pytest.raises(ConfigError, match="more than a configuration needs"):
        check_config_file(path)


@pytest.mark.fault("configuration")
def test_snakemake_refuses_an_octal_seed_before_any_job(tmp_path):
    (tmp_path / "c.yaml").write_text(
        "cases:\n  - {name: a, delta: 0.1, packing_fraction: 0.05, particles: 300, seeds: [010], t_max: 5}\n"
    )
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(tmp_path),
         "--configfile", str(tmp_path / "c.yaml"), "-n"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert (
        proc.returncode != 0
        and "seeds[0] = 010" in proc.stdout + proc.stderr
        and "write 8" in proc.stdout + proc.stderr
    )
    assert not (tmp_path / "results").exists()


def test_schema_bounds_are_the_code_constants():
    schema = yaml.safe_load(SCHEMA.read_text())
    case = schema["properties"]["cases"]["items"]["properties"]
    assert case["packing_fraction"]["maximum"] == MAX_PACKING_FRACTION
    assert (case["a2_initial"]["minimum"], case["a2_initial"]["maximum"]) == A2_RANGE
    assert (
        case["delta"]["maximum"]
        == DELTA_MAX
        == schema["properties"]["binary_collisions"]["properties"]["delta"]["maximum"]
    )
    assert case["name"]["pattern"] == f"^{NAME_PATTERN}$"
    assert schema["properties"]["steps_per_collision"]["minimum"] == MIN_STEPS_PER_COLLISION
    assert (
        schema["properties"]["binary_collisions"]["properties"]["timestep_study"]["items"]["minimum"]
        == MIN_STEPS_PER_COLLISION
    )


def test_default_material_needs_14_steps_per_collision():
    # measured with LIGGGHTS: n_dt = 13 stops on the Rayleigh guard (20.8 % of t_Rayleigh), 14 runs
    config = copy.deepcopy(BASE)
    validate_config(config)
    assert 13 < min_steps_per_collision(config) < 14
    config["steps_per_collision"] = 14
    assert validate_config(config) is not None


@pytest.mark.fault("configuration")
def test_duplicate_yaml_keys_are_found(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("material:\n  density: 1.0\n  density: 2.0\nmpi_ranks: 1\nmpi_ranks: 2\n")
    assert duplicate_keys(path) == ["'density' (line 3)", "'mpi_ranks' (line 5)"]
    assert duplicate_keys(ROOT / "config" / "config.yaml") == []


@pytest.mark.fault("pre-flight")
def test_preflight(tmp_path, monkeypatch):
    config = copy.deepcopy(BASE)
    validate_config(config)
    preflight(config, tmp_path / "results")
    with pytest.raises(ConfigError, match="mpi_ranks = 3: this machine has 2 cores"):
        preflight({**config, "mpi_ranks": 3}, tmp_path / "results", cores=2)
    with pytest.raises(ConfigError, match="not writable"):  # not even root can create folders in /proc
        preflight(config, "/proc/results")
    with pytest.raises(ConfigError, match="'.*my results' has a space in its path"):
        preflight(config, tmp_path / "my results")
    assert not (tmp_path / "my results").exists()
    # a result dated in the future (tester: Snakemake then deleted the timeseries made from it)
    moments = tmp_path / "results/hcs/a/seed1/moments.txt"
    moments.parent.mkdir(parents=True)
    moments.write_text("sample\n")
    os.utime(moments, (time.time(), time.time() + 3600))
    with pytest.raises(ConfigError, match=r"1 file\(s\) in .* future: .*seed1/moments.txt \(36\d\d s ahead\)"):
        preflight(config, tmp_path / "results")
    os.utime(moments, (time.time(), time.time() + 30))  # within a shared file system's clock skew
    preflight(config, tmp_path / "results")
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(ConfigError, match="'liggghts' is not on PATH"):
        preflight(config, tmp_path / "results")


@pytest.mark.fault("configuration")
@pytest.mark.parametrize(
    "name", ["NaN delta", "name with a newline", "n_dt below the Rayleigh guard", "memory beyond the budget"]
)
def test_snakemake_refuses_before_any_job(tmp_path, name):
    mutate, fragments = BAD[name]
    config = copy.deepcopy(BASE)
    mutate(config)
    proc = snakemake_run(tmp_path, config)
    assert proc.returncode != 0
    assert fragments[0] in proc.stderr + proc.stdout
    assert not (tmp_path / "results").exists() and not (tmp_path / "logs").exists()


@pytest.mark.fault("configuration")
def test_numbers_written_as_strings_are_read_as_numbers():
    # what Snakemake's --config passes for nested values, and what PyYAML makes of 1e9 (no dot)
    config = copy.deepcopy(BASE)
    config["material"]["youngs_modulus"] = "1e9"
    config["dsmc"] = {"particles": "300000"}
    config["cases"][0]["t_max"] = "5"
    validate_config(config)
    assert config["material"]["youngs_modulus"] == 1e9 and config["dsmc"]["particles"] == 300000
    assert isinstance(config["dsmc"]["particles"], int) and config["cases"][0]["t_max"] == 5
    config = copy.deepcopy(BASE)
    config["dsmc"] = {"particles": "3e5x"}
    with pytest.raises((ConfigError, WorkflowError), match="3e5x"):
        validate_config(config)
