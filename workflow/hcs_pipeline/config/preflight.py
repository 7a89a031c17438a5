"""The machine, checked just before the first job: LIGGGHTS and mpirun, enough cores, paths LIGGGHTS can
read, a writable results folder with no file dated in the future."""

import contextlib
import os
import shutil
import tempfile
import time
from pathlib import Path

from .settings import ConfigError

__all__ = ["preflight", "FUTURE_TOLERANCE_S"]

#: Seconds a result file's modification time may lie ahead of the clock (a shared file system's skew)
FUTURE_TOLERANCE_S = 60.0


def preflight(config, results="results", cores=None):
    """Before the first job: LIGGGHTS on PATH, enough cores for mpi_ranks (mpirun), no space in the paths
    LIGGGHTS reads (the checkout's inputs, the results), a writable results folder, and no result dated in
    the future (Snakemake would take it as newer than what was made from it, delete those and remake
    them from a file that may not be what made them)."""
    if shutil.which("liggghts") is None:
        raise ConfigError(
            "'liggghts' is not on PATH: install LIGGGHTS 3.8 ('apt-get install liggghts "
            "openmpi-bin', or 'bash .ci/install')"
        )
    cores = cores or len(os.sched_getaffinity(0))
    if config["mpi_ranks"] > 1 and shutil.which("mpirun") is None:
        raise ConfigError(f"mpi_ranks = {config['mpi_ranks']}: 'mpirun' is not on PATH")
    if config["mpi_ranks"] > cores:
        raise ConfigError(
            f"mpi_ranks = {config['mpi_ranks']}: this machine has {cores} cores, so mpirun would "
            "refuse to start ('not enough slots'); lower mpi_ranks or run on a cluster"
        )
    folder = Path(results)
    checkout = Path(__file__).resolve().parents[3]
    for what, path in (("the checkout", checkout), ("the results folder", folder.absolute())):
        if any(c.isspace() for c in str(path)):
            raise ConfigError(
                f"{what} {str(path)!r} has a space in its path: LIGGGHTS splits its commands at spaces, so every "
                "run would fail at 'include'; move it to a path without spaces"
            )
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder):
            pass
    except OSError as err:
        raise ConfigError(f"results folder {str(folder)!r} is not writable: {err}") from None
    ahead = _dated_in_the_future(folder)
    if ahead:
        shown = ", ".join(f"{path} ({seconds:.0f} s ahead)" for path, seconds in ahead[:3])
        raise ConfigError(
            f"{len(ahead)} file(s) in {str(folder)!r} have a modification time in the future: {shown}; check the "
            "clock of the machine that wrote them, then 'touch' them, or remove them to have them remade"
        )


def _dated_in_the_future(folder):
    """[(path, seconds ahead)] of the files under ``folder`` dated more than FUTURE_TOLERANCE_S ahead."""
    now = time.time()
    found = []
    for parent, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(parent, name)
            with contextlib.suppress(OSError):  # removed meanwhile
                ahead = os.lstat(path).st_mtime - now
                if ahead > FUTURE_TOLERANCE_S:
                    found.append((path, ahead))
    return sorted(found)
