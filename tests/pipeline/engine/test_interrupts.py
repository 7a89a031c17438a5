"""Interrupting Snakemake: LIGGGHTS stops promptly, the checkpoint is kept, and the rerun resumes from it."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
import yaml
from test_checkpoint import _liggghts_pids, _running

from paths import ROOT
from tiny_run import TINY_COOLING

TARGET = "results/hcs/tiny/seed1/moments.txt"
CHECKPOINTS = "results/hcs/tiny/seed1/checkpoint/manifest.json"
# about 7 s of LIGGGHTS in segments of about 1 s
LONG = {
    **TINY_COOLING,
    "cases": [{**TINY_COOLING["cases"][0], "particles": 1000, "t_max": 40}],
    "checkpoint_minutes": 0.02,
}


def _snakemake(workdir, *args, **popen):
    (workdir / "config.yaml").write_text(yaml.safe_dump(LONG))
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(workdir)]
    cmd += ["--configfile", str(workdir / "config.yaml"), "--cores", "2", *args]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **popen)


def _interrupt_after_a_checkpoint(workdir, sig):
    """Start Snakemake on the run, send ``sig`` to its own PID once LIGGGHTS has made a checkpoint;
    return (the LIGGGHTS PIDs of that moment, seconds until Snakemake exited, its output)."""
    proc = _snakemake(workdir, TARGET, start_new_session=True)  # a session of its own: only its PID is signalled
    deadline = time.monotonic() + 120
    while True:
        assert proc.poll() is None and time.monotonic() < deadline, proc.stdout.read()
        pids = _liggghts_pids(proc.pid)
        try:
            if pids and json.loads((workdir / CHECKPOINTS).read_text())["checkpoints"]:
                break
        except (OSError, ValueError):
            pass
        time.sleep(0.05)
    start = time.monotonic()
    os.kill(proc.pid, sig)
    output = proc.communicate(timeout=120)[0]
    return pids, time.monotonic() - start, output


def _gone(pids, timeout):
    deadline = time.monotonic() + timeout
    while any(_running(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    return not any(_running(p) for p in pids)


def _rerun_resumes(workdir):
    proc = _snakemake(workdir, TARGET)
    output = proc.communicate(timeout=300)[0]
    assert proc.returncode == 0, output[-3000:]
    log = (workdir / "logs/run_hcs/tiny_seed1.log").read_text()
    assert "checkpoint: resuming after sample" in log, log[-2000:]
    assert not (workdir / "results/hcs/tiny/seed1/checkpoint").exists()
    assert not list((workdir / "results/hcs/tiny/seed1").glob("run_*"))


@pytest.mark.fault("interruptions")
@pytest.mark.liggghts
def test_sigint_to_snakemake_stops_liggghts_now_and_the_rerun_resumes(tmp_path):
    pids, seconds, output = _interrupt_after_a_checkpoint(tmp_path, signal.SIGINT)
    assert seconds < 10, output[-2000:]  # before: Snakemake waited for the whole run
    assert _gone(pids, 0), output[-2000:]
    assert (tmp_path / CHECKPOINTS).exists() and not (tmp_path / TARGET).exists()
    _rerun_resumes(tmp_path)


@pytest.mark.fault("interruptions")
@pytest.mark.liggghts
def test_sigkill_on_snakemake_stops_the_orphans_and_unlock_then_resume(tmp_path):
    pids, _, _ = _interrupt_after_a_checkpoint(tmp_path, signal.SIGKILL)
    assert _gone(pids, 10)  # the orphaned job sees Snakemake gone and stops its LIGGGHTS
    locked = _snakemake(tmp_path, TARGET)
    output = locked.communicate(timeout=120)[0]
    assert locked.returncode != 0 and "--unlock" in output  # what the README tells the user to do
    unlock = _snakemake(tmp_path, "--unlock")
    assert unlock.wait(timeout=120) == 0
    _rerun_resumes(tmp_path)
