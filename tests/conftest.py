"""Shared fixtures: one tiny end-to-end run of the workflow for the whole session; the reliability tally
of the tests marked ``fault`` (reliability.py), written to test-artifacts/reliability.json."""

import shutil
import signal

import pytest

from paths import ROOT
from reliability import write_tally
from tiny_run import TINY, snakemake_run

_FAULT_OUTCOMES = []


def _interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


# A test run stopped by SIGTERM (a CI time limit) tears its fixtures down as after Ctrl-C, so that the
# SLURM fixture cancels its jobs and every subprocess is stopped.
signal.signal(signal.SIGTERM, _interrupt)


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """Working directory of a complete tiny run. Some tests then damage it on purpose; a pristine copy
    of its report is kept as tiny_report."""
    workdir = tmp_path_factory.mktemp("workflow")
    proc = snakemake_run(workdir, TINY)
    assert proc.returncode == 0, proc.stderr[-3000:]
    shutil.copy(workdir / "results/report/index.html", workdir / "report_pristine.html")
    return workdir


@pytest.fixture(scope="session")
def tiny_report(tiny_run):
    return tiny_run / "report_pristine.html"


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item, call):
    report = yield
    marker = item.get_closest_marker("fault")
    # a case counts once: by its call, or by a setup that failed or skipped it
    if marker and (report.when == "call" or (report.when == "setup" and not report.passed)):
        _FAULT_OUTCOMES.append((marker.args[0], report.outcome))
    return report


def pytest_sessionfinish(session):
    if _FAULT_OUTCOMES:
        args = session.config.invocation_params.args
        write_tally(ROOT / "test-artifacts" / "reliability.json", _FAULT_OUTCOMES, args, ROOT)
