"""Binary collisions in a DEM engine: set-up, restitution from the final state, and the sweep table."""

import math
from pathlib import Path

import numpy as np
import pandas as pd

from theory import Material, collision_duration_exact, epsilon_exact, epsilon_series

from ..config.contact import time_step
from ..config.restitution import Restitution
from ..rundata.tables import read_table
from .engines import LIGGGHTS, EngineError
from .liggghts_contact import contact_variables, liggghts_density
from .process import loop_timing, run_engine

__all__ = [
    "binary_variables",
    "restitution_from_final_state",
    "run_binary",
    "sweep",
    "timestep_summary",
    "constant_restitution_sweep",
    "realised_epsilon",
    "engine_pairs",
    "RESTITUTION_TOLERANCE",
    "CONTACT_PHASES",
]

#: LIGGGHTS's restitution must match the exact force law to this relative error over the speed range.
RESTITUTION_TOLERANCE = 1e-3

_GAP_STEPS = 5  # steps of free flight before contact
#: Where in a time step the control's sweep starts its contacts: k/8 of a step after a step's start.  The
#: integration's error of one contact depends on that phase (at 50 steps per collision, epsilon = 0.9: +6e-4
#: starting on a step, -8e-4 at 3/4 of one), and a gas's contacts begin at every phase; over these 8 the mean
#: is 3e-5 from the force law's exact epsilon.
CONTACT_PHASES = tuple(k / 8 for k in range(8))
_AFTER_CONTACT = 2.0  # run this many collision durations past first contact


def binary_variables(material: Material, g, offset=0.0, steps_per_collision=50, dim=3, epsilon=None, phase=0.0):
    """-var values of in.binary for normal impact speed g [m/s] at lateral offset (fraction of the diameter).

    ``dim`` = 2: the same spheres confined to a plane (quasi-2D, as in the paper's Section VI);
    ``epsilon``: the constant-restitution contact instead of the viscoelastic one; ``phase``: the contact
    begins this fraction of a time step after a step's start (see :data:`CONTACT_PHASES`).
    """
    if not 0.0 <= offset < 0.9:
        raise ValueError(f"offset must lie in [0, 0.9), got {offset!r}")
    if not 0.0 <= phase < 1.0:
        raise ValueError(f"phase must lie in [0, 1), got {phase!r}")
    dt = time_step(material, g, steps_per_collision)
    speed = g / math.sqrt(1 - offset**2)
    gap = (_GAP_STEPS + phase) * speed * dt
    steps = _GAP_STEPS + math.ceil(_AFTER_CONTACT * collision_duration_exact(g, material) / dt) + 10
    return {
        **contact_variables(material, dim, Restitution(epsilon)),
        "diameter": material.diameter,
        "density": liggghts_density(material, dim),
        "speed": speed,
        "offset": float(offset),
        "gap": gap,
        "dt": dt,
        "steps": steps,
    }


def restitution_from_final_state(values, diameter, g):
    """Normal restitution from the final positions and velocities of the two spheres.

    The spheres fly freely after they separate, so the contact normal at separation is found by
    tracing them back to distance = diameter.  Raises EngineError if they have not separated.
    """
    r1, r2, v1, v2 = (np.asarray(values[i : i + 3], dtype=float) for i in (0, 3, 6, 9))
    r, v = r2 - r1, v2 - v1
    distance = np.linalg.norm(r)
    if not (distance > diameter and r @ v > 0):
        raise EngineError(
            f"the pair did not separate within the run (distance {distance:.6g} m, "
            f"diameter {diameter:.6g} m, r.v = {r @ v:.3g})"
        )
    a, b, c = v @ v, 2 * r @ v, r @ r - diameter**2
    tau = (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)  # latest time at contact distance (<= 0)
    normal = (r + v * tau) / diameter
    return float(v @ normal) / g


def run_binary(
    script, material, g, workdir, offset=0.0, steps_per_collision=50, dim=3, epsilon=None, engine=LIGGGHTS, phase=0.0
):
    """Run one collision with ``engine``'s input ``script`` (in.binary); returns (epsilon, its wall time [s])."""
    variables = {
        **binary_variables(material, g, offset, steps_per_collision, dim, epsilon, phase),
        "mass": material.mass,
    }
    workdir = Path(workdir)
    (workdir / "binary_result.txt").unlink(missing_ok=True)
    text = run_engine(script, variables, workdir, engine=engine)
    values = (workdir / "binary_result.txt").read_text().split()
    if len(values) != 12:
        raise EngineError(f"binary_result.txt has {len(values)} values, expected 12")
    return restitution_from_final_state(values, material.diameter, g), loop_timing(text)[0]


