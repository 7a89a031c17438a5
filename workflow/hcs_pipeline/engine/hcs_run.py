"""Homogeneous-cooling runs: the initial state and one run of the case's engine, with all-or-nothing outputs."""

import io
import os
import shutil
import time
from contextlib import contextmanager
from pathlib import Path

import pandas as pd

from ..config.contact import head_on_overlap
from ..config.cost_model import liggghts_seconds
from ..config.settings import CaseSetup
from ..rundata.moments import MOMENT_COLUMNS, read_moments, read_segment
from ..rundata.pair_distances import PAIR_COLUMNS, snapshot_rows
from ..rundata.provenance import fingerprint
from ..rundata.rebuilt_collisions import (
    ContactForce,
    collisions,
    contact_stride,
    read_sightings,
    sighting_records,
    step_lengths,
    step_times,
    write_collisions,
)
from .checkpoint import CheckpointFolder
from .engines import EngineError, engine_named
from .initial_state import check_initial_state
from .liggghts_contact import contact_variables
from .process import loop_timing, run_engine
from .progress import PROGRESS_INTERVAL, Progress

__all__ = ["run_hcs", "run_variables", "segment_samples"]

#: in.hcs histograms the overlaps of a sample up to the head-on overlap at this multiple of the fastest
#: speed at the sample's start, v_max.  An impact in the sample is at most 2 v_max, or (1 + sqrt 2) v_max
#: after a collision sped one particle up (to at most sqrt 2 v_max); 4 v_max needs several such speed-ups.
OVERLAP_RANGE_SPEEDS = 4.0


class Phases:
    """Wall seconds per phase of a run (run.json's ``phase_s``): where a job's time goes besides the engine's
    loop (the engine process as a whole, reading its contact dump, checkpointing, rebuilding the collisions)."""

    def __init__(self):
        self.seconds = {}

    @contextmanager
    def __call__(self, name):
        start = time.perf_counter()
        try:
            yield
        finally:
            self.seconds[name] = self.seconds.get(name, 0.0) + time.perf_counter() - start


def segment_samples(setup: CaseSetup, minutes, tasks=1):
    """Samples per run segment (one checkpoint each): about ``minutes`` of run time predicted at the
    fixed step (an upper bound with the adaptive one).  Predicted, not measured, so that a resumed run
    repeats the segments of an uninterrupted one exactly."""
    samples = minutes * 60 / liggghts_seconds(setup, tasks) * setup.samples
    return max(1, min(setup.samples, round(samples)))


