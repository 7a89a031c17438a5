"""Running LIGGGHTS safely: validated -var arguments, log checks, timing.

User-supplied values never reach a LIGGGHTS input as text: every -var value is a finite number
formatted here, names are identifiers, and the one path (the folder of the include files) must
consist of plain path characters.  LIGGGHTS runs in its own working directory, where the inputs
use fixed file names.
"""
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

__all__ = ["LiggghtsError", "liggghts_command", "run_liggghts", "check_log", "loop_timing",
           "require_liggghts", "INPUTS"]

INPUTS = Path(__file__).resolve().parents[2] / "liggghts_inputs"
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_PATH = re.compile(r"^[A-Za-z0-9_./+-]+$")
_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


class LiggghtsError(RuntimeError):
    """LIGGGHTS failed or produced a state the theory cannot use; the message quotes the log."""


def require_liggghts(executable="liggghts"):
    path = shutil.which(executable)
    if path is None:
        raise LiggghtsError(f"'{executable}' not found on PATH. Install LIGGGHTS 3.8 with "
                            "'apt-get install liggghts openmpi-bin' (Debian), or run 'bash .ci/install'.")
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
    """argv for one LIGGGHTS run; ``mpi`` (e.g. "mpirun") is used when tasks > 1."""
    argv = [] if tasks == 1 or not mpi else [*str(mpi).split(), "-n", str(int(tasks))]
    argv += [executable, "-in", str(input_file), "-log", "log.liggghts", "-echo", "none"]
    for name, value in variables.items():
        argv += ["-var", name, _format(name, value)]
    return argv


def check_log(text):
    """Raise LiggghtsError quoting the first ERROR or lost-atoms line of a LIGGGHTS log."""
    for line in text.splitlines():
        if "ERROR" in line or "Lost atoms" in line:
            raise LiggghtsError(f"LIGGGHTS failed: {line.strip()}")
    if not any(_LOOP.match(line) for line in text.splitlines()):
        raise LiggghtsError("LIGGGHTS log has no 'Loop time' line: the run did not finish")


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


def run_liggghts(input_name, variables, workdir, mpi=None, tasks=1, log=None):
    """Run ``liggghts_inputs/<input_name>`` in ``workdir``; return the LIGGGHTS log text.

    Raises LiggghtsError (quoting the log) on a non-zero exit, an ERROR line or lost atoms.
    """
    require_liggghts()
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    variables = {"inputs": INPUTS, **variables}
    argv = liggghts_command(INPUTS / input_name, variables, mpi, tasks)
    env = dict(os.environ)
    if tasks > 1 and os.geteuid() == 0:  # Open MPI refuses root unless told (CI and containers run as root)
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run(argv, cwd=workdir, capture_output=True, text=True, errors="replace", env=env)
    log_file = workdir / "log.liggghts"
    text = log_file.read_text(errors="replace") if log_file.exists() else ""
    if log is not None:
        log.write(" ".join(argv) + "\n" + proc.stdout[-4000:] + proc.stderr[-4000:])
    check_log(text + "\n" + proc.stdout + "\n" + proc.stderr)
    if proc.returncode != 0:
        raise LiggghtsError(f"LIGGGHTS exited with code {proc.returncode}: {proc.stderr.strip()[-500:]}")
    return text
