"""Every check of a configuration, in one list: :data:`CHECKS`.

A check is a function of one :class:`Subject` (the configuration, its schema and, for a check of one case,
that case and its lazily built set-up) that returns a message, or None when the configuration passes.  Its
:class:`Check` entry says what it looks at (``over``) and whether its message refuses the configuration (a
:class:`ConfigError` naming the key and the value) or only warns (``warns``).  validation.validate_config runs
them: the ``raw`` checks before the schema (in place of its less readable messages), the ``written`` checks
after it and before the family expansion, then the ``study`` checks and,
for each case, the ``case`` checks, in the list's order.  A new check is a function here, a row of
:data:`CHECKS`, and a case in tests/pipeline/config/test_bad_config.py.
"""

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

from theory import delta as delta_of
from theory import delta_prime_reduced, hertz_contact_time
from theory.collision import DELTA_MAX
from theory.hcs import constant_restitution_variants, hcs_reduced
from theory.moments import mu2_expansion_ratio

from .box import MIN_CELLS, critical_size
from .contact import RAYLEIGH_FRACTION, rayleigh_time
from .cost_model import DSMC_COLLISIONS_PER_CORE_SECOND, PARTICLE_STEPS_PER_CORE_SECOND, estimate_cost
from .families import FAMILY_AXES, member_name
from .settings import (
    ConfigError,
    base_material,
    case_setup,
    initial_temperature,
    steps_per_collision,
    transport_gas_dimension,
)
from .wave_box import dem_settings, shear_wave

#: Case names: letters, digits, '_' and '-', matched on the whole string (the schema's pattern is the same).
NAME_PATTERN = r"[A-Za-z0-9_-]+"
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


@dataclass
class Subject:
    """What a check looks at: the configuration (with the schema's defaults) and, for a check ``over``
    "case", the case at ``index`` of ``config["cases"]``."""

    config: dict
    schema: dict
    case: dict | None = None
    index: int | None = None

    @property
    def where(self):
        return f"cases[{self.index}] ({self.case['name']})"

    @cached_property
    def setup(self):
        """The case's CaseSetup; a case whose set-up cannot be computed is refused here."""
        try:
            return case_setup(self.config, self.case)
        except (ValueError, ArithmeticError) as err:
            raise ConfigError(f"{self.where}: {err} (settings {self.case})") from None


@dataclass(frozen=True)
class Check:
    """One row of :data:`CHECKS`: ``test`` (Subject -> message or None), what it runs ``over`` ("raw":
    the configuration as given, before the schema, which may be malformed; "written": after the schema,
    before the family expansion; "study": the expanded configuration; "case": each case of it), and whether
    its message ``warns`` instead of refusing."""

    test: Callable[[Subject], str | None]
    over: str
    warns: bool = False


def cases_say_how_they_restitute(s):
    """Before the schema, whose oneOf would print the whole case: a case gives delta or A (viscoelastic), or
    restitution: constant with epsilon, and nothing of the other kind."""
    cases = s.config.get("cases")
    for i, case in enumerate(cases if isinstance(cases, list) else []):
        if not isinstance(case, dict):
            continue
        where = f"cases[{i}] ({case.get('name', '?')})"
        given = [key for key in ("delta", "A") if key in case]
        if case.get("restitution") == "constant":
            if given:
                key = given[0]
                return f"{where}: {key} = {case[key]!r}: a case of restitution: constant takes epsilon, not {key}"
        elif "epsilon" in case:
            return (
                f"{where}: epsilon = {case['epsilon']!r} without restitution: constant: a viscoelastic case's "
                "restitution follows from delta or A (give restitution: constant for a constant epsilon)"
            )
        elif len(given) == 2:
            return f"{where}: delta = {case['delta']!r} and A = {case['A']!r}: give delta or A, not both"
    return None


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


