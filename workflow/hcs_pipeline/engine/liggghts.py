"""Running LIGGGHTS safely: validated -var arguments, log checks, timing.

User-supplied values never reach a LIGGGHTS input as text: every -var value is a finite number
formatted here, names are identifiers, and the one path (the folder of the include files) must
consist of plain path characters.  LIGGGHTS runs in its own working directory, where the inputs
use fixed file names.  The workflow passes in the input script of its own checkout; its include
files sit beside it (:data:`INPUT_FILES` lists them, so that rules can declare them as inputs).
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

logger = logging.getLogger(__name__)

__all__ = [
    "LiggghtsError",
    "liggghts_command",
    "run_liggghts",
    "check_log",
    "check_process",
    "loop_timing",
    "require_liggghts",
    "INPUT_FILES",
]

#: The files each LIGGGHTS input script reads: itself and the files it includes.
INPUT_FILES = {
    "in.hcs": ("in.hcs", "settings.in", "contact_model.in", "contact_constant.in", "shells2d.in", "shells3d.in"),
    "in.binary": ("in.binary", "settings.in", "contact_model.in", "contact_constant.in"),
    "in.shear_wave": ("in.shear_wave", "settings.in", "contact_model.in", "contact_constant.in"),
}
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_PATH = re.compile(r"^[A-Za-z0-9_./+-]+$")
_DIE_WITH_PARENT = ["setpriv", "--pdeathsig", "KILL"] if shutil.which("setpriv") else []
_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


class LiggghtsError(RuntimeError):
    """LIGGGHTS failed or produced a state the theory cannot use; the message quotes the log."""


def require_liggghts(executable="liggghts"):
    path = shutil.which(executable)
    if path is None:
        raise LiggghtsError(
            f"'{executable}' not found on PATH. Install LIGGGHTS 3.8 with "
            "'apt-get install liggghts openmpi-bin' (Debian), or run 'bash .ci/install'."
        )
    return path


def _format(name, value):
    if not _NAME.match(name):
        raise ValueError(f"LIGGGHTS variable name {name!r} is not an identifier")
    if isinstance(value, Path):
        text = str(value)
        if not _PATH.match(text):
            raise ValueError(f"path for LIGGGHTS variable {name} contains characters LIGGGHTS cannot take: {text!r}")
        return text
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"LIGGGHTS variable {name} must be a finite number, got {value!r}")
    return str(int(value)) if isinstance(value, int) else repr(float(value))


def liggghts_command(input_file, variables, mpi=None, tasks=1, executable="liggghts"):
    """argv for one LIGGGHTS run; ``mpi`` (e.g. "mpirun") is used when tasks > 1.

    LIGGGHTS's stdio buffers its stdout fully when it is a pipe, so the thermo lines would arrive at the
    end of the run; coreutils' stdbuf makes them line-buffered (progress.Progress reads them as they come).
    util-linux's setpriv gives the MPI launcher and each LIGGGHTS process the parent-death signal SIGKILL:
    no LIGGGHTS outlives a killed job (interrupts.py).
    """
    argv = [] if tasks == 1 or not mpi else [*_DIE_WITH_PARENT, *str(mpi).split(), "-n", str(int(tasks))]
    argv += [*_DIE_WITH_PARENT, *(["stdbuf", "-oL"] if shutil.which("stdbuf") else []), executable]
    argv += ["-in", str(input_file), "-log", "log.liggghts", "-echo", "none"]
    for name, value in variables.items():
        argv += ["-var", name, _format(name, value)]
    return argv


def _raise_on_error_line(text):
    for line in text.splitlines():
        if "ERROR" in line or "Lost atoms" in line:
            raise LiggghtsError(f"LIGGGHTS failed: {line.strip()}")


def check_log(text):
    """Raise LiggghtsError quoting the first ERROR or lost-atoms line of a LIGGGHTS log."""
    _raise_on_error_line(text)
    if not any(_LOOP.match(line) for line in text.splitlines()):
        raise LiggghtsError("LIGGGHTS log has no 'Loop time' line: the run did not finish")


def _last_lines(text, n=8):
    return " | ".join(line.strip() for line in text.strip().splitlines()[-n:])


def check_process(returncode, log_text, stdout, stderr):
    """Raise LiggghtsError saying what happened: a signal, an ERROR line, a launch failure, an unfinished run.

    The order matters: a run killed by a signal leaves a log without 'Loop time', and mpirun's own
    failures (too few slots, a missing executable) leave no log at all.
    """
    if returncode < 0:
        name = signal.Signals(-returncode).name if -returncode in signal.valid_signals() else str(-returncode)
        raise LiggghtsError(f"LIGGGHTS was killed by signal {name} ({-returncode})")
    _raise_on_error_line(log_text + "\n" + stdout)
    if returncode != 0:
        raise LiggghtsError(
            f"LIGGGHTS (or its MPI launcher) exited with code {returncode}: {_last_lines(stderr or stdout)}"
        )
    check_log(log_text)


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


def run_liggghts(script, variables, workdir, mpi=None, tasks=1, on_line=None):
    """Run the LIGGGHTS input ``script`` (its include files beside it) in ``workdir``; return the log text.

    The command line and the run's whole stdout and stderr go to this module's logger;
    ``on_line`` is called with each stdout line while the run goes (e.g. a progress.Progress).
    Raises LiggghtsError (see :func:`check_process`) when the run did not finish cleanly.
    """
    require_liggghts()
    script = Path(script).resolve()
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    argv = liggghts_command(script, {"inputs": script.parent, **variables}, mpi, tasks)
    env = dict(os.environ)
    if tasks == 1 or not mpi:
        # a serial run in a SLURM job step must not join the step's PMIx job: Open MPI would then take it
        # for rank 0 of the step, and slurmstepd cancels the step when that rank finishes
        env = {k: v for k, v in env.items() if not k.startswith(("PMIX_", "SLURM_"))}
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
        except BaseException:  # SIGTERM (interrupts.exit_on_sigterm), Ctrl-C: stop LIGGGHTS now
            _stop(proc)
            raise
        err.seek(0)
        stdout, stderr = "".join(lines), err.read()
    logger.info("%s\n--- stdout ---\n%s\n--- stderr ---\n%s", " ".join(argv), stdout, stderr)
    log_file = workdir / "log.liggghts"
    text = log_file.read_text(errors="replace") if log_file.exists() else ""
    check_process(returncode, text, stdout, stderr)
    return text
