"""Interruptions: a stopped Snakemake stops its LIGGGHTS runs promptly, and they keep their checkpoints.

- SIGINT to Snakemake's own process (not Ctrl-C, which reaches the whole process group): Snakemake
  waits for running local jobs before it exits, then throws their outputs away.
  :func:`forward_interrupt_to_jobs` (installed in ``onstart``) first sends SIGTERM to every process
  below it, so the jobs stop now.
- SIGTERM to a job script (from the above, from SLURM at its time limit, from ``kill``):
  :func:`exit_on_sigterm` turns it into SystemExit, which stops the LIGGGHTS child
  (``process.run_engine``) and leaves the checkpoint folder as it was after the last segment.
- SIGKILL on Snakemake orphans its jobs.  :func:`stop_when_orphaned` watches the job script's
  ancestors up to the outermost Snakemake process and stops the job when one of them is gone.
- SIGKILL on a job script: LIGGGHTS and its MPI launcher have the parent-death signal SIGKILL
  (``process.engine_command``), so they die too.
"""

import os
import signal
import sys
import threading
import time
from pathlib import Path

__all__ = ["forward_interrupt_to_jobs", "exit_on_sigterm", "stop_when_orphaned"]

#: Seconds between two looks at the ancestors.
ORPHAN_POLL = 1.0


def _stat(pid):
    """(parent PID, start time in clock ticks) of a process, or None when it is gone or a zombie (the
    PID 1 of a container may never reap an orphan)."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text[text.rindex(")") + 2 :].split()  # the command name may contain spaces and ')'
    return None if fields[0] == "Z" else (int(fields[1]), int(fields[19]))


def _children():
    """{parent PID: [child PIDs]} of all processes."""
    tree = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            stat = _stat(int(entry.name))
            if stat:
                tree.setdefault(stat[0], []).append(int(entry.name))
    return tree


def descendants(pid):
    tree, found, todo = _children(), [], [pid]
    while todo:
        children = tree.get(todo.pop(), [])
        found += children
        todo += children
    return found


def forward_interrupt_to_jobs():
    """In the main Snakemake process: on SIGINT or SIGTERM, SIGTERM all descendants, then Snakemake's own
    handling of Ctrl-C, which cancels the executor's jobs (the SLURM plugin scancels its own).  Without
    it, a SIGTERM ended Snakemake and left its SLURM jobs queued and running."""
    previous = signal.getsignal(signal.SIGINT)

    def handler(signum, frame):
        for pid in descendants(os.getpid()):
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        if callable(previous):
            previous(signum, frame)
        else:
            raise KeyboardInterrupt

    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)


def exit_on_sigterm():
    def handler(signum, frame):
        sys.exit(f"stopped by {signal.Signals(signum).name} (a LIGGGHTS run keeps the checkpoint of its last segment)")

    signal.signal(signal.SIGTERM, handler)


def _is_snakemake(pid):
    try:
        return b"snakemake" in Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False


def _watched_ancestors():
    """(pid, start time) of the ancestors up to the outermost Snakemake process; [] outside Snakemake."""
    chain, pid = [], os.getppid()
    while pid > 1:
        stat = _stat(pid)
        if stat is None:
            break
        chain.append((pid, stat[1], _is_snakemake(pid)))
        pid = stat[0]
    outermost = max((i for i, (_, _, sm) in enumerate(chain) if sm), default=-1)
    return [(pid, start) for pid, start, _ in chain[: outermost + 1]]


def stop_when_orphaned(poll=ORPHAN_POLL):
    """Send this process SIGTERM (see :func:`exit_on_sigterm`) once an ancestor up to Snakemake is gone."""
    watched = _watched_ancestors()
    if not watched:
        return

    def watch():
        while all((stat := _stat(pid)) is not None and stat[1] == start for pid, start in watched):
            time.sleep(poll)
        os.kill(os.getpid(), signal.SIGTERM)

    threading.Thread(target=watch, daemon=True, name="stop_when_orphaned").start()