def min_steps_per_collision(config, case=None):
    """Smallest n_dt that passes LIGGGHTS's Rayleigh guard for this material, or the case's (fix
    check/timestep/gran)."""
    material = base_material(config, case)
    g_max = config["g_max_over_thermal_speed"] * config["initial_thermal_speed"]
    return hertz_contact_time(g_max, material) / (RAYLEIGH_FRACTION * rayleigh_time(material))


def cases_are_given(s):
    config = s.config
    if not isinstance(config.get("cases"), list) or not config["cases"]:
        return f"cases = {config.get('cases')!r}: must be a non-empty list of cases"


def integers_are_integers(s):
    config, schema = s.config, s.schema
    for path, value in _schema_integers(schema, config, ""):
        return f"{path} = {value!r}: must be an integer (write {int(value) if value == int(value) else 'one'})"


def families_are_the_pipelines(s):
    """``families`` is filled in by the pipeline from each case's ``family``; a user's own would make the
    fit pair unrelated cases.  A family the pipeline wrote names a base and members named and set up as
    the expansion makes them: each differs from the base in its one axis."""
    config = s.config
    cases = {c["name"]: c for c in config["cases"]}
    for base, members in config.get("families", {}).items():
        if base not in cases or not isinstance(members, list) or len(members) < 2 or members[:1] != [base]:
            return f"families = {config['families']!r}: set by the pipeline from 'family', not by a user"
        for name in members[1:]:
            member = cases.get(name)
            axes = [a.key for a in FAMILY_AXES if member and any(name == member_name(base, a.key, i) for i in range(6))]
            others = {k: v for k, v in (member or {}).items() if k not in ("name", *axes)}
            base_rest = {k: v for k, v in cases[base].items() if k not in ("name", *axes)}
            if not axes or others != base_rest:
                return f"families.{base} = {members!r}: set by the pipeline from 'family', not by a user"


#: Two settings closer than this (relative) are one point to a fit.
COINCIDENCE = 1e-10


def _coincide(a, b):
    return a is not None and b is not None and abs(a - b) <= COINCIDENCE * max(abs(a), abs(b))


def families_are_not_degenerate(s):
    config = s.config
    material_y = config["material"]["youngs_modulus"]
    for i, case in enumerate(config["cases"]):
        family = case.get("family")
        if not family:
            continue
        where = f"cases[{i}] ({case['name']}).family"
        if case.get("restitution") == "constant":
            return (
                f"{where}: a family of the constant-restitution control; families extrapolate the "
                "viscoelastic gas (run the control at each setting as its own case)"
            )
        own = {"youngs_modulus": case.get("youngs_modulus", material_y), "steps_per_collision": None}
        for key, values in family.items():
            base_value = case.get(key, own.get(key))
            if key == "steps_per_collision":
                base_value = case.get(key, config["steps_per_collision"])
            for j, value in enumerate(values):
                if _coincide(value, base_value):
                    return f"{where}.{key}[{j}] = {value!r}: equals the case's own; a member must differ"
                if any(_coincide(value, other) for other in values[:j]):
                    return (
                        f"{where}.{key}[{j}] = {value!r}: coincides with another member's; a fit needs distinct points"
                    )


def the_gas_cools(s):
    config = s.config
    for i, case in enumerate(config["cases"]):
        where = f"cases[{i}] ({case['name']})"
        for key, elastic in (("delta", 0), ("A", 0), ("epsilon", 1)):
            if key in case and case[key] == elastic:
                return (
                    f"{where}.{key} = {case[key]!r}: an elastic gas does not cool; the homogeneous cooling "
                    "state needs dissipation"
                )


