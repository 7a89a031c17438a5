"""Homogeneous-cooling runs: the initial state and one LIGGGHTS run, with all-or-nothing outputs."""

import json
import shutil
import tempfile
from pathlib import Path

import numpy as np

from .config import CaseSetup
from .contact import contact_variables, liggghts_density
from .initial_state import a2_standard_error, random_positions, sample_sonine, velocities, write_data_file
from .liggghts import loop_timing, run_liggghts
from .moments import MOMENT_COLUMNS, read_moments
from .progress import PROGRESS_INTERVAL, Progress

__all__ = ["make_initial_state", "run_hcs", "velocity_sums"]


def velocity_sums(v):
    """The sums in.hcs reduces inside LIGGGHTS (columns 2-7 of :data:`MOMENT_COLUMNS`), for velocities (N, d)."""
    v = np.pad(v, ((0, 0), (0, 3 - v.shape[1])))
    v2 = np.sum(v * v, axis=1)
    sums = [*v.sum(axis=0), v2.sum(), (v2**2).sum(), (v2**3).sum()]
    return {name: float(value) for name, value in zip(MOMENT_COLUMNS[1:7], sums, strict=True)}


def make_initial_state(setup: CaseSetup, seed, data_path, summary_path):
    """Write the LIGGGHTS data file and a JSON summary (seed, sums, sample a2 and its error)."""
    rng = np.random.default_rng(seed)
    dim = setup.dimension
    pos, L = random_positions(setup.particles, setup.material.diameter, setup.packing_fraction, rng, dim=dim)
    vel = velocities(setup.particles, setup.material.mass, setup.T0, rng, setup.a2_initial, dim)
    write_data_file(data_path, pos, vel, L, setup.material.diameter, liggghts_density(setup.material, dim))
    summary = {
        "seed": int(seed),
        "particles": setup.particles,
        "box": L,
        **velocity_sums(vel),
        "a2": sample_sonine(vel, 2, dim),
        "a2_err": a2_standard_error(vel, dim),
        "a3": sample_sonine(vel, 3, dim),
    }
    Path(summary_path).write_text(json.dumps(summary, indent=2))


def run_hcs(
    script,
    setup: CaseSetup,
    data_path,
    initial,
    moments_path,
    log_path,
    mpi=None,
    tasks=1,
    vtk_every=0,
    log=None,
    progress_interval=PROGRESS_INTERVAL,
):
    """Run the input ``script`` (in.hcs) in a scratch folder; move moments.txt and the log into place only
    when the run finished and its moments.txt passes :func:`read_moments` (``initial``: the t = 0 sums)."""
    moments_path, log_path = Path(moments_path), Path(log_path)
    moments_path.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix="run_", dir=moments_path.parent))
    try:
        shutil.copy(data_path, scratch / "initial.data")
        variables = {
            **contact_variables(setup.material, setup.dimension, setup.epsilon),
            "dt": setup.dt,
            "steps": setup.steps,
            "sample_every": setup.sample_every,
            "skin": 0.1 * setup.material.diameter,
            "vtk_every": int(vtk_every),
        }
        progress = Progress(setup, log, progress_interval) if log is not None else None
        text = run_liggghts(script, variables, scratch, mpi=mpi, tasks=tasks, log=log, on_line=progress)
        wall, steps, atoms, procs = loop_timing(text)
        if atoms != setup.particles:
            raise RuntimeError(f"LIGGGHTS ran with {atoms} atoms, expected {setup.particles}")
        read_moments(scratch / "moments.txt", setup, initial)
        shutil.move(scratch / "log.liggghts", log_path)
        shutil.move(scratch / "moments.txt", moments_path)
        if vtk_every and (scratch / "post").exists():
            shutil.rmtree(moments_path.parent / "vtk", ignore_errors=True)
            shutil.move(scratch / "post", moments_path.parent / "vtk")
        return {
            "wall_s": wall,
            "steps": steps,
            "atoms": atoms,
            "procs": procs,
            "particle_steps_per_s": atoms * steps / wall if wall > 0 else float("nan"),
        }
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
