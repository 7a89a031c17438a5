"""tools/run_rule_script.py: a rule's script run by hand on an existing results folder."""

import subprocess
import sys

import pytest

from paths import ROOT

TOOL = ROOT / "tools/run_rule_script.py"


def _by_hand(work, target, *args):
    cmd = [sys.executable, str(TOOL), target, "--configfile", "config.yaml", *args]
    return subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=600)


@pytest.mark.parametrize("target", ["results/hcs/beyond.csv", "results/hcs/tiny/seed1/timeseries.csv"])
def test_a_script_run_by_hand_rewrites_its_output_as_the_rule_did(tiny_copy, target):
    made = (tiny_copy / target).read_bytes()
    (tiny_copy / target).unlink()
    proc = _by_hand(tiny_copy, target)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (tiny_copy / target).read_bytes() == made


def test_show_prints_the_job_and_a_file_no_job_makes_is_named(tiny_copy):
    proc = _by_hand(tiny_copy, "results/hcs/tiny/theory.csv", "--show")
    assert proc.returncode == 0 and "rule: predict_theory" in proc.stdout, proc.stderr[-2000:]
    proc = _by_hand(tiny_copy, "results/nothing.csv")
    assert proc.returncode != 0 and "results/nothing.csv: no job of this workflow" in proc.stderr