def transport_is_resolved(s):
    """The transport study's runs hold 20 particles per cell at its smallest k lambda (the box is one
    wavelength, 2 pi / (k lambda) mean free paths), its first window fits in its runs, and it has a run."""
    config = s.config
    transport = config.get("transport")
    if not transport:
        return
    cells = round(2 * math.pi / min(transport["k_lambda"]) * transport["cells_per_mfp"])
    if transport["particles"] < 20 * cells:
        return (
            f"transport.particles = {transport['particles']!r}: k_lambda = {min(transport['k_lambda'])!r} with "
            f"cells_per_mfp = {transport['cells_per_mfp']!r} needs {cells} cells, at least {20 * cells} particles"
        )
    if transport["start"] + transport["window"] > transport["t_max"]:
        return (
            f"transport.start + transport.window = {transport['start'] + transport['window']!r} > transport.t_max "
            f"= {transport['t_max']!r}: no window of the runs to measure in"
        )
    for key, values in (
        ("transport.k_lambda", transport["k_lambda"]),
        ("transport.dem.k_lambda", (transport.get("dem") or {}).get("k_lambda", [])),
    ):
        for j, value in enumerate(values):
            if any(_coincide(value, other) for other in values[:j]):
                return f"{key}[{j}] = {value!r}: coincides with another k_lambda; the k -> 0 line needs distinct points"
    names = [g["name"] for g in transport["gases"]]
    if len(set(names)) < len(names):
        return f"transport.gases: names {names!r} must be unique"
    if "dem" in names:
        return "transport.gases: the name 'dem' is taken by the LIGGGHTS runs' folder results/transport/dem"
    if transport["modes"] == ["cooling"] and all(g["delta"] == 0 for g in transport["gases"]):
        return (
            f"transport.modes = ['cooling'] with only elastic transport.gases {names!r}: the cooling mode measures "
            "dissipative gases (delta > 0), so the study has nothing to run"
        )


def instability_boxes_are_well_defined(s):
    """Each instability box names one restitution law (delta, or restitution: constant with its epsilon) and
    has its own name."""
    study = s.config.get("instability")
    if not study:
        return
    names = [box["name"] for box in study["boxes"]]
    if len(set(names)) < len(names):
        return f"instability.boxes: names {names!r} must be unique"
    for i, box in enumerate(study["boxes"]):
        where = f"instability.boxes[{i}] ({box['name']})"
        if box.get("restitution") == "constant":
            if "epsilon" not in box or "delta" in box:
                return f"{where}: restitution: constant takes epsilon and no delta, got {box!r}"
        elif "delta" not in box or "epsilon" in box:
            return f"{where}: a viscoelastic box takes delta and no epsilon, got {box!r}"


def dem_shear_wave_fits(s):
    """The DEM shear wave (transport.dem) runs 3D gases of transport.gases in a box at least
    initial_state.MIN_CELLS diameters across, and its first window fits in its runs."""
    config = s.config
    dem = (config.get("transport") or {}).get("dem")
    if not dem:
        return
    transport = config["transport"]
    deltas = {g["name"]: g["delta"] for g in transport["gases"]}
    unknown = [name for name in dem["gases"] if name not in deltas]
    if unknown:
        return f"transport.dem.gases: {unknown!r} not among transport.gases {list(deltas)!r}"
    flat = [name for name in dem["gases"] if transport_gas_dimension(transport, name) != 3]
    if flat:
        return f"transport.dem.gases: {flat!r} are 2D gases; transport.dem runs in 3D only"
    if dem["start"] + dem["window"] > dem["t_max"]:
        return (
            f"transport.dem.start + transport.dem.window = {dem['start'] + dem['window']!r} > transport.dem.t_max "
            f"= {dem['t_max']!r}: no window of the runs to fit"
        )
    for k_lambda in dem["k_lambda"]:
        wave = shear_wave(dem_settings(config), "check", 0.0, k_lambda, dem["amplitude"])
        width = wave.lengths[1] / wave.case.material.diameter
        if width < 2 * MIN_CELLS:
            return (
                f"transport.dem.k_lambda = {k_lambda!r}: the box of transport.dem.particles = {dem['particles']!r} "
                f"is {wave.lengths[0] / wave.case.material.diameter:.0f} diameters long and only {width:.1f} "
                f"across; use more particles (at least {2 * MIN_CELLS} diameters across)"
            )


