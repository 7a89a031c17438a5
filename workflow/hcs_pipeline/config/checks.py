"""Small named checks of a configuration, each testable alone; :data:`CHECKS` lists them in order.

They run after the schema (which fills in the defaults) and before the family expansion
(validation.validate_config); each raises ConfigError naming the key and the value.  The raw YAML
files a user passes are checked before that by :func:`check_config_file`: YAML 1.1 reads some
strings as numbers a reader would not expect, and Snakemake's YAML layer evaluates expressions.
"""

import math
import re

from .box import MIN_CELLS
from .families import FAMILY_AXES, member_name
from .settings import ConfigError, case_setup
from .wave_box import dem_settings, shear_wave

__all__ = ["CHECKS", "CASE_CHECKS", "numbers_from_strings"]


def _schema_integers(schema, value, path):
    """(path, value) of every value the schema types as integer that is not a Python int (300.0 passes
    JSON Schema's integer type; True is a bool)."""
    kind = schema.get("type")
    if kind == "integer" or ("enum" in schema and all(isinstance(e, int) for e in schema["enum"])):
        if isinstance(value, bool) or not isinstance(value, int):
            yield path, value
    elif kind == "object" and isinstance(value, dict):
        for key, item in value.items():
            if key in schema.get("properties", {}):
                yield from _schema_integers(schema["properties"][key], item, f"{path}.{key}" if path else key)
    elif kind == "array" and isinstance(value, list) and "items" in schema:
        for i, item in enumerate(value):
            yield from _schema_integers(schema["items"], item, f"{path}[{i}]")


_NUMBER = re.compile(r"^[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?$")


def numbers_from_strings(config, schema):
    """Read as numbers the strings written where the schema wants one: Snakemake's ``--config`` passes nested
    values as strings ("dsmc={particles: 300000}"), and PyYAML (YAML 1.1) reads 1e9, without a dot, as a
    string.  Runs before the schema; only strings that are plain decimal numbers are converted."""

    def walk(node_schema, node):
        if isinstance(node, dict):
            for key, item in node.items():
                sub = node_schema.get("properties", {}).get(key)
                if sub is None:
                    continue
                if isinstance(item, str) and sub.get("type") in ("number", "integer") and _NUMBER.match(item):
                    number = float(item)
                    node[key] = int(number) if sub["type"] == "integer" and number.is_integer() else number
                else:
                    walk(sub, item)
        elif isinstance(node, list) and "items" in node_schema:
            for i, item in enumerate(node):
                if isinstance(item, str) and node_schema["items"].get("type") == "number" and _NUMBER.match(item):
                    node[i] = float(item)
                else:
                    walk(node_schema["items"], item)

    walk(schema, config)


def integers_are_integers(config, schema):
    for path, value in _schema_integers(schema, config, ""):
        raise ConfigError(
            f"{path} = {value!r}: must be an integer (write {int(value) if value == int(value) else 'one'})"
        )


def cases_are_given(config, schema):
    if not isinstance(config.get("cases"), list) or not config["cases"]:
        raise ConfigError(f"cases = {config.get('cases')!r}: must be a non-empty list of cases")


def families_are_the_pipelines(config, schema):
    """``families`` is filled in by the pipeline from each case's ``family``; a user's own would make the
    fit pair unrelated cases.  A family the pipeline wrote names a base and members named and set up as
    the expansion makes them: each differs from the base in its one axis."""
    cases = {c["name"]: c for c in config["cases"]}
    for base, members in config.get("families", {}).items():
        if base not in cases or not isinstance(members, list) or members[:1] != [base]:
            raise ConfigError(f"families = {config['families']!r}: set by the pipeline from 'family', not by a user")
        for name in members[1:]:
            member = cases.get(name)
            axes = [a.key for a in FAMILY_AXES if member and any(name == member_name(base, a.key, i) for i in range(6))]
            others = {k: v for k, v in (member or {}).items() if k not in ("name", *axes)}
            base_rest = {k: v for k, v in cases[base].items() if k not in ("name", *axes)}
            if not axes or others != base_rest:
                raise ConfigError(f"families.{base} = {members!r}: set by the pipeline from 'family', not by a user")


def families_are_not_degenerate(config, schema):
    material_y = config["material"]["youngs_modulus"]
    for i, case in enumerate(config["cases"]):
        family = case.get("family")
        if not family:
            continue
        where = f"cases[{i}] ({case['name']}).family"
        if case.get("restitution") == "constant":
            raise ConfigError(
                f"{where}: a family of the constant-restitution control; families extrapolate the "
                "viscoelastic gas (run the control at each setting as its own case)"
            )
        own = {"youngs_modulus": case.get("youngs_modulus", material_y), "steps_per_collision": None}
        for key, values in family.items():
            base_value = case.get(key, own.get(key))
            if key == "steps_per_collision":
                base_value = case.get(key, config["steps_per_collision"])
            for j, value in enumerate(values):
                if value == base_value:
                    raise ConfigError(f"{where}.{key}[{j}] = {value!r}: equals the case's own; a member must differ")


