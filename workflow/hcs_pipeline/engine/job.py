"""How every rule's script starts (workflow/scripts): the job's log records (the standard logging module,
configured here once) and its uncaught errors go to the rule's log file, and the job stops cleanly when it
is sent SIGTERM or when the Snakemake that started it is gone (interrupts.stop_when_orphaned), instead of
finishing on its own as an orphan."""

import logging
import sys

from .interrupts import exit_on_sigterm, stop_when_orphaned

__all__ = ["start"]


def start(log_path):
    """Send this process's log records and its standard error to ``log_path`` (snakemake.log[0]), and stop
    it on SIGTERM or when its Snakemake dies."""
    stream = open(log_path, "w", buffering=1)  # the job's stderr for the rest of its life
    sys.stderr = stream
    logging.basicConfig(stream=stream, level=logging.INFO, format="%(message)s", force=True)
    exit_on_sigterm()
    stop_when_orphaned()