def run_variables(setup: CaseSetup, initial, vtk_every=0):
    """The -var values of in.hcs for a run of ``setup`` from the state ``initial`` (initial.json) sums,
    but for the segment's own (first, last, resume); in the case's engine (a LIGGGHTS-only option such
    as VTK dumps is refused for another)."""
    engine = engine_named(setup.engine)
    if vtk_every and "vtk" not in engine.options:
        raise EngineError(f"vtk_every = {vtk_every!r}: {engine.title} runs have no VTK dumps (set vtk_every: 0)")
    return {
        **engine.run_variables(setup),
        **contact_variables(setup.material, setup.dimension, setup.restitution),
        "dt": setup.dt,
        "sample_every": setup.sample_every,
        "adaptive": int(setup.adaptive),
        "speed_max0": initial["speed_max"],
        "overlap_max0": head_on_overlap(setup.material, OVERLAP_RANGE_SPEEDS * initial["speed_max"]),
        "skin": 0.1 * setup.material.diameter,
        "vtk_every": int(vtk_every),
        "contact_stride": contact_stride(setup),
    }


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
    progress_interval=PROGRESS_INTERVAL,
    checkpoint_minutes=5.0,
    collisions_path=None,
    pairs_path=None,
):
    """Run the case's engine's input ``script`` (in.hcs) in segments of :func:`segment_samples`, each ending with a
    checkpoint (:mod:`checkpoint`), continuing from the last intact checkpoint of a killed run.

    moments.txt and the log are moved into place only when the run finished and its moments.txt
    passes :func:`read_moments` (``initial``: the t = 0 sums), with the run's collisions
    (collisions.py) at ``collisions_path`` and the pairs near contact of every sample's last step
    (pair_distances.py) at ``pairs_path`` (defaults: collisions.csv.gz and pair_distances.csv beside
    moments.txt); then the checkpoints are removed.
    A resumed run gives the same moments.txt, byte for byte, as an uninterrupted one on as many ranks.
    """
    moments_path, log_path = Path(moments_path), Path(log_path)
    check_initial_state(data_path, initial, setup.dimension)
    collisions_path = Path(collisions_path) if collisions_path else moments_path.parent / "collisions.csv.gz"
    pairs_path = Path(pairs_path) if pairs_path else moments_path.parent / "pair_distances.csv"
    variables = {**run_variables(setup, initial, vtk_every), "snapshots": 1}
    engine = engine_named(setup.engine)
    per_segment = segment_samples(setup, checkpoint_minutes, tasks)
    script = Path(script)
    inputs = [script.parent / name for name in engine.input_files[script.name]]
    key = fingerprint(*inputs, Path(data_path), variables, setup.samples, per_segment, tasks)
    folder = CheckpointFolder(moments_path.parent / "checkpoint", key, " ".join(MOMENT_COLUMNS))
    progress = Progress(setup, progress_interval)
    force = ContactForce.of(setup)
    phases = Phases()
    for stale in moments_path.parent.glob("run_*"):  # scratch folders of killed runs of earlier versions
        shutil.rmtree(stale, ignore_errors=True)
    with folder.owned():
        resumed = folder.resume()
        done = resumed.sample if resumed else 0
        latest = resumed  # the checkpoint to continue from: the very file the folder verified
        while done < setup.samples:
            n = min(per_segment, setup.samples - done)
            work = folder.folder / "segment"
            shutil.rmtree(work, ignore_errors=True)
            work.mkdir()
            if done:
                shutil.copy(folder.folder / latest.restart, work / "state.restart")
            else:
                shutil.copy(data_path, work / "initial.data")
            segment = {**variables, "first": done + 1, "last": done + n, "resume": int(done > 0)}
            with phases("engine_process"):
                run_engine(script, segment, work, mpi, tasks, progress, engine)
            with phases("contact_dump"):
                rows = read_segment(work / "moments.txt", done + 1, n)
                steps = pd.read_csv(io.StringIO(rows), sep=" ", header=None, names=list(MOMENT_COLUMNS))
                seen = engine.read_contacts(work, setup, force, step_lengths(steps))
                records = sighting_records(seen)
            with phases("pair_distances"):
                geometry = (setup.particles, setup.box, setup.material.diameter, setup.dimension)
                pairs = snapshot_rows(work, done + 1, done + n, *geometry)
            if vtk_every and (work / "post").exists():
                (folder.folder / "vtk").mkdir(exist_ok=True)
                for dump in (work / "post").iterdir():
                    os.replace(dump, folder.folder / "vtk" / dump.name)
            log_text = (work / engine.log).read_text()
            with phases("checkpoint"):
                latest = folder.commit(done + n, work / "state.restart", rows, log_text, records, pairs)
            done += n
        try:
            wall, steps, atoms, procs = loop_timing(folder.log_file.read_text())
            if atoms != setup.particles:
                raise RuntimeError(f"{engine.title} ran with {atoms} atoms, expected {setup.particles}")
            with phases("collisions"):
                moments = read_moments(folder.moments, setup, initial)
                sightings = read_sightings(folder.sightings)
                table = collisions(sightings, step_times(moments), force, setup.material, variables["contact_stride"])
        except (RuntimeError, ValueError) as err:
            # kept, it would be resumed into the same failure on every attempt
            folder.remove()
            raise RuntimeError(
                f"{err}\n(the finished run in {folder.folder} fails this check: its checkpoints are removed, "
                "so the next attempt runs it again from t = 0)"
            ) from err
        moments_path.parent.mkdir(parents=True, exist_ok=True)
        with phases("collisions"):
            write_collisions(table, collisions_path)
        pairs_path.write_text(" ".join(PAIR_COLUMNS) + "\n" + folder.pairs.read_text())
        if vtk_every and (folder.folder / "vtk").exists():
            shutil.rmtree(moments_path.parent / "vtk", ignore_errors=True)
            shutil.move(folder.folder / "vtk", moments_path.parent / "vtk")
        shutil.move(folder.log_file, log_path)
        shutil.move(folder.moments, moments_path)
        folder.remove()
    return {
        "wall_s": wall,
        "steps": steps,
        "atoms": atoms,
        "procs": procs,
        "steps_fixed_dt": setup.steps,
        "segments": -(-setup.samples // per_segment),
        "resumed_at_sample": resumed.sample if resumed else 0,
        "particle_steps_per_s": atoms * steps / wall if wall > 0 else float("nan"),
        "engine": engine.name,
        "phase_s": phases.seconds,  # of this attempt (a resumed run's earlier segments are not in it)
    }
