"""The workflow through a real SLURM: the one-node cluster of tools/slurm/local-cluster.sh on this machine.

The default study (one case of each kind, two seeds a case) end to end with every rule a SLURM job and
LIGGGHTS on two ranks through srun; and a cooling run killed by SLURM at its time limit that resumes from
its checkpoint when resubmitted.
"""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from paths import ROOT
from tiny_run import TINY

pytestmark = [pytest.mark.slurm, pytest.mark.liggghts]
CLUSTER = ROOT / "tools/slurm/local-cluster.sh"


@pytest.fixture(scope="module")
def cluster():
    proc = subprocess.run(["bash", str(CLUSTER), "start"], capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    yield
    subprocess.run(["scancel", "--user", "root"], capture_output=True)


def _command(workdir, *args):
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(workdir)]
    cmd += ["--executor", "slurm", "--workflow-profile", str(ROOT / "profiles/slurm"), *args]
    # no accounting database on the test cluster: the plugin's status query is squeue; on this one-node cluster a
    # query costs nothing, so the first one follows a job's submission or the last finished job after 2 s, not
    # the profile's 10 (the plugin adds 10 s to the wait after each query that finds no job finished)
    return [*cmd, "--slurm-status-command", "squeue", "--slurm-init-seconds-before-status-checks", "2"]


def _queued(run_id):
    out = subprocess.run(["squeue", "-h", "--name", run_id, "-o", "%i"], capture_output=True, text=True).stdout
    return out.split()


def _run_id(output):
    found = re.search(r"SLURM run ID: (\S+)", output)
    return found.group(1) if found else None


