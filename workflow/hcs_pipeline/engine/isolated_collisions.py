"""Isolated collisions through a case's own engine input (in.hcs), to predict the gas's uncounted loss.

The uncounted-loss share of part (iv) is the energy the DEM's gas loses beyond what its counted collisions,
rebuilt from the contact dumps, remove (analysis.molecular_chaos).  Two spheres that collide alone show where
it comes from: the engine's integration of a contact loses more than the exact force law does, first order in
the time step, and the rebuild (the law integrated from the first and last sightings to the surface) does
not see that excess.  :func:`collide_pairs` runs many such pairs at once, far apart in one box, at the time
step the case's run has at a given temperature, and returns each pair's loss in the engine (its kinetic
energy before minus after, from the last step's velocities) and as rebuilt from its sightings.
analysis.molecular_chaos.predicted_uncounted_loss averages the difference over molecular chaos.

The pairs have normal speeds over the range molecular chaos's losses come from (:data:`SPEEDS`), each with
tangential speeds at quantiles of chaos's (the contacts are frictionless, so an oblique pair's normal turns
during the contact), and for each of those onsets spread evenly over one dump stride (:data:`PHASES`), so every
phase of the onset against the time step and against the dump comes in, as in a gas; the onsets grow with
the pair's number, which is how each rebuilt collision is matched to its pair.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd
import scipy

from theory import hertz_contact_time, thermal_speed

from ..rundata.rebuilt_collisions import ContactForce, collisions, contact_stride, read_dump, step_lengths, step_times
from .engines import EngineError, engine_named
from .hcs_run import run_variables
from .initial_state import state_sums, write_data_file
from .liggghts_contact import liggghts_density
from .process import run_engine

__all__ = [
    "TEMPERATURE_NODES",
    "temperature_nodes",
    "isolated_collisions",
    "SPEEDS",
    "TANGENTIAL_QUANTILES",
    "PHASES",
    "PAIR_COLUMNS",
    "tangential_speeds",
    "node_time_step",
    "pair_grid",
    "collide_pairs",
]

#: Normal impact speeds of the pairs in v_T at the node's temperature: the loss-weighted collisions of a gas
#: lie between them (99.6 % of the weight g^3.2 exp(-g^2/2) of molecular chaos is inside).
SPEEDS = tuple(0.25 * 2 ** (k / 2) for k in range(9))
#: Tangential speeds per normal speed, as quantiles of molecular chaos's (independent of the normal one in a
#: Maxwell gas; each relative velocity component has variance v_T^2): the medians of three equally likely bins.
TANGENTIAL_QUANTILES = (1 / 6, 1 / 2, 5 / 6)
#: Pairs per normal and tangential speed, their onsets spread evenly over one dump stride.
PHASES = 24
#: Columns of one node's table: per pair, the temperature of the node, the normal and tangential speeds in
#: v_T(T) and the phase (0 .. PHASES - 1), the time step, and the two losses [J].
PAIR_COLUMNS = ("T_over_T0", "speed", "tangential", "phase", "dt", "engine_loss", "rebuilt_loss")
_LEAD_STEPS = 5  # flight before the first onset
_CELL = 3.0  # diameters between neighbouring pairs: none reaches another within the run
_STEPS_PER_CONTACT_MARGIN = 2.0  # run length beyond the last onset, in the slowest pair's contact durations


def tangential_speeds(dim):
    """The tangential speeds (in v_T) of :data:`TANGENTIAL_QUANTILES`: the relative velocity's tangential part
    has dim - 1 Gaussian components, so its size is Rayleigh-distributed in 3D and half-normal in 2D."""
    p = np.asarray(TANGENTIAL_QUANTILES)
    return np.sqrt(-2 * np.log1p(-p)) if dim == 3 else np.sqrt(2) * scipy.special.erfinv(p)


def node_time_step(setup, T_over_T0):
    """The time step of the case's run when its gas is at ``T_over_T0``: the adaptive step (in.hcs) scales as
    (v_max / v_max(0))^(-1/5) and, as the gas cools self-similarly, the fastest speed as sqrt(T); the fixed
    step stays.  Either way a pair's steps per contact are the gas's at that temperature."""
    return setup.dt * T_over_T0 ** (-0.1) if setup.adaptive else setup.dt


def pair_grid(speeds, tangential):
    """Normal and tangential speed of each pair, in the order of their onsets: (speed, tangential, phase)."""
    g, t, _ = np.meshgrid(speeds, tangential, np.arange(PHASES), indexing="ij")
    return g.ravel(), t.ravel()


def _layout(setup, g, v_t, dt, stride):
    """Positions and velocities (N, dim) of the pairs of normal and tangential speeds ``g``, ``v_t`` [m/s] (pair
    k the spheres 2k + 1, 2k + 2), each touching head-on along x at step _LEAD_STEPS + k stride / PHASES; the box's edge
    and the run's steps."""
    sigma = setup.material.diameter
    onset = _LEAD_STEPS + np.arange(g.size) * stride / PHASES  # in steps, growing with k
    side = math.ceil(math.sqrt(g.size))
    box = side * _CELL * sigma
    k = np.arange(g.size)
    centre = np.column_stack([(k % side + 0.5) * _CELL * sigma, (k // side + 0.5) * _CELL * sigma])
    relative = np.column_stack([-g, v_t])  # of the second sphere against the first, in the x-y plane
    apart = np.column_stack([np.full(g.size, sigma), np.zeros(g.size)]) - relative * (onset * dt)[:, None]
    if setup.dimension == 3:
        centre, relative, apart = (
            np.column_stack([a, np.full(g.size, z)]) for a, z in ((centre, box / 2), (relative, 0), (apart, 0))
        )
    positions = np.stack([centre - apart / 2, centre + apart / 2], axis=1).reshape(-1, setup.dimension)
    velocities = np.stack([-relative / 2, relative / 2], axis=1).reshape(-1, setup.dimension)
    contact_steps = hertz_contact_time(g.min(), setup.material) / dt
    steps = math.ceil(onset[-1] + _STEPS_PER_CONTACT_MARGIN * contact_steps + 2 * stride)
    travel = np.hypot(g, v_t).max() * dt * steps
    if travel > (_CELL - 1.5) * sigma:
        raise ValueError(f"pairs travel {travel / sigma:.2g} diameters in {steps} steps: they would meet others")
    return positions, velocities, box, steps


def collide_pairs(script, setup, T_over_T0, work, speeds=SPEEDS, tangential=None):
    """Run :data:`PHASES` pairs at each normal speed of ``speeds`` and tangential speed of ``tangential`` (both
    in v_T at ``T_over_T0``; default :func:`tangential_speeds`), frictionless as the gas's contacts are, through
    the engine input ``script`` (the case's in.hcs, contact dumps on) at the case's time step at that
    temperature, in the folder ``work``; one row per pair (:data:`PAIR_COLUMNS`).  Raises EngineError when a
    pair is still in contact at the end, or its collision is not rebuilt once and alone."""
    work = Path(work)
    dt = node_time_step(setup, T_over_T0)
    stride = contact_stride(setup)
    v_T = float(thermal_speed(T_over_T0 * setup.T0, setup.material.mass))
    tangential = tangential_speeds(setup.dimension) if tangential is None else tangential
    speed, tangential = pair_grid(speeds, tangential)
    g = speed * v_T
    positions, velocities, box, steps = _layout(setup, g, tangential * v_T, dt, stride)
    pairs = dataclasses.replace(
        setup, particles=len(positions), box=box, dt=dt, sample_every=steps, steps=steps, adaptive=False
    )
    work.mkdir(parents=True, exist_ok=True)
    density = liggghts_density(setup.material, setup.dimension)
    write_data_file(work / "initial.data", positions, velocities, box, setup.material.diameter, density)
    initial = {"seed": 0, "particles": pairs.particles, "box": box, **state_sums(positions, velocities, box)}
    engine = engine_named(setup.engine)
    variables = {**run_variables(pairs, initial), "first": 1, "last": 1, "resume": 0, "final_velocities": 1}
    run_engine(script, variables, work, engine=engine)
    moments = pd.read_csv(work / "moments.txt", sep=" ")
    if moments["n_contact"].iloc[-1] != 0:
        raise EngineError(f"{int(moments['n_contact'].iloc[-1])} spheres still in contact after {steps} steps")
    force = ContactForce.of(pairs)
    seen = engine.read_contacts(work, pairs, force, step_lengths(moments))
    table = collisions(seen, step_times(moments), force, setup.material, stride)
    matched = len(table) == g.size and np.allclose(table["impact_speed"], g, rtol=0.01)  # the rebuild errs by ~1e-4
    if not matched or table["multiple"].any():
        raise EngineError(f"{len(table)} collisions rebuilt from {g.size} isolated pairs, not one per pair in order")
    final = read_dump(work / "final_velocities.txt", 4)[1]  # id, vx, vy, vz
    v_after = final[np.argsort(final[:, 0]), 1 : 1 + setup.dimension]
    kinetic = 0.5 * setup.material.mass * (np.sum(velocities**2, axis=1) - np.sum(v_after**2, axis=1))
    return pd.DataFrame(
        {
            "T_over_T0": T_over_T0,
            "speed": speed,
            "tangential": tangential,
            "phase": np.tile(np.arange(PHASES), g.size // PHASES),
            "dt": dt,
            "engine_loss": kinetic.reshape(-1, 2).sum(axis=1),
            "rebuilt_loss": table["energy_lost"].to_numpy(),
        }
    )


#: Temperatures per case at which the pairs collide: log-spaced from T0 to the lowest of its run.
TEMPERATURE_NODES = 3


def temperature_nodes(reference):
    """:data:`TEMPERATURE_NODES` temperatures (in T0) spanning ``reference``'s run (the large-N DSMC of the case,
    whose T the DEM's follows to a few per cent): from its lowest T to T0."""
    return np.geomspace(reference["T_over_T0"].min(), 1.0, TEMPERATURE_NODES)


def isolated_collisions(script, setup, reference, scratch):
    """:func:`collide_pairs` at each of :func:`temperature_nodes`, in sub-folders of ``scratch``: one table."""
    nodes = temperature_nodes(reference)
    return pd.concat(
        [collide_pairs(script, setup, T, Path(scratch) / f"node{k}") for k, T in enumerate(nodes)], ignore_index=True
    )
