"""The DEM shear wave's set-up: the transport study's (``transport.dem``: the gas in an elongated periodic box
one wavelength long) and the instability study's (``instability``: a cube just above the critical size, the
wave its longest shear mode)."""

import math
from dataclasses import dataclass

import numpy as np

from theory.collision import delta_prime
from theory.dsmc_space import mean_free_path
from theory.hydrodynamics import CoolingGas, box_edge, critical_size
from theory.transport import cooling_equivalent_restitution, enskog_viscosity_factor

from .settings import CASE_KEYS, CaseSetup, case_setup


@dataclass(frozen=True)
class ShearWave:
    """One run set of the DEM shear wave: the gas (a :class:`CaseSetup` of the elongated box), k lambda, U."""

    case: CaseSetup
    k_lambda: float
    amplitude: float  # U [v_T(0)]
    lengths: tuple  # the box's edges (x, y, z) [m]

    @property
    def k(self):
        return 2 * math.pi / self.lengths[0]

    @property
    def thermal_speed(self):
        return math.sqrt(2 * self.case.T0 / self.case.material.mass)

    def restitution(self, T_over_T0):
        """The cooling-equivalent constant restitution at each T (theory.transport)."""
        dp = delta_prime(self.case.material, np.atleast_1d(np.asarray(T_over_T0, dtype=float)) * self.case.T0)
        return np.atleast_1d(cooling_equivalent_restitution(dp))

    def enskog_factor(self, T_over_T0):
        """Enskog's factor E(phi, alpha) at each T, alpha the cooling-equivalent restitution there."""
        return enskog_viscosity_factor(self.case.packing_fraction, self.case.g2, self.restitution(T_over_T0))


def dem_settings(config):
    """What a DEM shear-wave run depends on: the main configuration's material and contact keys
    (config.CASE_KEYS) and ``transport.dem``; a rule's params."""
    return {**{key: config[key] for key in CASE_KEYS}, "dem": config["transport"]["dem"]}


def shear_wave(settings, gas, delta, k_lambda, amplitude):
    """The :class:`ShearWave` of gas ``gas`` (its delta at T0; 0: elastic Hertz spheres, A = 0)."""
    dem = settings["dem"]
    case = {
        "name": gas,
        "packing_fraction": dem["packing_fraction"],
        "particles": dem["particles"],
        "t_max": dem["t_max"],
        **({"delta": delta} if delta > 0 else {"A": 0.0}),
    }
    setup = case_setup({**settings, "adaptive_time_step": False}, case)  # the gas only cools: dt stays safe
    v_T = math.sqrt(2 * setup.T0 / setup.material.mass)
    length = 2 * math.pi * mean_free_path(3) * v_T * setup.tauc0 / k_lambda
    volume = setup.particles * math.pi * setup.material.diameter**3 / 6 / setup.packing_fraction
    width = math.sqrt(volume / length)
    return ShearWave(setup, float(k_lambda), float(amplitude), (length, width, width))


def instability_settings(config, name):
    """What a run of instability box ``name`` depends on: the main configuration's material and contact keys
    (config.CASE_KEYS), the study's packing fraction and amplitude, and the box; a rule's params (so that
    adding a box or seeds reruns nothing)."""
    study = config["instability"]
    box = _box(study, name)
    amplitude = box.get("amplitude", study["amplitude"])
    own = {"packing_fraction": study["packing_fraction"], "amplitude": amplitude, "boxes": [box]}
    return {**{key: config[key] for key in CASE_KEYS}, "instability": own}


def _box(study, name):
    return next(b for b in study["boxes"] if b["name"] == name)


def box_law(box):
    """The restitution of an instability box as CoolingGas takes it: {"delta": ...} or {"epsilon": ...}."""
    return {"epsilon": box["epsilon"]} if box.get("restitution") == "constant" else {"delta": box["delta"]}


def box_gas(box, packing_fraction, coefficients="table_I", g2=None):
    """The theory.hydrodynamics gas of an instability box."""
    return CoolingGas(3, packing_fraction, coefficients=coefficients, g2=g2, **box_law(box))


def instability_wave(settings, name):
    """The :class:`ShearWave` of instability box ``name``: the cube of N spheres whose edge is closest to
    ``size`` L_c(0) (Table I's, or a constant epsilon's first-Sonine one), the wave its longest shear mode."""
    study = settings["instability"]
    box = _box(study, name)
    phi = study["packing_fraction"]
    particles = round((box["size"] * critical_size(box_gas(box, phi)) / box_edge(1, phi)) ** 3)
    law = {key: box[key] for key in ("delta", "restitution", "epsilon") if key in box}  # as a case takes it
    case = {"name": name, "packing_fraction": phi, "particles": particles, "t_max": box["t_max"], **law}
    setup = case_setup({**settings, "adaptive_time_step": False}, case)  # the gas only cools: dt stays safe
    v_T = math.sqrt(2 * setup.T0 / setup.material.mass)
    k_lambda = 2 * math.pi * mean_free_path(3) * v_T * setup.tauc0 / setup.box
    return ShearWave(setup, float(k_lambda), float(study["amplitude"]), (setup.box,) * 3)
