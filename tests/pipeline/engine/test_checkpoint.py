"""Checkpoints: a cooling run killed with SIGKILL continues from its last intact checkpoint and gives
the moments.txt of an uninterrupted run, byte for byte (same segments, same ranks)."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from hcs_pipeline.analysis.timeseries import timeseries
from hcs_pipeline.config.cost_model import PARTICLE_STEPS_PER_CORE_SECOND
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.checkpoint import KEEP, CheckpointFolder
from hcs_pipeline.engine.hcs_run import run_hcs, segment_samples
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.engine.interrupts import _stat, descendants
from hcs_pipeline.rundata.moments import MOMENT_COLUMNS, MomentError, read_moments

from factories import valid_config
from paths import IN_HCS, ROOT

HEADER = " ".join(MOMENT_COLUMNS)
SEGMENTS = 8


def _folder(path, key="k"):
    return CheckpointFolder(path, key, HEADER)


def _commit(folder, sample, payload=b"state"):
    restart = folder.folder / "segment.restart"
    restart.write_bytes(payload * 100)
    folder.commit(sample, restart, f"{sample} 0 0 0 1 1 1 0\n", f"log {sample}\n")


@pytest.mark.fault("interruptions")
def test_commit_and_resume_keep_the_last_checkpoints(tmp_path, logged):
    folder = _folder(tmp_path / "ck")
    with folder.owned():
        assert folder.resume() is None
        for sample in (10, 20, 30):
            _commit(folder, sample)
        assert sorted(p.name for p in folder.folder.glob("restart.*")) == ["restart.20", "restart.30"][-KEEP:]
        # a segment killed after appending its rows: the bytes beyond the manifest are cut off
        with open(folder.moments, "a") as fh:
            fh.write("40 0 0 0 1 1 1 0\n")
    logged.clear()
    again = _folder(tmp_path / "ck")
    with again.owned():
        c = again.resume()
    assert c.sample == 30 and "resuming after sample 30" in logged()
    assert again.moments.read_text().splitlines() == [
        HEADER,
        "10 0 0 0 1 1 1 0",
        "20 0 0 0 1 1 1 0",
        "30 0 0 0 1 1 1 0",
    ]


@pytest.mark.fault("interruptions")
@pytest.mark.parametrize(
    "damage, message",
    [
        (lambda p: os.truncate(p, 17), "has 17 bytes, 500 were written"),
        (lambda p: p.write_bytes(b"x" * 500), "does not match its SHA-256"),
        (lambda p: p.unlink(), "is missing"),
    ],
)
def test_a_damaged_checkpoint_falls_back_to_the_one_before(tmp_path, damage, message, logged):
    folder = _folder(tmp_path / "ck")
    with folder.owned():
        folder.resume()
        _commit(folder, 10)
        _commit(folder, 20)
    damage(tmp_path / "ck/restart.20")
    logged.clear()
    again = _folder(tmp_path / "ck")
    with again.owned():
        assert again.resume().sample == 10
    assert f"checkpoint at sample 20 skipped: {tmp_path / 'ck/restart.20'} {message}" in logged()
    assert again.moments.read_text().splitlines()[-1] == "10 0 0 0 1 1 1 0"
    # both damaged: back to t = 0, with an empty moments file
    damage(tmp_path / "ck/restart.10") if (tmp_path / "ck/restart.10").exists() else None
    with _folder(tmp_path / "ck").owned() as third:
        assert third.resume() is None
    assert third.moments.read_text() == HEADER + "\n" and not list(third.folder.glob("restart.*"))


@pytest.mark.fault("interruptions")
def test_changed_rows_under_a_checkpoint_make_it_fall_back(tmp_path, logged):
    # a value changed in place (the same length) in the verified rows, as an edit or a bit flip would
    folder = _folder(tmp_path / "ck")
    with folder.owned():
        folder.resume()
        _commit(folder, 10)
        _commit(folder, 20)
    text = folder.moments.read_text()
    folder.moments.write_text(text.replace("20 0 0 0 1 1 1 0", "20 0 0 0 1 2 1 0"))
    logged.clear()
    with _folder(tmp_path / "ck").owned() as again:
        assert again.resume().sample == 10
    skipped = "checkpoint at sample 20 skipped: the rows, logs, contacts or pairs written up to sample 20 do not match"
    assert skipped in logged()
    assert again.moments.read_text().splitlines()[-1] == "10 0 0 0 1 1 1 0"


@pytest.mark.fault("interruptions")
def test_a_manifest_without_the_hashes_starts_from_zero(tmp_path, logged):
    # a manifest of an earlier version, without appended_sha256, cannot vouch for its rows
    with _folder(tmp_path / "ck").owned() as folder:
        folder.resume()
        _commit(folder, 10)
    manifest = json.loads((folder.folder / "manifest.json").read_text())
    del manifest["checkpoints"][0]["appended_sha256"]
    (folder.folder / "manifest.json").write_text(json.dumps(manifest))
    logged.clear()
    with _folder(tmp_path / "ck").owned() as again:
        assert again.resume() is None
    assert "lacks a checkpoint's fields" in logged()


@pytest.mark.fault("interruptions")
def test_checkpoints_of_other_settings_are_discarded(tmp_path, logged):
    with _folder(tmp_path / "ck", key="old").owned() as folder:
        folder.resume()
        _commit(folder, 10)
    logged.clear()
    with _folder(tmp_path / "ck", key="new").owned() as folder:
        assert folder.resume() is None
    assert "made with other settings; discarded" in logged()


@pytest.mark.fault("interruptions")
def test_an_orphaned_owner_is_stopped_before_the_folder_is_taken(tmp_path, logged):
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import io, sys, time; sys.path[:0] = sys.argv[2:]\n"
            "from hcs_pipeline.engine.checkpoint import CheckpointFolder\n"
            "with CheckpointFolder(sys.argv[1], 'k', 'h').owned():\n"
            "    print('owned', flush=True); time.sleep(600)",
            str(tmp_path / "ck"),
            str(ROOT),
            str(ROOT / "workflow"),
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    assert holder.stdout.readline().strip() == "owned"
    logged.clear()
    with _folder(tmp_path / "ck").owned():
        assert holder.wait(timeout=1) == -signal.SIGTERM
    assert f"a previous run (PID {holder.pid}) still holds" in logged()


def _minutes_for(setup, segments, tasks):
    """checkpoint_minutes that cut the run into ``segments`` segments."""
    per = setup.samples // segments
    minutes = per * setup.sample_every * setup.particles / (60 * PARTICLE_STEPS_PER_CORE_SECOND * tasks)
    assert -(-setup.samples // segment_samples(setup, minutes, tasks)) == segments
    return minutes


_DRIVER = """
import json, sys
sys.path[:0] = [sys.argv[1], sys.argv[1] + '/workflow']
import dataclasses
from pathlib import Path
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.hcs_run import run_hcs
setup = case_setup(*json.loads(sys.argv[3]))
tmp = Path(sys.argv[2])
initial = json.loads((tmp / 'initial.json').read_text())
run_hcs(sys.argv[4], setup, tmp / 'initial.data', initial, tmp / 'run/moments.txt', tmp / 'run/log.liggghts',
        mpi='mpirun', tasks=int(sys.argv[5]), checkpoint_minutes=float(sys.argv[6]))