def _stop(proc, output_path):
    """Stop a Snakemake run and everything it started, and cancel the SLURM jobs of its run, on any exit."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    run_id = _run_id(output_path.read_text(errors="replace"))
    if run_id:
        subprocess.run(["scancel", "--name", run_id], capture_output=True)


class _Completed:
    def __init__(self, returncode, output):
        self.returncode, self.stdout, self.stderr = returncode, output, ""


def _slurm_snakemake(workdir, *args, timeout=2700, meanwhile=None):
    """Snakemake through SLURM in its own session, ``meanwhile(process)`` called while it runs; whatever ends
    the test (a failure, a timeout, SIGTERM on pytest), the run is stopped and its jobs are cancelled."""
    output_path = workdir / "snakemake.out"
    with open(output_path, "w") as out:
        proc = subprocess.Popen(_command(workdir, *args), stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        if meanwhile:
            meanwhile(proc)
        proc.wait(timeout)
    finally:
        _stop(proc, output_path)
    return _Completed(proc.returncode, output_path.read_text(errors="replace"))


def _submitted(output):
    return re.findall(r"Job (\d+) has been submitted with SLURM jobid (\d+)", output)


def test_default_study_with_two_ranks_through_slurm(cluster, tmp_path):
    # every rule of the default study through SLURM, at the tiny run's size: what is tested is the
    # orchestration (each job submitted, its resources accepted, LIGGGHTS on two ranks through srun), not the
    # physics. One case of each kind (restitution law and dimension: every rule runs), two seeds, at most 300
    # particles, 6 tau_c(0) with the tiny run's windows and binary collisions, a DSMC of 20,000 particles and the
    # box DSMC at two seeds. At 600 particles and 25 tau_c(0) the test took 12 min 20 s (61 jobs, idle machine).
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    kinds = {(case.get("restitution", "viscoelastic"), case.get("dimension", 3)): case for case in config["cases"]}
    assert len(kinds) == 3 < len(config["cases"])
    config["cases"] = [
        {**case, "seeds": case["seeds"][:2], "t_max": 6, "particles": min(case["particles"], 300)}
        for case in kinds.values()
    ]
    config |= {key: TINY[key] for key in ("comparison", "binary_collisions")}
    config["dsmc"] = {"particles": 20000}
    config["box_dsmc"] = {"seeds": 2}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    proc = _slurm_snakemake(tmp_path, "--configfile", str(tmp_path / "config.yaml"), "--config", "mpi_ranks=2")
    output = proc.stdout + proc.stderr
    assert proc.returncode == 0, output[-4000:]
    # the report's job (a Snakemake of its own) still shows the configuration's warnings: delta03's expansion
    assert "is not converged" in (tmp_path / "results/report/index.html").read_text()
    jobs = int(re.search(r"^total\s+(\d+)", output, re.M).group(1))
    submitted = _submitted(output)
    assert len(submitted) == jobs - 1  # every job but the target rule `all` (a localrule) went to SLURM
    assert "localrule" not in output.replace("localrule all:", "")
    logs = sorted((tmp_path / "logs/run_hcs").glob("*.log"))
    assert len(logs) == 2 * len(config["cases"])
    for log in logs:
        text = log.read_text()
        assert "srun -n 2 " in text and " on 2 procs for " in text, log


@pytest.mark.fault("slurm")
def test_sigterm_to_snakemake_cancels_its_slurm_jobs(cluster, tmp_path):
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    config["cases"] = [{**config["cases"][0], "name": "long", "t_max": 600, "seeds": [1, 2]}]
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    output_path = tmp_path / "snakemake.out"
    with open(output_path, "w") as out:
        cmd = _command(tmp_path, "results/hcs/long/seed1/moments.txt", "--configfile", str(tmp_path / "config.yaml"))
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + 600
        while not re.search(r"rule run_hcs", output_path.read_text()) or not _queued(_run_id(output_path.read_text())):
            assert proc.poll() is None and time.monotonic() < deadline, output_path.read_text()[-3000:]
            time.sleep(1)
        run_id = _run_id(output_path.read_text())
        proc.send_signal(signal.SIGTERM)  # to Snakemake alone, as a batch system or a user would
        proc.wait(120)
        deadline = time.monotonic() + 60
        while _queued(run_id) and time.monotonic() < deadline:
            time.sleep(1)
        assert _queued(run_id) == [], "SIGTERM left the run's SLURM jobs queued or running"
    finally:
        _stop(proc, output_path)


@pytest.mark.fault("slurm")
def test_a_run_killed_at_its_time_limit_resumes_when_resubmitted(cluster, tmp_path):
    # a cooling run of about 25 s (measured: 7 segments of about 3.5 s each), with a limit of 1 minute on the first
    # attempt. Once its first checkpoint is written the test freezes the job's processes (SIGSTOP, as an
    # overloaded node would stall them), so SLURM's limit ends the attempt whatever this machine's speed (SLURM
    # enforces it up to about a minute late); the retry (profile: retries 1; 12 minutes) resumes from the
    # checkpoint and finishes the run
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    config["cases"] = [{**config["cases"][0], "name": "long", "t_max": 40, "seeds": [1, 2]}]
    config["checkpoint_minutes"] = 0.1
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    target = "results/hcs/long/seed1/moments.txt"
    manifest = tmp_path / "results/hcs/long/seed1/checkpoint/manifest.json"
    proc = _slurm_snakemake(
        tmp_path,
        target,
        "--configfile",
        str(tmp_path / "config.yaml"),
        "--set-resources",
        "run_hcs:runtime=11*attempt-10",
        meanwhile=lambda snakemake: _freeze_after_first_checkpoint(snakemake, tmp_path, manifest),
    )
    output = proc.stdout + proc.stderr
    assert proc.returncode == 0, output[-4000:]
    first = sorted((tmp_path / ".snakemake/slurm_logs/rule_run_hcs").rglob("*.log"))
    assert first and "DUE TO TIME LIMIT" in first[0].read_text(), output[-4000:]
    log = (tmp_path / "logs/run_hcs/long_seed1.log").read_text()
    resumed = int(re.search(r"checkpoint: resuming after sample (\d+)", log).group(1))
    lines = (tmp_path / target).read_text().splitlines()
    samples = [int(line.split()[0]) for line in lines[1:]]
    assert 0 < resumed < samples[-1] and samples == list(range(1, len(samples) + 1))
    assert not (tmp_path / "results/hcs/long/seed1/checkpoint").exists()


def _freeze_after_first_checkpoint(snakemake, workdir, manifest, timeout=600):
    """SIGSTOP to the SLURM job's processes (those working in ``workdir`` outside the test's own Snakemake)
    once ``manifest`` lists a checkpoint; the run script first, so that it starts no new segment."""
    deadline = time.monotonic() + timeout
    while not (manifest.is_file() and '"sample"' in manifest.read_text()):
        assert snakemake.poll() is None and time.monotonic() < deadline, "no checkpoint before the run ended"
        time.sleep(0.5)
    job = [pid for pid in _working_in(workdir) if os.getsid(pid) != snakemake.pid]
    for pid in sorted(job, key=lambda pid: "liggghts" in _command_line(pid)):
        os.kill(pid, signal.SIGSTOP)
    assert job, f"no process of the SLURM job works in {workdir}"


def _working_in(folder):
    for entry in os.listdir("/proc"):
        try:
            if entry.isdigit() and Path(os.readlink(f"/proc/{entry}/cwd")).is_relative_to(folder):
                yield int(entry)
        except OSError:  # ended meanwhile
            continue


def _command_line(pid):
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
    except OSError:
        return ""
