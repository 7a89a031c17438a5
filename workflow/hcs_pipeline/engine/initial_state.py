"""Initial state of a homogeneous cooling run: non-overlapping spheres in a periodic cube with
Maxwell (or Sonine-shaped) velocities, written as a LIGGGHTS data file."""

import itertools
import json
import math
from pathlib import Path

import numpy as np

from theory.fourier_shells import shell_sums
from theory.sonine import A2_RANGE, sonine_coefficient, velocities

from ..config.box import MIN_CELLS, box_length, check_packing_fraction
from ..config.settings import CaseSetup
from ..rundata.homogeneity import mode_sums
from ..rundata.moments import SUM_COLUMNS
from ..rundata.provenance import set_aside
from .liggghts_contact import liggghts_density

__all__ = [
    "random_positions",
    "insert_spheres",
    "velocities",
    "write_data_file",
    "sample_sonine",
    "a2_standard_error",
    "A2_RANGE",
]


def random_positions(n_particles, diameter, packing_fraction, rng, max_attempts_per_particle=10_000, dim=3):
    """Random sequential insertion in the periodic cube (square) of :func:`box_length`; (N, dim) and its edge."""
    check_packing_fraction(packing_fraction)
    L = box_length(n_particles, diameter, packing_fraction, dim)
    return insert_spheres(n_particles, diameter, (L,) * dim, rng, max_attempts_per_particle), L


