"""Checks of the configuration that JSON Schema cannot express, and the set-up each case derives from it.

The Snakefile first validates config/config.yaml against workflow/schemas/config.schema.yaml
(types, ranges, defaults), then calls :func:`check_config` for the rules that span several fields.
Both stop the workflow before any job starts, with a message naming the key and the value.
"""
import math
from dataclasses import dataclass

import numpy as np

from theory import (Material, collision_time, contact_value, dissipation_for_delta, delta,
                    epsilon_exact, hertz_collision_time, temperature_from_thermal_speed)
from theory.moments import mu2_expansion_ratio
from .contact import time_step
from .initial_state import box_length
from .moments import read_ensemble

__all__ = ["ConfigError", "check_config", "CaseSetup", "case_setup", "base_material",
           "binary_material", "binary_speeds", "case_ensemble", "EPSILON_WARNING", "EXPANSION_WARNING"]

#: Below this initial restitution at the thermal speed the paper's expansion is not trusted.
EPSILON_WARNING = 0.6
#: Above this size of the O(delta'^2) term of mu2 relative to its O(delta') term (at delta'(0)), the
#: paper's truncated expansion is not converged: the dropped O(delta'^3) term is then ~ its square,
#: several per cent of mu2 (theory.moments.mu2_expansion_ratio; 0.15 at delta = 0.1, 0.31 at 0.2).
EXPANSION_WARNING = 0.25
_MIN_CELLS = 3  # the periodic box must hold at least 3 diameters (neighbour cells)


class ConfigError(ValueError):
    """A configuration value that would give a meaningless or impossible run."""


def base_material(config):
    m = config["material"]
    return Material(m["youngs_modulus"], m["poisson_ratio"], m["density"], m["diameter"])


def _T0(config, material):
    return temperature_from_thermal_speed(config["initial_thermal_speed"], material.mass)


@dataclass(frozen=True)
class CaseSetup:
    """Everything a homogeneous-cooling case needs, derived from the configuration."""

    name: str
    material: Material      # including A
    T0: float               # [J]
    delta: float            # dissipative parameter of the paper
    n: float                # number density [m^-3]
    packing_fraction: float
    g2: float               # Carnahan-Starling contact value
    tauc0: float            # initial mean collision time [s]
    dt: float               # [s]
    steps: int
    sample_every: int       # steps
    box: float              # edge of the periodic cube [m]
    particles: int
    a2_initial: float

    @property
    def collision_to_free_time(self):
        """Duration of a collision at the thermal speed over tau_c(0) (the theory wants << 1)."""
        v_T = (2 * self.T0 / self.material.mass) ** 0.5
        return hertz_collision_time(v_T, self.material) / self.tauc0

    @property
    def initial_restitution(self):
        """Exact restitution coefficient at the thermal speed v_T(0)."""
        return float(epsilon_exact((2 * self.T0 / self.material.mass) ** 0.5, self.material))


def case_setup(config, case):
    material = base_material(config)
    T0 = _T0(config, material)
    if "delta" in case:
        A = dissipation_for_delta(case["delta"], material, T0)
    else:
        A = case["A"]
    material = material.with_A(A)
    phi = case["packing_fraction"]
    n = phi / (math.pi * material.diameter ** 3 / 6)
    g2 = float(contact_value(n, material.diameter))
    tauc0 = float(collision_time(n, material.diameter, material.mass, T0, g2))
    g_max = config["g_max_over_thermal_speed"] * config["initial_thermal_speed"]
    dt = time_step(material, g_max, config["steps_per_collision"])
    sample_every = max(1, round(config["sampling_interval"] * tauc0 / dt))
    steps = sample_every * max(1, round(case["t_max"] * tauc0 / (sample_every * dt)))
    return CaseSetup(case["name"], material, T0, delta(material, T0), n, phi, g2, tauc0, dt, steps,
                     sample_every, box_length(case["particles"], material.diameter, phi),
                     case["particles"], case.get("a2_initial", 0.0))


def case_ensemble(path, config, case):
    """ensemble.csv of ``case`` (a config entry or a case_settings dict), verified (moments.read_ensemble)."""
    return read_ensemble(path, case_setup(config, case), len(case["seeds"]))


def binary_material(config):
    """Material of the binary-collision sweep: A such that delta = binary_collisions.delta at T0."""
    material = base_material(config)
    return material.with_A(dissipation_for_delta(config["binary_collisions"]["delta"], material,
                                                 _T0(config, material)))


def binary_speeds(config):
    b, v_T = config["binary_collisions"], config["initial_thermal_speed"]
    return np.geomspace(b["speed_min"] * v_T, b["speed_max"] * v_T, b["speeds"])


def check_config(config):
    """Raise ConfigError for inconsistent settings; return warnings (strings) for doubtful ones."""
    names = [c["name"] for c in config["cases"]]
    for name in names:
        if names.count(name) > 1:
            raise ConfigError(f"cases: duplicate name {name!r}")
    b = config["binary_collisions"]
    if not b["speed_min"] < b["speed_max"]:
        raise ConfigError(f"binary_collisions: speed_min ({b['speed_min']}) must be below speed_max "
                          f"({b['speed_max']})")
    cmp = config["comparison"]
    if not cmp["early_window"] <= cmp["late_window_start"]:
        raise ConfigError(f"comparison: early_window ({cmp['early_window']}) must not exceed "
                          f"late_window_start ({cmp['late_window_start']})")
    warnings = []
    for i, case in enumerate(config["cases"]):
        where = f"cases[{i}] ({case['name']})"
        setup = case_setup(config, case)
        if setup.box < _MIN_CELLS * setup.material.diameter:
            raise ConfigError(f"{where}: particles = {case['particles']} at packing_fraction = "
                              f"{case['packing_fraction']} gives a box of {setup.box / setup.material.diameter:.2f} "
                              f"diameters; at least {_MIN_CELLS} are needed")
        if case["t_max"] < 2 * config["sampling_interval"]:
            raise ConfigError(f"{where}: t_max = {case['t_max']} is shorter than two sampling intervals "
                              f"({config['sampling_interval']})")
        if len(case["seeds"]) < 2:
            warnings.append(f"{where}: one seed gives no error bars")
        eps0 = setup.initial_restitution
        if eps0 < EPSILON_WARNING:
            warnings.append(f"{where}: delta = {setup.delta:.3g} gives an initial restitution coefficient "
                            f"{eps0:.3f} < {EPSILON_WARNING} at the thermal speed, beyond the paper's range "
                            "of validity")
        expansion = float(mu2_expansion_ratio(setup.delta * 2 ** 0.1))
        if expansion > EXPANSION_WARNING:
            warnings.append(f"{where}: delta = {setup.delta:.3g}: the O(delta'^2) term of mu2 is {100 * expansion:.0f}% "
                            f"of its O(delta') term (> {100 * EXPANSION_WARNING:.0f}%): the paper's expansion in "
                            "delta' is not converged (see the attribution table)")
        ratio = setup.collision_to_free_time
        if ratio > 0.02:
            warnings.append(f"{where}: a collision lasts {100 * ratio:.1f}% of the mean free time; the theory "
                            "assumes instantaneous collisions (stiffer material or lower packing fraction)")
    return warnings
