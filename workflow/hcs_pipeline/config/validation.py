"""Start-up checks: every impossible or pointless setting is refused before the first job.

:func:`validate_config` is the one entry point (the Snakefile and the tests call it):

1. numbers written as strings are read as numbers (:func:`numbers_from_strings`), and every number is
   finite (JSON Schema lets NaN through its minimum and maximum);
2. the schema, ``workflow/schemas/config.schema.yaml`` (types, ranges, defaults);
3. the checks of :data:`.checks.CHECKS`, one list: those before the schema, those of the configuration
   as written, the family expansion, those of the study and of each case, and last the study's warnings.

Every refusal is a :class:`ConfigError` naming the key and the value.  The YAML file itself is checked
before Snakemake reads it (:mod:`.config_file`); :mod:`.preflight` checks the machine just before the first
job runs.
"""

import math
import re
import sys
from pathlib import Path

import yaml

from .checks import CHECKS, Subject
from .families import expand_families
from .settings import ConfigError

__all__ = ["validate_config", "numbers_from_strings", "SCHEMA"]

SCHEMA = Path(__file__).resolve().parents[2] / "schemas" / "config.schema.yaml"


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


def _non_finite(value, path="config"):
    if isinstance(value, dict):
        for key, item in value.items():
            yield from _non_finite(item, f"{path}.{key}" if path != "config" else str(key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from _non_finite(item, f"{path}[{i}]")
    elif isinstance(value, float) and not math.isfinite(value):
        yield path, value
    elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > sys.float_info.max:
        yield path, value  # an integer beyond every float: the checks' arithmetic would overflow


def _run(check, subject, warnings):
    message = check.test(subject)
    if message is not None and not check.warns:
        raise ConfigError(message)
    if message is not None:
        warnings.append(message)


def validate_config(config, refusals=True):
    """Check ``config`` (filling in the schema's defaults, expanding families into their members: the
    member cases replace the family's case, and ``config["families"]`` names them); raise ConfigError or
    return the warnings.  ``refusals=False`` skips the checks that refuse, for the Snakemake of a job that a
    cluster runs: the run that submitted it has checked the same configuration (its ``--configfiles`` and
    ``--config``), and those checks (the HCS ODE among them) would cost each job a second of start-up; the
    warnings are still made (the report's job shows them)."""
    from snakemake.utils import validate

    schema = yaml.safe_load(SCHEMA.read_text())
    numbers_from_strings(config, schema)
    for path, value in _non_finite(config):
        shown = f"an integer of {len(str(abs(value)))} digits" if isinstance(value, int) else repr(value)
        raise ConfigError(f"{path} = {shown}: must be a finite number")
    warnings, study = [], Subject(config, schema)
    selected = [c for c in CHECKS if refusals or c.warns]
    for check in (c for c in selected if c.over == "raw"):
        _run(check, study, warnings)
    validate(config, str(SCHEMA))
    for check in (c for c in selected if c.over == "written"):
        _run(check, study, warnings)
    config["cases"], families = expand_families(config["cases"], config["material"]["youngs_modulus"])
    config["families"] = {**config.get("families", {}), **families}  # validating twice keeps them
    for case in config["cases"]:  # a LIGGGHTS case keeps the settings (and results) it had before engines
        if case.setdefault("engine", config["engine"]) == "liggghts":
            del case["engine"]
    for check in (c for c in selected if c.over == "study" and not c.warns):
        _run(check, study, warnings)
    for i, case in enumerate(config["cases"]):
        subject = Subject(config, schema, case, i)
        for check in (c for c in selected if c.over == "case"):
            _run(check, subject, warnings)
    for check in (c for c in selected if c.over == "study" and c.warns):  # when every case has passed
        _run(check, study, warnings)
    return warnings
