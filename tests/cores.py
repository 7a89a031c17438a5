"""Independent runs of a test (a Monte-Carlo test's seeds, LIGGGHTS runs) shared among the machine's cores.

A run is the same whichever process makes it, so a test's numbers do not change.  The workers are forked (they
share the compiled kernels' cache) and terminated when the calls end, however they end: a failure, or the SIGTERM
that conftest.py turns into KeyboardInterrupt.  A LIGGGHTS a worker started dies with it (process.run_engine
starts the engine with a parent-death signal)."""

import multiprocessing
import os
import signal

__all__ = ["on_cores"]

_POLL = 0.5  # [s] the wait for the workers returns to the interpreter this often


def _worker_start():
    # a worker dies at once when the pool terminates it, even inside a compiled kernel (which a Python signal
    # handler would wait for); it owns no process to stop
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def on_cores(function, arguments):
    """``[function(*a) for a in arguments]``, the calls shared among the cores; ``function`` is a module-level
    function (the workers find it by name)."""
    arguments = list(arguments)
    workers = min(len(arguments), os.cpu_count() or 1)
    with multiprocessing.get_context("fork").Pool(workers, initializer=_worker_start) as pool:
        calls = pool.starmap_async(function, arguments)
        # a signal may reach one of the pool's threads instead of this one, and then interrupts no blocking wait:
        # waiting in short steps lets its handler run within _POLL
        while not calls.ready():
            calls.wait(_POLL)
        return calls.get()