def the_gas_cools(config, schema):
    for i, case in enumerate(config["cases"]):
        where = f"cases[{i}] ({case['name']})"
        for key, elastic in (("delta", 0), ("A", 0), ("epsilon", 1)):
            if key in case and case[key] == elastic:
                raise ConfigError(
                    f"{where}.{key} = {case[key]!r}: an elastic gas does not cool; the homogeneous cooling "
                    "state needs dissipation"
                )


def samples_hold_whole_steps(config, schema):
    """The sampling interval is a whole number of time steps at t = 0; refuse one rounded by more than 5 %."""
    for i, case in enumerate(config["cases"]):
        setup = case_setup(config, case)
        wanted = config["sampling_interval"] * setup.tauc0
        if abs(setup.sample_time / wanted - 1) > 0.05:
            raise ConfigError(
                f"sampling_interval = {config['sampling_interval']!r}: cases[{i}] ({case['name']}) samples every "
                f"{setup.sample_every} time step(s) of {setup.dt:.3g} s, {setup.sample_time / wanted:.3g} times "
                "the interval asked for; choose a longer interval"
            )


def transport_is_resolved(config, schema):
    """The transport study's runs hold 20 particles per cell at its smallest k lambda (the box is one
    wavelength, 2 pi / (k lambda) mean free paths), and its first window fits in its runs."""
    transport = config.get("transport")
    if not transport:
        return
    cells = round(2 * math.pi / min(transport["k_lambda"]) * transport["cells_per_mfp"])
    if transport["particles"] < 20 * cells:
        raise ConfigError(
            f"transport.particles = {transport['particles']!r}: k_lambda = {min(transport['k_lambda'])!r} with "
            f"cells_per_mfp = {transport['cells_per_mfp']!r} needs {cells} cells, at least {20 * cells} particles"
        )
    if transport["start"] + transport["window"] > transport["t_max"]:
        raise ConfigError(
            f"transport.start + transport.window = {transport['start'] + transport['window']!r} > transport.t_max "
            f"= {transport['t_max']!r}: no window of the runs to measure in"
        )
    names = [g["name"] for g in transport["gases"]]
    if len(set(names)) < len(names):
        raise ConfigError(f"transport.gases: names {names!r} must be unique")
    if "dem" in names:
        raise ConfigError("transport.gases: the name 'dem' is taken by the LIGGGHTS runs' folder results/transport/dem")


def dem_shear_wave_fits(config, schema):
    """The DEM shear wave (transport.dem) runs 3D gases of transport.gases in a box at least
    initial_state.MIN_CELLS diameters across, and its first window fits in its runs."""
    dem = (config.get("transport") or {}).get("dem")
    if not dem:
        return
    transport = config["transport"]
    if transport["dimension"] != 3:
        raise ConfigError(f"transport.dimension = {transport['dimension']!r}: transport.dem runs in 3D only")
    deltas = {g["name"]: g["delta"] for g in transport["gases"]}
    unknown = [name for name in dem["gases"] if name not in deltas]
    if unknown:
        raise ConfigError(f"transport.dem.gases: {unknown!r} not among transport.gases {list(deltas)!r}")
    if dem["start"] + dem["window"] > dem["t_max"]:
        raise ConfigError(
            f"transport.dem.start + transport.dem.window = {dem['start'] + dem['window']!r} > transport.dem.t_max "
            f"= {dem['t_max']!r}: no window of the runs to fit"
        )
    for k_lambda in dem["k_lambda"]:
        wave = shear_wave(dem_settings(config), "check", 0.0, k_lambda, dem["amplitude"])
        width = wave.lengths[1] / wave.case.material.diameter
        if width < 2 * MIN_CELLS:
            raise ConfigError(
                f"transport.dem.k_lambda = {k_lambda!r}: the box of transport.dem.particles = {dem['particles']!r} "
                f"is {wave.lengths[0] / wave.case.material.diameter:.0f} diameters long and only {width:.1f} "
                f"across; use more particles (at least {2 * MIN_CELLS} diameters across)"
            )


#: The checks, in order (each: config, schema -> None, or ConfigError).
CHECKS = (
    cases_are_given,
    integers_are_integers,
    families_are_the_pipelines,
    families_are_not_degenerate,
    the_gas_cools,
    transport_is_resolved,
    dem_shear_wave_fits,
)
#: Checks that need the set-up of each case (after the schema's defaults and the family expansion).
CASE_CHECKS = (samples_hold_whole_steps,)
