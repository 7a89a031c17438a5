"""Shared fixtures: one tiny end-to-end run of the workflow for the whole session; the reliability tally
of the tests marked ``fault`` (reliability.py), written to test-artifacts/reliability.json."""

import logging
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
    """Working directory of a complete tiny run, shared by the tests that read it; a test that damages it
    takes tiny_copy."""
    workdir = tmp_path_factory.mktemp("workflow")
    proc = snakemake_run(workdir, TINY)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return workdir


@pytest.fixture
def tiny_copy(tiny_run, tmp_path):
    """A copy of the tiny run (results, logs and Snakemake's records) for a test that damages it, so that
    the shared run stays whole whatever order the tests run in."""
    work = tmp_path / "tiny"
    shutil.copytree(tiny_run, work, symlinks=True, ignore=shutil.ignore_patterns("locks"))
    return work


@pytest.fixture(scope="session")
def tiny_report(tiny_run):
    return tiny_run / "results/report/index.html"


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


class _Logged:
    """The messages of the log records the code under test emitted (INFO and up), one per line, since the
    test began or since :meth:`clear`."""

    def __init__(self, caplog):
        self.caplog = caplog
        caplog.set_level(logging.INFO)

    def __call__(self):
        return "\n".join(record.getMessage() for record in self.caplog.records)

    def clear(self):
        self.caplog.clear()


@pytest.fixture
def logged(caplog):
    return _Logged(caplog)
