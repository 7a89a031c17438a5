from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from pipeline.config import ConfigError, check_config

validate(config, schema="../schemas/config.schema.yaml")
try:
    CONFIG_WARNINGS = check_config(config)
except ConfigError as err:
    raise WorkflowError(f"Invalid configuration: {err}")
for _warning in CONFIG_WARNINGS:
    logger.warning(f"config warning: {_warning}")

CASES = {case["name"]: case for case in config["cases"]}
NDT_DEFAULT = f"{float(config['steps_per_collision']):g}"
NDT_VALUES = sorted({f"{float(n):g}" for n in config["binary_collisions"]["timestep_study"]} | {NDT_DEFAULT}, key=float)


def seeds_of(case):
    return CASES[case]["seeds"]


def case_settings(wildcards):
    """The configuration one case depends on (a params entry, so that changing any of it reruns the case)."""
    keys = ("material", "initial_thermal_speed", "g_max_over_thermal_speed", "steps_per_collision",
            "sampling_interval")
    return {**{key: config[key] for key in keys}, "case": CASES[wildcards.case]}


def runs_of(pattern):
    """Input function: one path per seed of the case, from a pattern with {case} and {seed}."""
    return lambda wc: [pattern.format(case=wc.case, seed=s) for s in seeds_of(wc.case)]


def all_outputs():
    return ["results/report/index.html", "results/hcs/comparison.csv",
            "results/contact/restitution.csv", "results/contact/timestep.csv"]