def names_are_safe_and_unique(s):
    config = s.config
    names = [c["name"] for c in config["cases"]]
    for i, name in enumerate(names):
        if not re.fullmatch(NAME_PATTERN, name):
            return f"cases[{i}].name = {name!r}: only letters, digits, '_' and '-'"
        if names.count(name) > 1:
            return f"cases: duplicate name {name!r}"


def cross_checks_name_cases(s):
    names = [c["name"] for c in s.config["cases"]]
    for i, name in enumerate(s.config["cross_check"] if s.config["cross_check"] != "auto" else []):
        if name not in names:
            return f"cross_check[{i}] = {name!r}: no case of that name (the cases: {', '.join(names)})"


def engine_options_are_its_own(s):
    """VTK dumps are LIGGGHTS's (dump custom/vtk; a cross-check's twin runs have none)."""
    lammps = [case["name"] for case in s.config["cases"] if case.get("engine", s.config["engine"]) == "lammps"]
    if s.config["vtk_every"] and lammps:
        return f"vtk_every = {s.config['vtk_every']!r}: the LAMMPS runs ({', '.join(lammps)}) have no VTK dumps"


def binary_speeds_are_ordered(s):
    config = s.config
    b = config["binary_collisions"]
    if not b["speed_min"] < b["speed_max"]:
        return f"binary_collisions: speed_min ({b['speed_min']}) must be below speed_max ({b['speed_max']})"


def comparison_windows_are_ordered(s):
    config = s.config
    cmp = config["comparison"]
    if not cmp["early_window"] <= cmp["late_window_start"]:
        return (
            f"comparison: early_window ({cmp['early_window']}) must not exceed "
            f"late_window_start ({cmp['late_window_start']})"
        )
    if cmp["early_window"] < config["sampling_interval"]:
        return (
            f"comparison.early_window = {cmp['early_window']!r} is shorter than one sampling_interval "
            f"({config['sampling_interval']!r}): the window would hold no sample after t = 0"
        )
    if cmp["cooling_window"] < config["sampling_interval"]:
        return (
            f"comparison.cooling_window = {cmp['cooling_window']!r} is shorter than one sampling_interval "
            f"({config['sampling_interval']!r}): a window of the cooling coefficient would hold no sample interval"
        )
    return None


def the_time_step_passes_the_rayleigh_guard(s):
    config = s.config
    n_min = min_steps_per_collision(config)
    if config["steps_per_collision"] < n_min:
        return (
            f"steps_per_collision = {config['steps_per_collision']!r}: this material needs at least "
            f"{math.ceil(n_min * 100) / 100:g} steps per collision at g_max, or LIGGGHTS stops on its "
            f"Rayleigh guard (dt <= {RAYLEIGH_FRACTION} t_Rayleigh)"
        )


def delta_from_A_is_accepted(s):
    config, case, where = s.config, s.case, s.where
    material = base_material(config, case)
    if "A" in case:
        value = delta_of(material.with_A(case["A"]), initial_temperature(config, material))
        if value > DELTA_MAX:
            return (
                f"{where}: A = {case['A']!r} s gives delta = {value:.3g} > {DELTA_MAX} (the largest "
                "delta the study accepts)"
            )


def case_time_step_passes_the_rayleigh_guard(s):
    config, case, where = s.config, s.case, s.where
    n_dt = steps_per_collision(config, case)
    if n_dt < min_steps_per_collision(config, case):
        field = next((k for k in ("steps_per_collision", "youngs_modulus") if k in case), None)
        setting = f"{field} = {case[field]!r}: " if field else ""
        return (
            f"{where}: {setting}steps_per_collision = {n_dt!r} is below the "
            f"{math.ceil(min_steps_per_collision(config, case) * 100) / 100:g} this case needs "
            "(LIGGGHTS's Rayleigh guard)"
        )


#: A run whose theory cools by less than this fraction of T0 compares nothing (a practically elastic gas).
MIN_COOLING = 1e-3


