"""tests/cores.py: the seeds shared among the cores give the serial results, and an interrupted test leaves no
worker behind."""

import os
import signal
import subprocess
import sys
import time

from cores import on_cores
from paths import ROOT


def _square_of_seed(seed, offset):
    return (seed + offset) ** 2


def test_the_calls_return_in_order_as_a_serial_loop_would():
    assert on_cores(_square_of_seed, [(seed, 0.5) for seed in range(7)]) == [(s + 0.5) ** 2 for s in range(7)]


_BUSY = """
import os, sys, time
sys.path[:0] = [{tests!r}]
import conftest  # its SIGTERM handler, as in a test run
from cores import on_cores
def busy(i):
    os.write(1, f"{{os.getpid()}}\\n".encode())  # one write: two workers' lines never interleave
    sum(range(10**11))  # minutes in C, as a compiled kernel: no Python signal handler runs meanwhile
on_cores(busy, [(i,) for i in range(2)])
"""


def test_sigterm_to_the_test_process_stops_its_workers_at_once(tmp_path):
    script = tmp_path / "busy.py"
    script.write_text(_BUSY.format(tests=str(ROOT / "tests")))
    # in a session of its own, so that whatever fails here its workers go with it (the finally's killpg)
    proc = subprocess.Popen(
        [sys.executable, str(script)], stdout=subprocess.PIPE, text=True, cwd=tmp_path, start_new_session=True
    )
    workers = []
    try:
        workers = [int(proc.stdout.readline()) for _ in range(2)]
        started = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(30) != 0
        assert time.monotonic() - started < 10  # not the workers' minutes
        assert [pid for pid in workers if _alive(pid)] == [], "workers outlived the interrupted process"
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True