"""


def _checkpoints(tmp_path):
    try:
        return json.loads((tmp_path / "run/checkpoint/manifest.json").read_text())["checkpoints"]
    except (OSError, ValueError):
        return []


def _running(pid):
    return _stat(pid) is not None  # neither gone nor a zombie


def _liggghts_pids(pid):
    found = []
    for child in descendants(pid):
        try:
            if b"liggghts" in open(f"/proc/{child}/cmdline", "rb").read():
                found.append(child)
        except OSError:
            pass
    return found


@pytest.mark.fault("interruptions")
@pytest.mark.liggghts
@pytest.mark.parametrize("tasks, victim, corrupt", [(1, "liggghts", False), (2, "job", False), (1, "job", True)])
def test_a_run_killed_with_sigkill_resumes_and_matches_an_uninterrupted_run(tmp_path, tasks, victim, corrupt, logged):
    # victim: LIGGGHTS alone, or the job script (as on node loss; its LIGGGHTS must die with it);
    # corrupt: the newest restart file is then truncated, so the run resumes from the one before
    config = valid_config()
    case = {**config["cases"][0], "particles": 500, "t_max": 8}
    setup = case_setup(config, case)
    minutes = _minutes_for(setup, SEGMENTS, tasks)
    make_initial_state(setup, 3, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())

    def uninterrupted(name):
        run_hcs(IN_HCS, setup, tmp_path / "initial.data", initial, tmp_path / f"{name}/moments.txt",
                tmp_path / f"{name}/log.liggghts", mpi="mpirun", tasks=tasks, checkpoint_minutes=minutes)  # fmt: skip
        return (tmp_path / f"{name}/moments.txt").read_bytes()

    reference = uninterrupted("reference")
    assert not (tmp_path / "reference/checkpoint").exists()  # removed once the run finished

    job = subprocess.Popen(
        [
            sys.executable,
            "-c",
            _DRIVER,
            str(ROOT),
            str(tmp_path),
            json.dumps([config, case]),
            str(IN_HCS),
            str(tasks),
            repr(minutes),
        ],  # fmt: skip
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while True:  # mid-run: in the third segment or later
        assert job.poll() is None and time.monotonic() < deadline, job.stderr.read() if job.poll() else "timeout"
        liggghts = _liggghts_pids(job.pid)
        if len(_checkpoints(tmp_path)) >= 2 and liggghts:
            try:
                os.kill(liggghts[0] if victim == "liggghts" else job.pid, signal.SIGKILL)
                break
            except ProcessLookupError:  # that segment had just finished
                pass
        time.sleep(0.02)
    job.wait(timeout=30)
    deadline = time.monotonic() + 10
    while any(_running(p) for p in liggghts) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_running(p) for p in liggghts)  # no orphan LIGGGHTS (or mpirun) left running
    if victim == "liggghts":
        assert "killed by signal SIGKILL (9)" in job.stderr.read()
    checkpoints = _checkpoints(tmp_path)
    killed_at = checkpoints[-1]["sample"]
    assert 0 < killed_at < setup.samples and not (tmp_path / "run/moments.txt").exists()
    if corrupt:
        os.truncate(tmp_path / "run/checkpoint" / checkpoints[-1]["restart"], 1000)
        killed_at = checkpoints[-2]["sample"]

    logged.clear()
    run = (tmp_path / "run/moments.txt", tmp_path / "run/log.liggghts")
    stats = run_hcs(IN_HCS, setup, tmp_path / "initial.data", initial, *run, "mpirun", tasks,
                    checkpoint_minutes=minutes)  # fmt: skip
    assert stats["resumed_at_sample"] == killed_at and f"resuming after sample {killed_at}" in logged()
    assert ("has 1000 bytes" in logged()) == corrupt
    resumed = (tmp_path / "run/moments.txt").read_bytes()
    assert resumed == reference  # bit-identical: the same segments from the same restart files
    moments = read_moments(tmp_path / "run/moments.txt", setup, initial)  # one time axis, no gap, no duplicate
    assert stats["steps"] == moments["step"].iloc[-1]  # the log of the kept segments, the killed one dropped
    T = timeseries(moments, initial, setup)["T_over_T0"].to_numpy()
    assert (abs(T[1:] / T[:-1] - 1) < 0.05).all()  # continuous across the resume point
    assert not (tmp_path / "run/checkpoint").exists()


@pytest.mark.fault("interruptions")
@pytest.mark.liggghts
def test_a_finished_run_that_fails_its_check_loses_its_checkpoints(tmp_path, monkeypatch, logged):
    # kept, a finished run's checkpoint that fails the final check would be resumed into the same failure
    # on every attempt ("resuming after sample 12", then the error): it is removed, with a message
    import hcs_pipeline.engine.hcs_run as cooling

    config = valid_config()
    case = {**config["cases"][0], "particles": 200, "t_max": 3}
    setup = case_setup(config, case)
    make_initial_state(setup, 3, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    outputs = (tmp_path / "run/moments.txt", tmp_path / "run/log.liggghts")
    run = (IN_HCS, setup, tmp_path / "initial.data", initial, *outputs)

    def failing(*args):
        raise MomentError("moments.txt, line 5: a check: failed")

    monkeypatch.setattr(cooling, "read_moments", failing)
    removed = r"line 5: a check: failed\n\(the finished run in .* checkpoints are removed"
    with pytest.raises(RuntimeError, match=removed):
        run_hcs(*run, checkpoint_minutes=1e-3)
    assert not (tmp_path / "run/checkpoint").exists() and not (tmp_path / "run/moments.txt").exists()
    monkeypatch.undo()
    logged.clear()
    stats = run_hcs(*run, checkpoint_minutes=1e-3)
    assert stats["resumed_at_sample"] == 0 and "resuming" not in logged()
    assert len(read_moments(tmp_path / "run/moments.txt", setup, initial)) == setup.samples


@pytest.mark.fault("interruptions")
@pytest.mark.liggghts
@pytest.mark.parametrize("tasks", [1, 2])
def test_one_sample_segments_resume_through_samples_without_contacts(tmp_path, tasks):
    # the tester's crash: checkpoint_minutes = 1e-9 (segments of one sample) made LIGGGHTS segfault in
    # FixAveHisto::end_of_step on a resumed segment whose sample ends with no contact; with the histogram
    # made at each sample's last step it does not happen (also not at N = 2000 over 60 tau_c(0), 240
    # segments), and this keeps the trigger: every sample a resumed segment, several without contacts
    config = valid_config()
    setup = case_setup(config, {**config["cases"][0], "particles": 200, "t_max": 3})
    make_initial_state(setup, 3, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    outputs = (tmp_path / "run/moments.txt", tmp_path / "run/log.liggghts")
    data = tmp_path / "initial.data"
    stats = run_hcs(IN_HCS, setup, data, initial, *outputs, "mpirun", tasks, checkpoint_minutes=1e-9)
    assert stats["segments"] == setup.samples
    moments = read_moments(tmp_path / "run/moments.txt", setup, initial)
    assert (moments["contact_pairs"].iloc[1:] == 0).sum() >= 2, moments["contact_pairs"].tolist()