def sweep(script, material, speeds, workdir, steps_per_collision=50, dim=3):
    """Restitution over impact speeds: columns g, eps_liggghts, eps_exact, eps_series, rel_err, wall_s."""
    rows = []
    for i, g in enumerate(speeds):
        folder = Path(workdir) / f"g{i:02d}"
        eps, wall = run_binary(script, material, float(g), folder, 0.0, steps_per_collision, dim)
        rows.append({"g": float(g), "eps_liggghts": eps, "wall_s": wall})
    df = pd.DataFrame(rows)
    df["eps_exact"] = epsilon_exact(df["g"].to_numpy(), material)
    df["eps_series"] = epsilon_series(df["g"].to_numpy(), material)
    df["rel_err"] = df["eps_liggghts"] / df["eps_exact"] - 1
    return df[["g", "eps_liggghts", "eps_exact", "eps_series", "rel_err", "wall_s"]]


def timestep_summary(sweeps):
    """Per dimension and n_dt: the largest |rel_err| over the speeds, the LIGGGHTS wall time, the runs."""
    study = pd.concat(sweeps)
    return (
        study.assign(abs_rel_err=study["rel_err"].abs())
        .groupby(["dimension", "steps_per_collision"], as_index=False)
        .agg(max_abs_rel_err=("abs_rel_err", "max"), liggghts_wall_s=("wall_s", "sum"), runs=("g", "size"))
    )


def constant_restitution_sweep(script, material, epsilon, speeds, workdir, steps_per_collision=50, engine=LIGGGHTS):
    """The control contact over impact speeds: g, eps_<engine>, eps_requested, spread, wall_s.

    Each speed's eps_<engine> is the mean over contacts that begin at the :data:`CONTACT_PHASES` of a time
    step, as a gas's do (a contact that begins on a step, as in.binary's otherwise does, is 6e-4 off at 50 steps
    per collision); wall_s is their sum.  ``spread`` is eps(g) / mean - 1: the contact must give one restitution
    coefficient at every speed, to :data:`RESTITUTION_TOLERANCE`.  The mean is the value the engine realises;
    the theory of the control case uses it.  Raises EngineError when the spread exceeds the tolerance.
    """
    column = f"eps_{engine.name}"
    rows = []
    for i, g in enumerate(speeds):
        folder = Path(workdir) / f"g{i:02d}"
        runs = [
            run_binary(
                script, material, float(g), folder / f"p{k}", 0.0, steps_per_collision, 3, epsilon, engine, phase
            )
            for k, phase in enumerate(CONTACT_PHASES)
        ]
        eps, wall = float(np.mean([r[0] for r in runs])), float(np.sum([r[1] for r in runs]))
        rows.append({"g": float(g), column: eps, "eps_requested": float(epsilon), "wall_s": wall})
    df = pd.DataFrame(rows)
    df["spread"] = df[column] / df[column].mean() - 1
    worst = float(df["spread"].abs().max())
    if worst > RESTITUTION_TOLERANCE:
        raise EngineError(
            f"the constant-restitution contact (epsilon = {epsilon}) varies by {worst:.2e} over the "
            f"impact speeds in {engine.title}, more than {RESTITUTION_TOLERANCE}"
        )
    return df[["g", column, "eps_requested", "spread", "wall_s"]]


def realised_epsilon(sweep):
    """The restitution coefficient the control contact realises: the mean of its sweep (a table, or the path of
    one, read verified), in whichever engine it ran."""
    sweep = sweep if isinstance(sweep, pd.DataFrame) else read_table(sweep)
    (column,) = [c for c in sweep.columns if c.startswith("eps_") and c != "eps_requested"]
    return float(sweep[column].mean())


def engine_pairs(scripts, material, speeds, workdir, steps_per_collision=50, epsilon=None):
    """The same binary collisions in every engine of ``scripts`` ({engine: its in.binary}): g, offset,
    eps_<engine> each, and the largest difference between them, ``spread``.  Head-on and oblique
    (offset 0.5), the viscoelastic contact or, with ``epsilon``, the control's."""
    rows = []
    for i, (g, offset) in enumerate((g, offset) for g in speeds for offset in (0.0, 0.5)):
        row = {"g": float(g), "offset": offset}
        for engine, script in scripts.items():
            folder = Path(workdir) / engine.name / f"c{i:02d}"
            row[f"eps_{engine.name}"] = run_binary(
                script, material, float(g), folder, offset, steps_per_collision, 3, epsilon, engine
            )[0]
        rows.append(row)
    df = pd.DataFrame(rows)
    eps = df[[f"eps_{engine.name}" for engine in scripts]]
    return df.assign(spread=eps.max(axis=1) - eps.min(axis=1))
