"""Checkpoints of a cooling run, so that a killed run continues where it stopped.

A run is a sequence of engine runs, segments of a fixed number of samples; each ends with a restart file.
The checkpoint folder (``results/hcs/<case>/seed<N>/checkpoint/``, not a declared output, so
Snakemake's clean-up of incomplete outputs leaves it) holds:

- ``moments.txt``, ``sightings.bin``, ``pairs.txt`` and ``engine.log``: the verified rows, the contacts seen
  (rebuilt_collisions.py's binary records), the pairs near contact (pair_distances.py's rows) and the logs of
  the finished segments;
- ``restart.<sample>``: the engine's state after a segment (the last :data:`KEEP` are kept);
- ``manifest.json``: the settings' fingerprint and, per checkpoint, its last sample, the restart file's size
  and SHA-256, how many bytes of each appended file belong to it and the SHA-256 of those bytes.

The manifest is replaced atomically after the files it names are complete, so a kill at any moment
leaves the last manifest true; bytes beyond it (a segment killed after appending) are cut off on
resume.  A checkpoint whose restart file or appended bytes are missing or do not match their size and
hash is skipped with a log message, and the run falls back to the one before, or to t = 0.  A checkpoint
made with other settings (a different fingerprint) is discarded.
"""

import contextlib
import errno
import fcntl
import hashlib
import json
import logging
import os
import shutil
import signal
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from ..rundata.provenance import sha256

logger = logging.getLogger(__name__)

__all__ = ["Checkpoint", "CheckpointFolder", "KEEP"]

#: Checkpoints kept: the newest and one to fall back to.
KEEP = 2
MANIFEST = "manifest.json"
_LOCK = "owner.lock"
#: Seconds a new run waits for a previous owner of the folder (an orphaned job) to stop.
OWNER_STOP_TIMEOUT = 30.0


@dataclass(frozen=True)
class Checkpoint:
    sample: int  # the last sample done
    restart: str  # file name in the folder
    size: int
    sha256: str
    moments_bytes: int
    log_bytes: int
    sightings_bytes: int
    pairs_bytes: int
    appended_sha256: str  # of the appended files' first bytes, as many as above


def _fsync_write(path, text):
    with open(path, "w") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())


