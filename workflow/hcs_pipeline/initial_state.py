"""Initial state of a homogeneous cooling run: non-overlapping spheres in a periodic cube with
Maxwell (or Sonine-shaped) velocities, written as a LIGGGHTS data file."""

import math

import numpy as np

from theory.sonine import A2_RANGE, sonine_coefficient, velocities

__all__ = [
    "MAX_PACKING_FRACTION",
    "MIN_CELLS",
    "box_length",
    "random_positions",
    "velocities",
    "write_data_file",
    "sonine_a2",
    "a2_standard_error",
    "A2_RANGE",
]

#: Random sequential insertion jams at phi ~ 0.38; above 0.3 it slows down sharply.
MAX_PACKING_FRACTION = 0.3
#: The periodic box must hold at least this many diameters (neighbour cells of the insertion and of LIGGGHTS).
MIN_CELLS = 3


def box_length(n_particles, diameter, packing_fraction):
    """Edge of the cube holding ``n_particles`` spheres at ``packing_fraction`` [m]."""
    return (n_particles * math.pi * diameter**3 / (6 * packing_fraction)) ** (1 / 3)


def random_positions(n_particles, diameter, packing_fraction, rng, max_attempts_per_particle=10_000):
    """Random sequential insertion with a cell list (O(N)): uniform, non-overlapping, periodic."""
    if not 0 < packing_fraction <= MAX_PACKING_FRACTION:
        raise ValueError(
            f"packing_fraction must lie in (0, {MAX_PACKING_FRACTION}] (random insertion "
            f"cannot reach denser states), got {packing_fraction!r}"
        )
    L = box_length(n_particles, diameter, packing_fraction)
    cells = max(1, int(L // diameter))
    if cells < MIN_CELLS:
        raise ValueError(
            f"the box ({L / diameter:.2f} diameters) is too small for a periodic run: "
            f"use more particles (got {n_particles}) or a lower packing fraction"
        )
    size = L / cells
    grid = {}
    pos = np.empty((n_particles, 3))
    d2 = diameter**2
    offsets = [(i, j, k) for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1)]
    for n in range(n_particles):
        for _ in range(max_attempts_per_particle):
            p = rng.uniform(0.0, L, 3)
            c = tuple((p // size).astype(int) % cells)
            clash = False
            for o in offsets:
                for q in grid.get(((c[0] + o[0]) % cells, (c[1] + o[1]) % cells, (c[2] + o[2]) % cells), ()):
                    d = pos[q] - p
                    d -= L * np.round(d / L)
                    if d @ d < d2:
                        clash = True
                        break
                if clash:
                    break
            if not clash:
                pos[n] = p
                grid.setdefault(c, []).append(n)
                break
        else:
            raise ValueError(
                f"could not insert particle {n + 1} of {n_particles} at packing fraction {packing_fraction}: lower it"
            )
    return pos, L


def sonine_a2(v):
    """a2 = <c^4>/<c^4>_0 - 1 of a velocity sample in the frame of zero momentum (Eq. eq:SonineMoments)."""
    v = v - v.mean(axis=0)
    v2 = np.sum(v * v, axis=1)
    x = v2 / (2 / 3 * v2.mean())  # c^2 = v^2 / v_T^2
    return float(sonine_coefficient(2, np.array([1.0, x.mean(), (x * x).mean()])))


def a2_standard_error(v):
    """Standard error of :func:`sonine_a2` of one sample of independent velocities (delta method)."""
    v = v - v.mean(axis=0)
    x = np.sum(v * v, axis=1)
    m2, m4 = x.mean(), (x * x).mean()
    grad = np.array([-1.2 * m4 / m2**3, 0.6 / m2**2])  # d a2 / d(m2, m4)
    cov = np.cov(np.stack([x, x * x]))
    return float(math.sqrt(grad @ cov @ grad / len(x)))


def write_data_file(path, positions, vel, L, diameter, density):
    """LIGGGHTS data file (atom_style granular: id type diameter density x y z; velocities with spin 0)."""
    f = "{:.17g}".format
    n = len(positions)
    lines = [
        "LIGGGHTS data file: homogeneous cooling state, initial configuration",
        "",
        f"{n} atoms",
        "1 atom types",
        "",
        f"0.0 {f(L)} xlo xhi",
        f"0.0 {f(L)} ylo yhi",
        f"0.0 {f(L)} zlo zhi",
        "",
        "Atoms",
        "",
    ]
    lines += [f"{i + 1} 1 {f(diameter)} {f(density)} {f(x)} {f(y)} {f(z)}" for i, (x, y, z) in enumerate(positions)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {f(vx)} {f(vy)} {f(vz)} 0 0 0" for i, (vx, vy, vz) in enumerate(vel)]
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")
