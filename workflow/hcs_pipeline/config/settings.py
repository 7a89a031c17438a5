"""The set-up each case derives from the configuration (validated first by ``validation.validate_config``)."""

import math
from dataclasses import dataclass

import numpy as np

from theory import (
    Material,
    contact_value,
    delta,
    dissipation_for_delta,
    epsilon_exact,
    hertz_contact_time,
    mean_free_time,
    temperature_from_thermal_speed,
)

from .box import box_length
from .contact import time_step
from .restitution import VISCOELASTIC, Restitution

__all__ = [
    "ConfigError",
    "CaseSetup",
    "case_setup",
    "base_material",
    "binary_material",
    "binary_speeds",
    "initial_temperature",
    "CASE_KEYS",
    "case_settings",
    "steps_per_collision",
    "run_settings",
    "setup_of",
    "case_input",
    "RUN_KEYS",
    "engine_of",
    "in_engine",
]

#: The global settings a case depends on: :func:`case_setup` reads these (and the case) and nothing else.
CASE_KEYS = (
    "material",
    "initial_thermal_speed",
    "g_max_over_thermal_speed",
    "steps_per_collision",
    "sampling_interval",
)
#: The settings only the LIGGGHTS runs and their verification depend on as well (run_settings).
RUN_KEYS = ("adaptive_time_step",)


class ConfigError(ValueError):
    """A configuration value that would give a meaningless or impossible run."""


def steps_per_collision(config, case):
    """n_dt of ``case``: its own (a member of a family) or the configured one."""
    return case.get("steps_per_collision", config["steps_per_collision"])


def base_material(config, case=None):
    """The configured material; with ``case``, its own Young's modulus (a member of a family) if it has one."""
    m = config["material"]
    Y = (case or {}).get("youngs_modulus", m["youngs_modulus"])
    return Material(Y, m["poisson_ratio"], m["density"], m["diameter"])


def initial_temperature(config, material):
    """T0 = m v_T(0)^2 / 2 [J]."""
    return temperature_from_thermal_speed(config["initial_thermal_speed"], material.mass)


@dataclass(frozen=True)
class CaseSetup:
    """Everything a homogeneous-cooling case needs, derived from the configuration."""

    name: str
    material: Material  # including A
    T0: float  # [J]
    delta: float  # dissipative parameter of the paper
    n: float  # number density [m^-3], or [m^-2] in 2D
    packing_fraction: float
    g2: float  # contact value: Carnahan-Starling (3D), Henderson (2D)
    tauc0: float  # initial mean collision time [s]
    dt: float  # time step at t = 0 [s]
    steps: int  # steps of the run at dt; the adaptive step takes fewer once the gas has cooled
    sample_every: int  # steps per sample at dt
    box: float  # edge of the periodic cube (square in 2D) [m]
    particles: int
    a2_initial: float
    dimension: int = 3  # 2: spheres confined to a plane (quasi-2D)
    restitution: Restitution = VISCOELASTIC  # or the control's constant epsilon
    adaptive: bool | None = None  # dt follows the cooling (in.hcs); False: dt throughout; None: not given
    steps_per_collision: float = 50.0  # n_dt: dt = t_col(g_max) / n_dt
    engine: str = "liggghts"  # the DEM engine of its runs (engine.engines)

    @property
    def samples(self):
        return self.steps // self.sample_every

    @property
    def sample_time(self):
        """Simulated time between two samples [s]: the run's exact time grid."""
        return self.sample_every * self.dt

    @property
    def collision_to_free_time(self):
        """Duration of a collision at the thermal speed over tau_c(0) (the theory wants << 1)."""
        v_T = (2 * self.T0 / self.material.mass) ** 0.5
        return hertz_contact_time(v_T, self.material) / self.tauc0

    @property
    def initial_restitution(self):
        """Restitution coefficient at the thermal speed v_T(0) (exact law, or the constant one)."""
        if self.restitution.constant:
            return self.restitution.epsilon
        return float(epsilon_exact((2 * self.T0 / self.material.mass) ** 0.5, self.material))


def case_setup(config, case):
    material = base_material(config, case)
    T0 = initial_temperature(config, material)
    if "delta" in case:
        A = dissipation_for_delta(case["delta"], material, T0)
    else:
        A = case.get("A", 0.0)  # a constant-restitution case has no viscoelastic damping
    material = material.with_A(A)
    phi, dim = case["packing_fraction"], case.get("dimension", 3)
    n = phi / (math.pi * material.diameter**3 / 6 if dim == 3 else math.pi * material.diameter**2 / 4)
    g2 = float(contact_value(n, material.diameter, dim))
    tauc0 = float(mean_free_time(n, material.diameter, material.mass, T0, g2, dim))
    g_max = config["g_max_over_thermal_speed"] * config["initial_thermal_speed"]
    dt = time_step(material, g_max, steps_per_collision(config, case))
    sample_every = max(1, round(config["sampling_interval"] * tauc0 / dt))
    steps = sample_every * max(1, round(case["t_max"] * tauc0 / (sample_every * dt)))
    return CaseSetup(
        case["name"],
        material,
        T0,
        delta(material, T0),
        n,
        phi,
        g2,
        tauc0,
        dt,
        steps,
        sample_every,
        box_length(case["particles"], material.diameter, phi, dim),
        case["particles"],
        case.get("a2_initial", 0.0),
        dim,
        Restitution.of_case(case),
        config.get("adaptive_time_step"),  # only in the configs of rules that run LIGGGHTS (run_settings)
        steps_per_collision(config, case),
        engine_of(case),
    )


def case_settings(config, case):
    """What one case depends on: :data:`CASE_KEYS` and the case itself (a rule's params, so that changing
    any of it reruns the case; :func:`case_setup` accepts it in place of the whole config)."""
    return {**{key: config[key] for key in CASE_KEYS}, "case": case}


def setup_of(settings):
    """The :class:`CaseSetup` of a rule's settings (:func:`case_settings` or :func:`run_settings`)."""
    return case_setup(settings, settings["case"])


def case_input(inputs, kind, name):
    """The input ``kind`` of case (or family) ``name`` of a rule over several cases (common.smk's
    ``by_case``: the input named "<kind>/<name>")."""
    return inputs[f"{kind}/{name}"]


def run_settings(config, case):
    """What one LIGGGHTS run of ``case`` depends on: :func:`case_settings` and :data:`RUN_KEYS`."""
    return {**case_settings(config, case), **{key: config[key] for key in RUN_KEYS}}


def engine_of(case):
    """The engine of a validated case (validation writes ``engine`` into a case only when it is not LIGGGHTS)."""
    return case.get("engine", "liggghts")


def in_engine(case, engine):
    """``case`` run in ``engine`` instead (a cross-check's twin), written as validation writes it."""
    twin = {key: value for key, value in case.items() if key != "engine"}
    return twin if engine == "liggghts" else {**twin, "engine": engine}


def transport_gas_dimension(transport, name):
    """The dimension of the transport study's gas ``name``: its own ``dimension``, else the study's."""
    gas = next(g for g in transport["gases"] if g["name"] == name)
    return gas.get("dimension", transport["dimension"])


def binary_material(config):
    """Material of the binary-collision sweep: A such that delta = binary_collisions.delta at T0."""
    material = base_material(config)
    return material.with_A(
        dissipation_for_delta(config["binary_collisions"]["delta"], material, initial_temperature(config, material))
    )


def binary_speeds(config):
    b, v_T = config["binary_collisions"], config["initial_thermal_speed"]
    return np.geomspace(b["speed_min"] * v_T, b["speed_max"] * v_T, b["speeds"])