def the_gas_cools_measurably(s):
    case, setup = s.case, s.setup
    if setup.restitution.constant:
        T = constant_restitution_variants(setup.restitution.epsilon, [0.0, case["t_max"]], dim=setup.dimension)
        T_end, given = float(T["T_over_T0_haff"].iloc[-1]), f"epsilon = {case['epsilon']!r}"
    else:
        T = hcs_reduced(setup.delta, [0.0, case["t_max"]], "sonine_exact", dim=setup.dimension)
        T_end = float(T["T_over_T0"].iloc[-1])
        given = f"delta = {case['delta']!r}" if "delta" in case else f"A = {case['A']!r} (delta = {setup.delta:.3g})"
    if not 1 - T_end >= MIN_COOLING:
        return (
            f"{s.where}: {given}: the gas practically does not cool (T/T0 = {T_end:.6f} at t_max = "
            f"{case['t_max']!r}, less than {100 * MIN_COOLING:g} % below 1); give a larger dissipation or a longer run"
        )
    return None


def the_box_holds_enough_cells(s):
    case, setup, where = s.case, s.setup, s.where
    if setup.box < MIN_CELLS * setup.material.diameter:
        return (
            f"{where}: particles = {case['particles']} at packing_fraction = "
            f"{case['packing_fraction']} gives a box of {setup.box / setup.material.diameter:.2f} "
            f"diameters; at least {MIN_CELLS} are needed"
        )


def the_run_has_two_samples(s):
    config, case, where = s.config, s.case, s.where
    if case["t_max"] < 2 * config["sampling_interval"]:
        return (
            f"{where}: t_max = {case['t_max']} is shorter than two sampling intervals ({config['sampling_interval']})"
        )


def the_memory_fits_the_budget(s):
    config, case, setup, where = s.config, s.case, s.setup, s.where
    memory, _ = estimate_cost(config, setup, case)
    if memory > config["budget"]["memory_gb"] * 1e9:
        return (
            f"{where}: particles = {case['particles']} at packing_fraction = "
            f"{case['packing_fraction']} needs about {memory / 1e9:.1f} GB, more than "
            f"budget.memory_gb = {config['budget']['memory_gb']}"
        )


def liggghts_can_count_the_steps(s):
    case, setup, where = s.case, s.setup, s.where
    if setup.steps > MAX_STEPS:
        return f"{where}: t_max = {case['t_max']} needs {setup.steps} steps, more than LIGGGHTS can count ({MAX_STEPS})"


def the_outputs_are_bounded(s):
    config, setup, where = s.config, s.setup, s.where
    if setup.steps // setup.sample_every > MAX_SAMPLES:
        return (
            f"sampling_interval = {config['sampling_interval']!r}: {where} would write "
            f"{setup.steps // setup.sample_every} samples (at most {MAX_SAMPLES})"
        )
    if config["vtk_every"] and setup.steps // config["vtk_every"] > MAX_VTK_DUMPS:
        return (
            f"vtk_every = {config['vtk_every']}: {where} would write "
            f"{setup.steps // config['vtk_every']} VTK files per run (at most {MAX_VTK_DUMPS})"
        )


def samples_hold_whole_steps(s):
    """The sampling interval is a whole number of time steps at t = 0; refuse one rounded by more than 5 %."""
    config = s.config
    for i, case in enumerate(config["cases"]):
        setup = case_setup(config, case)
        wanted = config["sampling_interval"] * setup.tauc0
        if abs(setup.sample_time / wanted - 1) > 0.05:
            return (
                f"sampling_interval = {config['sampling_interval']!r}: cases[{i}] ({case['name']}) samples every "
                f"{setup.sample_every} time step(s) of {setup.dt:.3g} s, {setup.sample_time / wanted:.3g} times "
                "the interval asked for; choose a longer interval"
            )


