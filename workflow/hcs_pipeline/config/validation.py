"""Start-up checks: every impossible or pointless setting is refused before the first job.

:func:`validate_config` is the one entry point (the Snakefile and the tests call it):

1. every number is finite (JSON Schema lets NaN through its minimum and maximum);
2. the schema, ``workflow/schemas/config.schema.yaml`` (types, ranges, defaults);
3. :func:`check_config`, the rules that span several fields or need the physics, each a small named
   function in a list: :data:`REFUSALS` (names, speeds, windows, the LIGGGHTS time-step guard), per case
   :data:`CASE_REFUSALS_BEFORE_SET_UP` and :data:`CASE_REFUSALS` (delta also when given as A, the box,
   step counts, output sizes, memory) and :data:`CASE_WARNINGS`, and the core-hours against the budget.
   A new check is a function in the list it belongs to, and a case in tests/pipeline/config/test_bad_config.py.

Every refusal is a :class:`ConfigError` naming the key and the value.  The cost model is in
:mod:`.cost_model`; :mod:`.preflight` checks the machine just before the first job runs.
"""

import math
import re
from pathlib import Path

import yaml

from theory import delta as delta_of
from theory import delta_prime_reduced, hertz_contact_time
from theory.moments import mu2_expansion_ratio

from .box import MIN_CELLS, critical_size
from .checks import CASE_CHECKS, CHECKS, numbers_from_strings
from .contact import RAYLEIGH_FRACTION, rayleigh_time
from .cost_model import DSMC_COLLISIONS_PER_CORE_SECOND, PARTICLE_STEPS_PER_CORE_SECOND, estimate_cost
from .families import expand_families
from .settings import ConfigError, base_material, case_setup, initial_temperature, steps_per_collision

__all__ = [
    "validate_config",
    "check_config",
    "SCHEMA",
    "NAME_PATTERN",
    "DELTA_MAX",
    "MAX_STEPS",
    "MAX_SAMPLES",
    "MAX_VTK_DUMPS",
    "EPSILON_WARNING",
    "EXPANSION_WARNING",
    "COLLISION_TIME_WARNING",
]

SCHEMA = Path(__file__).resolve().parents[2] / "schemas" / "config.schema.yaml"
#: Case names: letters, digits, '_' and '-', matched on the whole string (the schema's pattern is the same).
NAME_PATTERN = r"[A-Za-z0-9_-]+"
#: Largest delta a case may have (also when given as A): epsilon at the thermal speed is then 0.50,
#: a strongly inelastic gas far outside the expansion the paper makes (see EXPANSION_WARNING).
DELTA_MAX = 0.6
#: LIGGGHTS counts steps in a signed 32-bit integer.
MAX_STEPS = 2**31 - 1
#: At most this many samples per run (moments.txt lines) and VTK dumps per run.
MAX_SAMPLES = 100_000
MAX_VTK_DUMPS = 1000
#: Below this initial restitution at the thermal speed the paper's expansion is not trusted.
EPSILON_WARNING = 0.6
#: Above this size of the O(delta'^2) term of mu2 relative to its O(delta') term (at delta'(0)), the
#: paper's truncated expansion is not converged: the dropped O(delta'^3) term is then ~ its square,
#: several per cent of mu2 (theory.moments.mu2_expansion_ratio; 0.15 at delta = 0.1, 0.31 at 0.2).
EXPANSION_WARNING = 0.25
#: A box above this fraction of the linear-stability estimate of the critical size is warned about: the
#: estimate is not conservative.  Measured with config/limits.yaml: at 0.90 of it (delta = 0.1, N = 8000)
#: the shear signal grew past its threshold in 2 of 4 seeds (from 22.5 tau_c(0)); at 0.86 (delta = 0.3,
#: N = 2000) it crossed just above the threshold at 37.5 tau_c(0) in the fixed-step run, not in the
#: adaptive-step one (largest 3.3).
CRITICAL_SIZE_MARGIN = 0.75
#: A collision at the thermal speed longer than this fraction of the mean free time is not instantaneous.
COLLISION_TIME_WARNING = 0.02