def insert_spheres(n_particles, diameter, lengths, rng, max_attempts_per_particle=10_000):
    """Random sequential insertion with a cell list (O(N)) in the periodic box of edges ``lengths``:
    uniform, non-overlapping positions (N, len(lengths))."""
    lengths = np.asarray(lengths, dtype=float)
    dim = len(lengths)
    phi = n_particles * (math.pi * diameter**3 / 6 if dim == 3 else math.pi * diameter**2 / 4) / lengths.prod()
    check_packing_fraction(phi)
    cells = np.maximum(1, (lengths // diameter).astype(int))
    if cells.min() < MIN_CELLS:
        raise ValueError(
            f"the box ({lengths.min() / diameter:.2f} diameters across) is too small for a periodic run: "
            f"use more particles (got {n_particles}) or a lower packing fraction"
        )
    size = lengths / cells
    grid = {}
    pos = np.empty((n_particles, dim))
    d2 = diameter**2
    offsets = list(itertools.product((-1, 0, 1), repeat=dim))
    for n in range(n_particles):
        for _ in range(max_attempts_per_particle):
            p = rng.uniform(0.0, lengths)
            c = (p // size).astype(int) % cells
            clash = False
            for o in offsets:
                for q in grid.get(tuple((c + o) % cells), ()):
                    d = pos[q] - p
                    d -= lengths * np.round(d / lengths)
                    if d @ d < d2:
                        clash = True
                        break
                if clash:
                    break
            if not clash:
                pos[n] = p
                grid.setdefault(tuple(c), []).append(n)
                break
        else:
            raise ValueError(
                f"could not insert particle {n + 1} of {n_particles} at packing fraction {phi:.4g}: lower it"
            )
    return pos


def sample_sonine(v, p, dim=3):
    """Sonine coefficient a_p of a velocity sample (N, dim) in the frame of zero momentum (theory.sonine)."""
    v = v - v.mean(axis=0)
    v2 = np.sum(v * v, axis=1)
    x = v2 / (2 / dim * v2.mean())  # c^2 = v^2 / v_T^2
    return float(sonine_coefficient(p, np.array([np.mean(x**k) for k in range(p + 1)]), dim))


def a2_standard_error(v, dim=3):
    """Standard error of :func:`sample_sonine` (p = 2) of one sample of independent velocities (delta method).

    a2 = k m4 / m2^2 - 1 with m_j = <(v^2)^(j/2)>, k = d / (d + 2).
    """
    v = v - v.mean(axis=0)
    x = np.sum(v * v, axis=1)
    m2, m4 = x.mean(), (x * x).mean()
    k = dim / (dim + 2)
    grad = np.array([-2 * k * m4 / m2**3, k / m2**2])  # d a2 / d(m2, m4)
    cov = np.cov(np.stack([x, x * x]))
    return float(math.sqrt(grad @ cov @ grad / len(x)))


def write_data_file(path, positions, vel, L, diameter, density):
    """LIGGGHTS data file (atom_style granular: id type diameter density x y z; velocities with spin 0).

    Positions and velocities are (N, 3), or (N, 2) for spheres confined to the plane z = 0 (then the
    periodic z extent is one diameter, and ``density`` is LIGGGHTS's 2D density, contact.liggghts_density).
    ``L`` is the edge of the cube (square), or the box's edges (x, y[, z]).
    """
    f = "{:.17g}".format
    n, dim = positions.shape
    positions, vel = (np.pad(a, ((0, 0), (0, 3 - dim))) for a in (positions, vel))
    Lx, Ly, *Lz = np.broadcast_to(np.asarray(L, dtype=float), (dim,))
    zlo, zhi = (0.0, Lz[0]) if dim == 3 else (-diameter / 2, diameter / 2)
    lines = [
        "LIGGGHTS data file: homogeneous cooling state, initial configuration",
        "",
        f"{n} atoms",
        "1 atom types",
        "",
        f"0.0 {f(Lx)} xlo xhi",
        f"0.0 {f(Ly)} ylo yhi",
        f"{f(zlo)} {f(zhi)} zlo zhi",
        "",
        "Atoms",
        "",
    ]
    lines += [f"{i + 1} 1 {f(diameter)} {f(density)} {f(x)} {f(y)} {f(z)}" for i, (x, y, z) in enumerate(positions)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {f(vx)} {f(vy)} {f(vz)} 0 0 0" for i, (vx, vy, vz) in enumerate(vel)]
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")


#: Version of initial.json's keys: raise it when make_initial_state writes other keys (2: speed_max,
#: 3: the Fourier shells).
SUMMARY_FORMAT = 3


def velocity_sums(v):
    """What in.hcs reduces from the velocities (N, d) inside LIGGGHTS: the fastest particle's speed
    and the sums of :data:`SUM_COLUMNS`."""
    v = np.pad(v, ((0, 0), (0, 3 - v.shape[1])))
    v2 = np.sum(v * v, axis=1)
    sums = [*v.sum(axis=0), v2.sum(), (v2**2).sum(), (v2**3).sum()]
    return {"speed_max": float(np.sqrt(v2.max())), **{k: float(x) for k, x in zip(SUM_COLUMNS, sums, strict=True)}}


def state_sums(positions, velocities, box):
    """Everything in.hcs reduces for a state but the contacts: :func:`velocity_sums`, the homogeneity
    mode sums (homogeneity.mode_sums) and the Fourier shells (fourier_shells.shell_sums)."""
    return {
        **velocity_sums(velocities),
        **mode_sums(positions, velocities, box),
        **shell_sums(positions, velocities, box),
    }


def make_initial_state(setup: CaseSetup, seed, data_path, summary_path):
    """Write the LIGGGHTS data file and a JSON summary (seed, sums, sample a2 and its error)."""
    rng = np.random.default_rng(seed)
    dim = setup.dimension
    pos, L = random_positions(setup.particles, setup.material.diameter, setup.packing_fraction, rng, dim=dim)
    vel = velocities(setup.particles, setup.material.mass, setup.T0, rng, setup.a2_initial, dim)
    write_data_file(data_path, pos, vel, L, setup.material.diameter, liggghts_density(setup.material, dim))
    summary = {
        "seed": int(seed),
        "particles": setup.particles,
        "box": L,
        **state_sums(pos, vel, L),
        "a2": sample_sonine(vel, 2, dim),
        "a2_err": a2_standard_error(vel, dim),
        "a3": sample_sonine(vel, 3, dim),
    }
    Path(summary_path).write_text(json.dumps(summary, indent=2))


class InitialStateError(ValueError):
    """initial.data and initial.json that do not describe one state; the message names the file."""


def _refuse(summary_path, reason):
    """Refuse a seed's initial state: set its initial.json aside (an output of make_initial_state, which then
    writes both files again from the seed, byte for byte) and say so."""
    raise InitialStateError(f"{summary_path}: {reason}; {set_aside([summary_path], 'the initial state')}")


def read_summary(path, seed):
    """initial.json of ``seed``'s initial state; one of another seed (a copied or swapped seed folder) or an
    unreadable one is refused and set aside, so that the next run makes the seed's own again."""
    try:
        summary = json.loads(Path(path).read_text())
    except (OSError, ValueError) as err:
        _refuse(path, f"not readable as make_initial_state's summary ({err})")
    if not isinstance(summary, dict) or summary.get("seed") != seed:
        found = summary.get("seed") if isinstance(summary, dict) else None
        _refuse(path, f"it is the initial state of seed {found!r}, expected {seed}")
    return summary


def read_data_file(path, dim):
    """Positions (N, dim), velocities (N, dim) and the box's edges of a data file :func:`write_data_file`
    wrote; a file cut short or otherwise not of that form is refused naming it."""
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
        n = int(lines[2].split()[0])
        edges = [float(lines[i].split()[1]) - float(lines[i].split()[0]) for i in (5, 6, 7)][:dim]
        atoms = np.array([line.split()[4:7] for line in lines[11 : 11 + n]], dtype=float)
        velocities = np.array([line.split()[1:4] for line in lines[14 + n : 14 + 2 * n]], dtype=float)
    except (OSError, ValueError, IndexError) as err:
        raise InitialStateError(f"{path}: not a whole data file of make_initial_state ({err})") from None
    if atoms.shape != (n, 3) or velocities.shape != (n, 3):
        raise InitialStateError(f"{path}: {len(atoms)} atoms and {len(velocities)} velocities, expected {n} of each")
    return atoms[:, :dim], velocities[:, :dim], edges


def check_initial_state(data_path, summary, dim):
    """initial.json's ``summary`` (the sums every run is normalised by) recomputed from the data file at
    ``data_path``, each to 1e-9; refuses a pair that does not describe one state (an edited summary, a
    foreign or cut data file), setting the summary aside so that the next run makes both again."""
    try:
        positions, velocities, edges = read_data_file(data_path, dim)
    except InitialStateError as err:
        _refuse(Path(data_path).with_suffix(".json"), str(err))
    found = state_sums(positions, velocities, edges[0] if len(set(edges)) == 1 else edges)
    for key, value in found.items():
        given = summary.get(key)
        if given is None or not abs(given - value) <= 1e-9 * max(abs(value), abs(given), 1e-300) + 1e-12 * abs(
            found["sum_v2"]
        ):
            _refuse(
                Path(data_path).with_suffix(".json"),
                f"{key} = {given!r}, but {Path(data_path).name} gives {value!r}: the two files do not describe "
                "one state",
            )