class CheckpointFolder:
    """The checkpoint folder of one run; what it resumes, skips or discards goes to this module's logger."""

    def __init__(self, folder, fingerprint, header):
        self.folder, self.fingerprint, self.header = Path(folder), fingerprint, header
        self.moments, self.log_file = self.folder / "moments.txt", self.folder / "engine.log"
        self.sightings, self.pairs = self.folder / "sightings.bin", self.folder / "pairs.txt"

    def _appended(self, c=None):
        """The files segments append to, with the bytes checkpoint ``c`` holds of each."""
        files = (self.moments, self.log_file, self.sightings, self.pairs)
        lengths = (c.moments_bytes, c.log_bytes, c.sightings_bytes, c.pairs_bytes) if c else (0,) * len(files)
        return list(zip(files, lengths, strict=True))

    def _say(self, text):
        logger.info(f"checkpoint: {text}")

    def _entries(self):
        try:
            manifest = json.loads((self.folder / MANIFEST).read_text())
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as err:
            self._say(f"{self.folder / MANIFEST} unreadable ({err}); starting from t = 0")
            return None
        if manifest.get("fingerprint") != self.fingerprint:
            self._say(f"{self.folder} was made with other settings; discarded, starting from t = 0")
            return None
        try:
            return [Checkpoint(**entry) for entry in manifest["checkpoints"]]
        except (KeyError, TypeError) as err:
            self._say(f"{self.folder / MANIFEST} lacks a checkpoint's fields ({err}); starting from t = 0")
            return None

    def _valid(self, c):
        path = self.folder / c.restart
        if not path.is_file():
            return f"{path} is missing"
        if path.stat().st_size != c.size:
            return f"{path} has {path.stat().st_size} bytes, {c.size} were written"
        if sha256(path) != c.sha256:
            return f"{path} does not match its SHA-256"
        for file, length in self._appended(c):
            if not file.is_file() or file.stat().st_size < length:
                return f"{file} is shorter than the {length} bytes written up to sample {c.sample}"
        if self._appended_digest(*(length for _, length in self._appended(c))) != c.appended_sha256:
            return f"the rows, logs, contacts or pairs written up to sample {c.sample} do not match their SHA-256"
        return None

    def _appended_digest(self, *lengths):
        """SHA-256 of the first ``lengths`` bytes of the appended files, in the order of :meth:`_appended`."""
        digest = hashlib.sha256()
        for (file, _), length in zip(self._appended(), lengths, strict=True):
            with open(file, "rb") as fh:
                digest.update(fh.read(length))
        return digest.hexdigest()

    def resume(self):
        """The newest intact checkpoint, with the files cut back to it; or None (the folder is then
        emptied and ``moments.txt`` holds only the header)."""
        entries = self._entries() or []
        for c in reversed(entries):
            problem = self._valid(c)
            if problem is None:
                for file, length in self._appended(c):
                    os.truncate(file, length)
                self._write_manifest(entries[: entries.index(c) + 1])
                self._say(f"resuming after sample {c.sample} from {self.folder / c.restart}")
                return c
            self._say(f"checkpoint at sample {c.sample} skipped: {problem}")
        self.clear()
        self.folder.mkdir(parents=True, exist_ok=True)
        for file, _ in self._appended():
            _fsync_write(file, self.header + "\n" if file == self.moments else "")
        return None

    def _write_manifest(self, entries):
        tmp = self.folder / (MANIFEST + ".tmp")
        _fsync_write(tmp, json.dumps({"fingerprint": self.fingerprint, "checkpoints": [asdict(c) for c in entries]}))
        os.replace(tmp, self.folder / MANIFEST)

    def commit(self, sample, restart, rows, log_text, sightings=b"", pairs=""):
        """Record a finished segment: its restart file (moved in), its verified moment rows, its log (text),
        the contacts it saw (bytes) and its pairs near contact (text rows).  Returns its Checkpoint."""
        entries = self._entries() or []
        for file, data in (
            (self.moments, rows.encode()),
            (self.log_file, log_text.encode()),
            (self.sightings, sightings),
            (self.pairs, pairs.encode()),
        ):
            with open(file, "ab") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
        name = f"restart.{sample}"
        os.replace(restart, self.folder / name)
        lengths = [file.stat().st_size for file, _ in self._appended()]
        restart_size, restart_hash = (self.folder / name).stat().st_size, sha256(self.folder / name)
        c = Checkpoint(sample, name, restart_size, restart_hash, *lengths, self._appended_digest(*lengths))
        kept = [*entries, c][-KEEP:]
        self._write_manifest(kept)
        for old in entries:
            if old not in kept:
                (self.folder / old.restart).unlink(missing_ok=True)
        return c

    def clear(self):
        """Remove everything but the owner lock (held by this run)."""
        if self.folder.exists():
            for path in self.folder.iterdir():
                if path.name != _LOCK:
                    shutil.rmtree(path) if path.is_dir() and not path.is_symlink() else path.unlink()

    @contextlib.contextmanager
    def owned(self):
        """Hold the folder's lock for the run.  A previous owner still running (a job orphaned when
        Snakemake was killed) is sent SIGTERM first and given :data:`OWNER_STOP_TIMEOUT` s to stop."""
        self.folder.mkdir(parents=True, exist_ok=True)
        with open(self.folder / _LOCK, "a+") as lock:
            if not _try_lock(lock):
                lock.seek(0)
                pid = int(lock.read().strip() or 0)
                self._say(f"a previous run (PID {pid}) still holds {self.folder}; stopping it")
                if pid > 0:
                    with contextlib.suppress(ProcessLookupError):
                        os.kill(pid, signal.SIGTERM)
                deadline = time.monotonic() + OWNER_STOP_TIMEOUT
                while not _try_lock(lock):
                    if time.monotonic() > deadline:
                        raise RuntimeError(f"{self.folder}: PID {pid} did not stop within {OWNER_STOP_TIMEOUT:g} s")
                    time.sleep(0.2)
            lock.seek(0)
            lock.truncate()
            lock.write(str(os.getpid()))
            lock.flush()
            yield self

    def remove(self):
        shutil.rmtree(self.folder, ignore_errors=True)


def _try_lock(fh):
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return True
    except OSError as err:
        if err.errno in (errno.EAGAIN, errno.EACCES):
            return False
        raise