def _non_finite(value, path="config"):
    if isinstance(value, dict):
        for key, item in value.items():
            yield from _non_finite(item, f"{path}.{key}" if path != "config" else str(key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from _non_finite(item, f"{path}[{i}]")
    elif isinstance(value, float) and not math.isfinite(value):
        yield path, value


def validate_config(config):
    """Check ``config`` (filling in the schema's defaults, expanding families into their members: the
    member cases replace the family's case, and ``config["families"]`` names them); raise ConfigError or
    return the warnings."""
    from snakemake.utils import validate

    schema = yaml.safe_load(SCHEMA.read_text())
    numbers_from_strings(config, schema)
    for path, value in _non_finite(config):
        raise ConfigError(f"{path} = {value!r}: must be a finite number")
    validate(config, str(SCHEMA))
    for check in CHECKS:
        check(config, schema)
    config["cases"], families = expand_families(config["cases"], config["material"]["youngs_modulus"])
    config["families"] = {**config.get("families", {}), **families}  # validating twice keeps them
    warnings = check_config(config)
    for check in CASE_CHECKS:
        check(config, schema)
    return warnings


def min_steps_per_collision(config, case=None):
    """Smallest n_dt that passes LIGGGHTS's Rayleigh guard for this material, or the case's (fix
    check/timestep/gran)."""
    material = base_material(config, case)
    g_max = config["g_max_over_thermal_speed"] * config["initial_thermal_speed"]
    return hertz_contact_time(g_max, material) / (RAYLEIGH_FRACTION * rayleigh_time(material))


# Refusals that span several fields.  Each raises ConfigError naming the key and the value.


def names_are_safe_and_unique(config):
    names = [c["name"] for c in config["cases"]]
    for i, name in enumerate(names):
        if not re.fullmatch(NAME_PATTERN, name):
            raise ConfigError(f"cases[{i}].name = {name!r}: only letters, digits, '_' and '-'")
        if names.count(name) > 1:
            raise ConfigError(f"cases: duplicate name {name!r}")


def binary_speeds_are_ordered(config):
    b = config["binary_collisions"]
    if not b["speed_min"] < b["speed_max"]:
        raise ConfigError(f"binary_collisions: speed_min ({b['speed_min']}) must be below speed_max ({b['speed_max']})")


def comparison_windows_are_ordered(config):
    cmp = config["comparison"]
    if not cmp["early_window"] <= cmp["late_window_start"]:
        raise ConfigError(
            f"comparison: early_window ({cmp['early_window']}) must not exceed "
            f"late_window_start ({cmp['late_window_start']})"
        )


def the_time_step_passes_the_rayleigh_guard(config):
    n_min = min_steps_per_collision(config)
    if config["steps_per_collision"] < n_min:
        raise ConfigError(
            f"steps_per_collision = {config['steps_per_collision']!r}: this material needs at least "
            f"{math.ceil(n_min * 100) / 100:g} steps per collision at g_max, or LIGGGHTS stops on its "
            f"Rayleigh guard (dt <= {RAYLEIGH_FRACTION} t_Rayleigh)"
        )


REFUSALS = (
    names_are_safe_and_unique,
    binary_speeds_are_ordered,
    comparison_windows_are_ordered,
    the_time_step_passes_the_rayleigh_guard,
)


# Refusals of one case: (config, case, where) before its set-up exists, (config, case, setup, where) after.


def delta_from_A_is_accepted(config, case, where):
    material = base_material(config, case)
    if "A" in case:
        value = delta_of(material.with_A(case["A"]), initial_temperature(config, material))
        if value > DELTA_MAX:
            raise ConfigError(
                f"{where}: A = {case['A']!r} s gives delta = {value:.3g} > {DELTA_MAX} (the largest "
                "delta the study accepts)"
            )


def case_time_step_passes_the_rayleigh_guard(config, case, where):
    n_dt = steps_per_collision(config, case)
    if n_dt < min_steps_per_collision(config, case):
        field = next((k for k in ("steps_per_collision", "youngs_modulus") if k in case), None)
        setting = f"{field} = {case[field]!r}: " if field else ""
        raise ConfigError(
            f"{where}: {setting}steps_per_collision = {n_dt!r} is below the "
            f"{math.ceil(min_steps_per_collision(config, case) * 100) / 100:g} this case needs "
            "(LIGGGHTS's Rayleigh guard)"
        )


def the_box_holds_enough_cells(config, case, setup, where):
    if setup.box < MIN_CELLS * setup.material.diameter:
        raise ConfigError(
            f"{where}: particles = {case['particles']} at packing_fraction = "
            f"{case['packing_fraction']} gives a box of {setup.box / setup.material.diameter:.2f} "
            f"diameters; at least {MIN_CELLS} are needed"
        )


def the_run_has_two_samples(config, case, setup, where):
    if case["t_max"] < 2 * config["sampling_interval"]:
        raise ConfigError(
            f"{where}: t_max = {case['t_max']} is shorter than two sampling intervals ({config['sampling_interval']})"
        )


def the_memory_fits_the_budget(config, case, setup, where):
    memory, _ = estimate_cost(config, setup, case)
    if memory > config["budget"]["memory_gb"] * 1e9:
        raise ConfigError(
            f"{where}: particles = {case['particles']} at packing_fraction = "
            f"{case['packing_fraction']} needs about {memory / 1e9:.1f} GB, more than "
            f"budget.memory_gb = {config['budget']['memory_gb']}"
        )


def liggghts_can_count_the_steps(config, case, setup, where):
    if setup.steps > MAX_STEPS:
        raise ConfigError(
            f"{where}: t_max = {case['t_max']} needs {setup.steps} steps, more than LIGGGHTS can count ({MAX_STEPS})"
        )


def the_outputs_are_bounded(config, case, setup, where):
    if setup.steps // setup.sample_every > MAX_SAMPLES:
        raise ConfigError(
            f"sampling_interval = {config['sampling_interval']!r}: {where} would write "
            f"{setup.steps // setup.sample_every} samples (at most {MAX_SAMPLES})"
        )
    if config["vtk_every"] and setup.steps // config["vtk_every"] > MAX_VTK_DUMPS:
        raise ConfigError(
            f"vtk_every = {config['vtk_every']}: {where} would write "
            f"{setup.steps // config['vtk_every']} VTK files per run (at most {MAX_VTK_DUMPS})"
        )


CASE_REFUSALS_BEFORE_SET_UP = (delta_from_A_is_accepted, case_time_step_passes_the_rayleigh_guard)
CASE_REFUSALS = (
    the_box_holds_enough_cells,
    the_run_has_two_samples,
    the_memory_fits_the_budget,
    liggghts_can_count_the_steps,
    the_outputs_are_bounded,
)


# Warnings for doubtful cases: each returns its text, or None.


def one_seed(config, case, setup, where):
    return f"{where}: one seed gives no error bars" if len(case["seeds"]) < 2 else None


def restitution_beyond_the_papers_range(config, case, setup, where):
    eps0 = setup.initial_restitution
    if not setup.restitution.constant and eps0 < EPSILON_WARNING:
        return (
            f"{where}: delta = {setup.delta:.3g} gives an initial restitution coefficient "
            f"{eps0:.3f} < {EPSILON_WARNING} at the thermal speed, beyond the paper's range of validity"
        )
    return None


def expansion_not_converged(config, case, setup, where):
    expansion = float(mu2_expansion_ratio(delta_prime_reduced(setup.delta)))
    if expansion > EXPANSION_WARNING:
        return (
            f"{where}: delta = {setup.delta:.3g}: the O(delta'^2) term of mu2 is {100 * expansion:.0f}% "
            f"of its O(delta') term (> {100 * EXPANSION_WARNING:.0f}%): the paper's expansion in "
            "delta' is not converged (see the attribution table)"
        )
    return None


def box_near_the_critical_size(config, case, setup, where):
    critical = critical_size(setup)
    if setup.box > CRITICAL_SIZE_MARGIN * critical:
        return (
            f"{where}: the box ({setup.box / setup.material.diameter:.0f} diameters) is "
            f"{100 * setup.box / critical:.0f}% of the linear-stability estimate of the critical size "
            f"({critical / setup.material.diameter:.0f}; warned above {100 * CRITICAL_SIZE_MARGIN:.0f}%, "
            "boxes at 86-90% of it went unstable): the shear mode may grow and the gas leave the homogeneous "
            "state (the homogeneity guard then cuts the comparison)"
        )
    return None


def long_collisions(config, case, setup, where):
    ratio = setup.collision_to_free_time
    if ratio > COLLISION_TIME_WARNING:
        return (
            f"{where}: a collision lasts {100 * ratio:.1f}% of the mean free time; the theory "
            "assumes instantaneous collisions (stiffer material or lower packing fraction)"
        )
    return None


CASE_WARNINGS = (
    one_seed,
    restitution_beyond_the_papers_range,
    expansion_not_converged,
    box_near_the_critical_size,
    long_collisions,
)


def check_config(config):
    """Raise ConfigError for impossible settings (:data:`REFUSALS`, and per case
    :data:`CASE_REFUSALS_BEFORE_SET_UP` and :data:`CASE_REFUSALS`); return warnings (strings) for doubtful
    ones (:data:`CASE_WARNINGS`, and the core-hours against the budget)."""
    for refuse in REFUSALS:
        refuse(config)
    warnings, total_seconds = [], 0.0
    for i, case in enumerate(config["cases"]):
        where = f"cases[{i}] ({case['name']})"
        for refuse in CASE_REFUSALS_BEFORE_SET_UP:
            refuse(config, case, where)
        try:
            setup = case_setup(config, case)
        except (ValueError, ArithmeticError) as err:
            raise ConfigError(f"{where}: {err} (settings {case})") from None
        for refuse in CASE_REFUSALS:
            refuse(config, case, setup, where)
        warnings += [text for warn in CASE_WARNINGS if (text := warn(config, case, setup, where))]
        total_seconds += estimate_cost(config, setup, case)[1]
    budget = config["budget"]
    if total_seconds > budget["core_hours"] * 3600:
        warnings.append(
            f"the study needs about {total_seconds / 3600:.2g} core-hours, more than budget.core_hours = "
            f"{budget['core_hours']} (assuming LIGGGHTS at {PARTICLE_STEPS_PER_CORE_SECOND:.2g} particle-steps "
            f"and the DSMC at {DSMC_COLLISIONS_PER_CORE_SECOND:.2g} collisions per core-second, as measured "
            "on a loaded 2-core machine: scale by your machine's speed)"
        )
    return warnings
