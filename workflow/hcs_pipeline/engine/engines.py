"""The DEM engines a run can use, LIGGGHTS (the default) and LAMMPS, and what differs between them.

Everything else (the rules, the reading of moments.txt, the analysis) does not know which engine ran:

- where an engine's inputs are (``liggghts_inputs/`` and ``liggghts_inputs/lammps/``) and which files
  each input script reads (:attr:`Engine.input_files`, the rules' inputs);
- its executable, its log file and the run options it has (:attr:`Engine.options`);
- the -var values only its inputs need (:meth:`Engine.run_variables`);
- how its dump of the pairs in contact becomes the sightings of :mod:`..rundata.rebuilt_collisions`
  (:meth:`Engine.read_contacts`).

The contact parameters are the same numbers for both (theory.contact_lines: LIGGGHTS's kn and gamman,
LAMMPS's hertz/material Y, nu and eta_n0 = gamman), so one set of -var values serves both engines.
"""

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..rundata.rebuilt_collisions import PAIR_FIELDS, read_contact_dump, read_dump, sightings_of_pairs

__all__ = ["EngineError", "Engine", "LIGGGHTS", "LAMMPS", "ENGINES", "DEFAULT_ENGINE", "engine_named"]


class EngineError(RuntimeError):
    """An engine failed or produced a state the theory cannot use; the message quotes its log."""


@dataclass(frozen=True)
class Engine:
    name: str  # the configuration's value
    title: str  # for messages
    executable: str
    package: str  # Debian's
    folder: str  # of its inputs, inside liggghts_inputs/
    log: str  # the log file it writes in its working directory
    input_files: dict = field(repr=False, compare=False)  # input script -> the files it reads (itself first)
    options: frozenset = frozenset()  # the run options beyond the common ones: "vtk", "overlap_dumps"

    def inputs(self, root, script):
        """The paths of ``script`` and its include files in the checkout ``root`` (the script first)."""
        if script not in self.input_files:
            raise EngineError(f"{self.title} has no input {script!r} (it has {', '.join(self.input_files)})")
        folder = Path(root) / "liggghts_inputs" / self.folder
        return [os.path.normpath(folder / name) for name in self.input_files[script]]

    def run_variables(self, setup):
        """-var values only this engine's inputs take (none for LIGGGHTS)."""
        return {}

    def read_contacts(self, workdir, setup, force, dt_of_step):
        """The sightings of the pairs in contact that in.hcs dumped in ``workdir`` (none without a dump)."""
        path = Path(workdir) / "contacts.txt"
        if not path.exists():
            none = np.empty(0, dtype=np.int64)
            return sightings_of_pairs(none, np.empty((0, PAIR_FIELDS)), setup.box, force, dt_of_step)
        return read_contact_dump(path, setup.box, force, dt_of_step)


class _Lammps(Engine):
    def run_variables(self, setup):
        # its in.hcs sets every mass itself (the data file's density column is LIGGGHTS's convention in 2D)
        return {"diameter": setup.material.diameter, "mass": setup.material.mass}

    def read_contacts(self, workdir, setup, force, dt_of_step):
        """Its two dumps joined into LIGGGHTS's pair rows: the pairs' ids (contacts.txt) with the positions
        and velocities of the spheres in contact (contact_atoms.txt), the overlap from the minimum-image
        distance.  Both are taken at the end of a step, where the velocities are current: no periodic flag."""
        work = Path(workdir)
        if not (work / "contacts.txt").exists():
            return super().read_contacts(workdir, setup, force, dt_of_step)
        step, ids = read_dump(work / "contacts.txt", 2)
        atom_step, atoms = read_dump(work / "contact_atoms.txt", 7)
        spheres = pd.DataFrame(atoms[:, 1:], index=pd.MultiIndex.from_arrays([atom_step, atoms[:, 0].astype(np.int64)]))
        ends = []
        for column in (0, 1):
            at = pd.MultiIndex.from_arrays([step, ids[:, column].astype(np.int64)])
            if not at.isin(spheres.index).all():
                raise EngineError(
                    f"{work / 'contacts.txt'}: a pair in contact whose sphere is not in contact_atoms.txt"
                )
            ends.append(spheres.loc[at].to_numpy())
        (first, second), box = ends, setup.box
        r = second[:, :3] - first[:, :3]
        r -= box * np.round(r / box)
        overlap = setup.material.diameter - np.linalg.norm(r, axis=1)
        values = np.column_stack(
            [first[:, :3], second[:, :3], first[:, 3:], second[:, 3:], ids, np.zeros(len(ids)), overlap]
        )
        return sightings_of_pairs(step, values, box, force, dt_of_step)


_COMMON = ("settings.in", "contact_model.in", "contact_constant.in")
LIGGGHTS = Engine(
    "liggghts",
    "LIGGGHTS",
    "liggghts",
    "liggghts",
    ".",
    "log.liggghts",
    {
        "in.hcs": ("in.hcs", *_COMMON, "modes.in", "shells2d.in", "shells3d.in"),
        "in.binary": ("in.binary", *_COMMON),
        "in.shear_wave": ("in.shear_wave", *_COMMON),
    },
    frozenset({"vtk", "overlap_dumps"}),
)
LAMMPS = _Lammps(
    "lammps",
    "LAMMPS",
    "lmp",
    "lammps",
    "lammps",
    "log.lammps",
    {
        "in.hcs": ("in.hcs", *_COMMON, "../modes.in", "../shells2d.in", "../shells3d.in"),
        "in.binary": ("in.binary", *_COMMON),
    },
)
ENGINES = {engine.name: engine for engine in (LIGGGHTS, LAMMPS)}
DEFAULT_ENGINE = LIGGGHTS.name


def engine_named(name):
    try:
        return ENGINES[name]
    except KeyError:
        raise EngineError(f"engine = {name!r}: must be one of {', '.join(ENGINES)}") from None
