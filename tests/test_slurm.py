"""The workflow through a real SLURM: the one-node cluster of tools/slurm/local-cluster.sh on this machine.

The default study end to end with every rule a SLURM job and LIGGGHTS on two ranks through srun; and a
cooling run killed by SLURM at its time limit that resumes from its checkpoint when resubmitted.
"""

import re
import shutil
import subprocess
import sys

import pytest
import yaml

from paths import ROOT

pytestmark = [pytest.mark.slurm, pytest.mark.liggghts]
CLUSTER = ROOT / "tools/slurm/local-cluster.sh"


@pytest.fixture(scope="module")
def cluster():
    proc = subprocess.run(["bash", str(CLUSTER), "start"], capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    yield
    subprocess.run(["scancel", "--user", "root"], capture_output=True)


def _slurm_snakemake(workdir, *args, timeout=1800):
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(workdir)]
    cmd += ["--executor", "slurm", "--workflow-profile", str(ROOT / "profiles/slurm"), *args]
    # no accounting database on the test cluster: the plugin's status query is squeue
    cmd += ["--slurm-status-command", "squeue"]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def _submitted(output):
    return re.findall(r"Job (\d+) has been submitted with SLURM jobid (\d+)", output)


def test_default_study_with_two_ranks_through_slurm(cluster, tmp_path):
    shutil.copy(ROOT / "config/config.yaml", tmp_path / "config.yaml")
    proc = _slurm_snakemake(tmp_path, "--configfile", str(tmp_path / "config.yaml"), "--config", "mpi_ranks=2")
    output = proc.stdout + proc.stderr
    assert proc.returncode == 0, output[-4000:]
    assert (tmp_path / "results/report/index.html").is_file()
    jobs = int(re.search(r"^total\s+(\d+)", output, re.M).group(1))
    submitted = _submitted(output)
    assert len(submitted) == jobs - 1  # every job but the target rule `all` (a localrule) went to SLURM
    assert "localrule" not in output.replace("localrule all:", "")
    logs = sorted((tmp_path / "logs/run_hcs").glob("*.log"))
    assert len(logs) == 16
    for log in logs:
        text = log.read_text()
        assert "srun -n 2 " in text and " on 2 procs for " in text, log


def test_a_run_killed_at_its_time_limit_resumes_when_resubmitted(cluster, tmp_path):
    # about 2.5 minutes of LIGGGHTS (measured; this machine's speed varies up to 2x) in segments of about
    # 6 s, with a limit of 1 minute on the first attempt: it is killed (SLURM enforces a limit up to about a
    # minute late: a run of 80 s once finished); the retry (profile: retries 1; 5 minutes) resumes from the
    # last checkpoint
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    config["cases"] = [{**config["cases"][0], "name": "long", "t_max": 600, "seeds": [1, 2]}]
    config["checkpoint_minutes"] = 0.1
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    target = "results/hcs/long/seed1/moments.txt"
    proc = _slurm_snakemake(
        tmp_path,
        target,
        "--configfile",
        str(tmp_path / "config.yaml"),
        "--set-resources",
        "run_hcs:runtime=4*attempt-3",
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