def one_seed(s):
    case, where = s.case, s.where
    return f"{where}: one seed gives no error bars" if len(case["seeds"]) < 2 else None


def restitution_beyond_the_papers_range(s):
    setup, where = s.setup, s.where
    eps0 = setup.initial_restitution
    if not setup.restitution.constant and eps0 < EPSILON_WARNING:
        return (
            f"{where}: delta = {setup.delta:.3g} gives an initial restitution coefficient "
            f"{eps0:.3f} < {EPSILON_WARNING} at the thermal speed, beyond the paper's range of validity"
        )
    return None


def expansion_not_converged(s):
    setup, where = s.setup, s.where
    expansion = float(mu2_expansion_ratio(delta_prime_reduced(setup.delta)))
    if expansion > EXPANSION_WARNING:
        return (
            f"{where}: delta = {setup.delta:.3g}: the O(delta'^2) term of mu2 is {100 * expansion:.0f}% "
            f"of its O(delta') term (> {100 * EXPANSION_WARNING:.0f}%): the paper's expansion in "
            "delta' is not converged (see the attribution table)"
        )
    return None


def box_near_the_critical_size(s):
    setup, where = s.setup, s.where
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


def long_collisions(s):
    setup, where = s.setup, s.where
    ratio = setup.collision_to_free_time
    if ratio > COLLISION_TIME_WARNING:
        return (
            f"{where}: a collision lasts {100 * ratio:.1f}% of the mean free time; the theory "
            "assumes instantaneous collisions (stiffer material or lower packing fraction)"
        )
    return None


def the_budget_holds_the_study(s):
    config = s.config
    total_seconds = sum(estimate_cost(config, case_setup(config, case), case)[1] for case in config["cases"])
    budget = config["budget"]
    if total_seconds > budget["core_hours"] * 3600:
        return (
            f"the study needs about {total_seconds / 3600:.2g} core-hours, more than budget.core_hours = "
            f"{budget['core_hours']} (assuming LIGGGHTS at {PARTICLE_STEPS_PER_CORE_SECOND:.2g} particle-steps "
            f"and the DSMC at {DSMC_COLLISIONS_PER_CORE_SECOND:.2g} collisions per core-second, as measured "
            "on a loaded 2-core machine: scale by your machine's speed)"
        )
    return None


#: Every check, in the order it runs within its ``over``.
CHECKS = (
    Check(cases_say_how_they_restitute, "raw"),
    Check(cases_are_given, "written"),
    Check(integers_are_integers, "written"),
    Check(families_are_the_pipelines, "written"),
    Check(families_are_not_degenerate, "written"),
    Check(the_gas_cools, "written"),
    Check(transport_is_resolved, "written"),
    Check(dem_shear_wave_fits, "written"),
    Check(instability_boxes_are_well_defined, "written"),
    Check(names_are_safe_and_unique, "study"),
    Check(cross_checks_name_cases, "study"),
    Check(engine_options_are_its_own, "study"),
    Check(binary_speeds_are_ordered, "study"),
    Check(comparison_windows_are_ordered, "study"),
    Check(the_time_step_passes_the_rayleigh_guard, "study"),
    Check(delta_from_A_is_accepted, "case"),
    Check(case_time_step_passes_the_rayleigh_guard, "case"),
    Check(the_gas_cools_measurably, "case"),
    Check(the_box_holds_enough_cells, "case"),
    Check(the_run_has_two_samples, "case"),
    Check(the_memory_fits_the_budget, "case"),
    Check(liggghts_can_count_the_steps, "case"),
    Check(the_outputs_are_bounded, "case"),
    Check(samples_hold_whole_steps, "case"),
    Check(one_seed, "case", warns=True),
    Check(restitution_beyond_the_papers_range, "case", warns=True),
    Check(expansion_not_converged, "case", warns=True),
    Check(box_near_the_critical_size, "case", warns=True),
    Check(long_collisions, "case", warns=True),
    Check(the_budget_holds_the_study, "study", warns=True),
)
