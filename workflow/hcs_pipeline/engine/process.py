"""Running a DEM engine (:mod:`engines`: LIGGGHTS or LAMMPS) safely: validated -var arguments, log checks, timing.

User-supplied values never reach an engine's input as text: every -var value is a finite number
formatted here, names are identifiers, and the one path (the folder of the include files) must
consist of plain path characters.  The engine runs in its own working directory, where the inputs
use fixed file names.  The workflow passes in the input script of its own checkout; its include
files sit beside it (``Engine.input_files`` lists them, so that rules can declare them as inputs).
"""

import logging
import math
import os
import re
import shutil
import signal
import subprocess
import tempfile
from pathlib import Path

from .engines import LIGGGHTS, EngineError

logger = logging.getLogger(__name__)

__all__ = ["engine_command", "run_engine", "check_log", "check_process", "loop_timing", "require_engine"]

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_PATH = re.compile(r"^[A-Za-z0-9_./+-]+$")
_DIE_WITH_PARENT = ["setpriv", "--pdeathsig", "KILL"] if shutil.which("setpriv") else []
_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def require_engine(engine=LIGGGHTS):
    path = shutil.which(engine.executable)
    if path is None:
        raise EngineError(
            f"'{engine.executable}' not found on PATH. Install {engine.title} with "
            f"'apt-get install {engine.package} openmpi-bin' (Debian), or run 'bash .ci/install'."
        )
    return path


def _format(name, value):
    if not _NAME.match(name):
        raise ValueError(f"engine variable name {name!r} is not an identifier")
    if isinstance(value, Path):
        text = str(value)
        if not _PATH.match(text):
            raise ValueError(f"path for engine variable {name} contains characters the engines cannot take: {text!r}")
        return text
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"engine variable {name} must be a finite number, got {value!r}")
    return str(int(value)) if isinstance(value, int) else repr(float(value))


def engine_command(input_file, variables, mpi=None, tasks=1, engine=LIGGGHTS):
    """argv for one run of ``engine``; ``mpi`` (e.g. "mpirun") is used when tasks > 1.

    The engines' stdio buffers their stdout fully when it is a pipe, so the thermo lines would arrive at the
    end of the run; coreutils' stdbuf makes them line-buffered (progress.Progress reads them as they come).
    util-linux's setpriv gives the MPI launcher and each engine process the parent-death signal SIGKILL:
    no engine outlives a killed job (interrupts.py).
    """
    argv = [] if tasks == 1 or not mpi else [*_DIE_WITH_PARENT, *str(mpi).split(), "-n", str(int(tasks))]
    argv += [*_DIE_WITH_PARENT, *(["stdbuf", "-oL"] if shutil.which("stdbuf") else []), engine.executable]
    argv += ["-in", str(input_file), "-log", engine.log, "-echo", "none"]
    for name, value in variables.items():
        argv += ["-var", name, _format(name, value)]
    return argv


def _raise_on_error_line(text, engine):
    for line in text.splitlines():
        if "ERROR" in line or "Lost atoms" in line:
            raise EngineError(f"{engine.title} failed: {line.strip()}")


def check_log(text, engine=LIGGGHTS):
    """Raise EngineError quoting the first ERROR or lost-atoms line of an engine's log."""
    _raise_on_error_line(text, engine)
    if not any(_LOOP.match(line) for line in text.splitlines()):
        raise EngineError(f"{engine.title} log has no 'Loop time' line: the run did not finish")


def _last_lines(text, n=8):
    return " | ".join(line.strip() for line in text.strip().splitlines()[-n:])


def check_process(returncode, log_text, stdout, stderr, engine=LIGGGHTS):
    """Raise EngineError saying what happened: a signal, an ERROR line, a launch failure, an unfinished run.

    The order matters: a run killed by a signal leaves a log without 'Loop time', and mpirun's own
    failures (too few slots, a missing executable) leave no log at all.
    """
    if returncode < 0:
        name = signal.Signals(-returncode).name if -returncode in signal.valid_signals() else str(-returncode)
        raise EngineError(f"{engine.title} was killed by signal {name} ({-returncode})")
    _raise_on_error_line(log_text + "\n" + stdout, engine)
    if returncode != 0:
        raise EngineError(
            f"{engine.title} (or its MPI launcher) exited with code {returncode}: {_last_lines(stderr or stdout)}"
        )
    check_log(log_text, engine)


def loop_timing(text):
    """(wall seconds, steps, atoms, procs) summed over the run commands of a log."""
    wall = steps = 0.0
    atoms = procs = 0
    for line in text.splitlines():
        m = _LOOP.match(line)
        if m:
            wall += float(m.group(1))
            procs, steps, atoms = int(m.group(2)), steps + int(m.group(3)), int(m.group(4))
    return wall, int(steps), atoms, procs


def _stop(proc, grace=5.0):
    proc.terminate()  # mpirun passes SIGTERM on to its ranks
    try:
        proc.wait(grace)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def run_engine(script, variables, workdir, mpi=None, tasks=1, on_line=None, engine=LIGGGHTS):
    """Run ``engine``'s input ``script`` (its include files beside it) in ``workdir``; return the log text.

    The command line and the run's whole stdout and stderr go to this module's logger;
    ``on_line`` is called with each stdout line while the run goes (e.g. a progress.Progress).
    Raises EngineError (see :func:`check_process`) when the run did not finish cleanly.
    """
    require_engine(engine)
    script = Path(script).resolve()
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    argv = engine_command(script, {"inputs": script.parent, **variables}, mpi, tasks, engine)
    env = dict(os.environ)
    if tasks == 1 or not mpi:
        # a serial run in a SLURM job step must not join the step's PMIx job: Open MPI would then take it
        # for rank 0 of the step, and slurmstepd cancels the step when that rank finishes
        env = {k: v for k, v in env.items() if not k.startswith(("PMIX_", "SLURM_"))}
        # an MPI singleton otherwise starts a support daemon it only needs to spawn processes (the engines
        # never do): Open MPI 4.1 spends about 2.4 s of each start-up on it
        env.setdefault("OMPI_MCA_ess_singleton_isolated", "1")
    if tasks > 1 and os.geteuid() == 0:  # Open MPI refuses root unless told (CI and containers run as root)
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with tempfile.TemporaryFile(mode="w+", errors="replace") as err:  # stderr to a file: no pipe deadlock
        proc = subprocess.Popen(
            argv, cwd=workdir, stdout=subprocess.PIPE, stderr=err, text=True, errors="replace", env=env
        )
        lines = []
        try:
            for line in proc.stdout:
                lines.append(line)
                if on_line is not None:
                    on_line(line)
            returncode = proc.wait()
        except BaseException:  # SIGTERM (interrupts.exit_on_sigterm), Ctrl-C: stop the engine now
            _stop(proc)
            raise
        err.seek(0)
        stdout, stderr = "".join(lines), err.read()
    logger.info("%s\n--- stdout ---\n%s\n--- stderr ---\n%s", " ".join(argv), stdout, stderr)
    log_file = workdir / engine.log
    text = log_file.read_text(errors="replace") if log_file.exists() else ""
    check_process(returncode, text, stdout, stderr, engine)
    return text
