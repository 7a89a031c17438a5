"""The pairs just outside contact, counted from snapshots: the precollisional contact value g_in(sigma+) of the
pair correlation the DEM gas has, from which its collision frequency is predicted.

in.hcs (-var snapshots 1) writes every sample's last positions and velocities to snapshot_<sample>.txt:
LIGGGHTS's compute rdf ends at the force cutoff, which for spheres is the contact distance itself.
:func:`snapshot_rows` sorts, per snapshot, the pairs whose minimum-image distance r lies in each of
:data:`BINS` shells of width :data:`BIN_WIDTH` sigma from sigma outwards (pairs in contact, r < sigma, are
not counted) into approaching and receding ones, and sums the approaching pairs' normal speeds to the powers
1 .. 4; those are a run's ``pair_distances.csv``.

Only the approaching pairs make the collisions: the rate is their density at contact times their flux per
pair.  In an inelastic gas the receding pairs near contact are denser than the approaching ones (a pair
leaves at eps times the speed it came in with, so it spends 1/eps times as long near contact), so the total
g(sigma+) is not the collision's.  :func:`contact_values` turns a snapshot's counts into g of each shell
(twice the approaching count over an ideal gas's N(N - 1)/2 pairs spread uniformly over the box: half of an
ideal gas's pairs approach) and extrapolates it to r -> sigma+ by a straight line with fixed weights, so that
the value is linear in the counts: its mean over snapshots and seeds is the estimate from the pooled counts.
"""

import io

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

__all__ = [
    "BINS",
    "BIN_WIDTH",
    "KINDS",
    "SPEED_POWERS",
    "PAIR_COLUMNS",
    "read_snapshot",
    "shell_sums",
    "snapshot_rows",
    "read_pair_distances",
    "contact_values",
]

#: Shells of r/sigma in [1, 1 + BINS * BIN_WIDTH): a range over which g(r) of a dilute gas is a straight line
#: to well within the counts' noise (tests/pipeline/rundata/test_pair_distances.py).
BINS, BIN_WIDTH = 20, 0.01
#: The powers k of the approaching pairs' normal speeds |g_n|^k summed per shell: with the count (k = 0) they
#: give the collisions' rate and impact moments at contact, <g^k>_collisions = sum |g_n|^(k+1) / sum |g_n|.
SPEED_POWERS = (1, 2, 3, 4)
#: Per shell: the approaching pairs, the receding ones, and the approaching pairs' sums of |g_n|^k [(m/s)^k].
KINDS = ("approaching", "receding", *(f"speed{k}_" for k in SPEED_POWERS))
#: Columns of pair_distances.csv: the sample whose end the snapshot is, then each kind's shells.
PAIR_COLUMNS = ("sample", *(f"{kind}{b}" for kind in KINDS for b in range(BINS)))
_HEADER_LINES = 9  # of a LIGGGHTS or LAMMPS dump


def read_snapshot(path, particles, dim):
    """Positions and velocities (``particles`` rows each of ``dim`` columns) of one snapshot (a dump of
    x y z vx vy vz), refused unless it has exactly that many rows of 6 finite numbers."""
    try:
        # a dump's rows end with a space: a seventh, empty column
        table = pd.read_csv(path, sep=" ", header=None, skiprows=_HEADER_LINES, usecols=range(6), dtype=float)
        table = table.to_numpy()
    except (OSError, ValueError, pd.errors.ParserError) as err:
        raise ValueError(f"{path}: not a snapshot of positions and velocities ({err})") from err
    if table.shape != (particles, 6) or not np.isfinite(table).all():
        rows, columns = table.shape
        raise ValueError(f"{path}: {rows} rows of {columns}, expected {particles} rows of 6 finite numbers")
    return table[:, :dim], table[:, 3 : 3 + dim]


def shell_sums(positions, velocities, box, diameter):
    """Per shell of r/sigma (:data:`BINS` of :data:`BIN_WIDTH` from 1), in the periodic cube (square in 2D)
    of edge ``box`` (minimum image; the box's origin does not matter): the approaching pairs, the receding
    ones and the approaching pairs' sums of |g_n|^k (:data:`SPEED_POWERS`), stacked as (len(KINDS), BINS) in
    the order of :data:`KINDS`."""
    box = np.full(positions.shape[1], float(box))
    tree = cKDTree(np.mod(positions, box), boxsize=box)
    pairs = tree.query_pairs(diameter * (1 + BINS * BIN_WIDTH), output_type="ndarray")
    delta = positions[pairs[:, 1]] - positions[pairs[:, 0]]
    delta -= box * np.round(delta / box)
    r = np.linalg.norm(delta, axis=1)
    normal_speed = np.einsum("ij,ij->i", delta, velocities[pairs[:, 1]] - velocities[pairs[:, 0]]) / r
    shell = np.floor((r / diameter - 1) / BIN_WIDTH).astype(np.int64)
    inside = (shell >= 0) & (shell < BINS)
    shell, normal_speed = shell[inside], normal_speed[inside]
    approaching = normal_speed < 0
    closing, speed = shell[approaching], -normal_speed[approaching]
    return np.stack(
        [
            np.bincount(closing, minlength=BINS),
            np.bincount(shell[~approaching], minlength=BINS),
            *(np.bincount(closing, weights=speed**k, minlength=BINS) for k in SPEED_POWERS),
        ]
    )


def snapshot_rows(workdir, first, last, particles, box, diameter, dim):
    """pair_distances.csv's rows (text, no header) of the snapshots of samples ``first`` .. ``last`` in
    ``workdir``; every one must be there."""
    rows = io.StringIO()
    for sample in range(first, last + 1):
        snapshot = read_snapshot(f"{workdir}/snapshot_{sample}.txt", particles, dim)
        sums = shell_sums(*snapshot, box, diameter)
        rows.write(f"{sample} " + " ".join(f"{value:.12g}" for value in sums.ravel()) + "\n")
    return rows.getvalue()


def read_pair_distances(path, samples):
    """A run's pair_distances.csv, verified: its columns, one row per sample 1 .. ``samples`` in order, and
    counts and speeds that are finite and not negative."""
    try:
        table = pd.read_csv(path, sep=" ")
    except (OSError, ValueError, pd.errors.ParserError) as err:
        raise ValueError(f"{path}: unreadable ({err})") from err
    if list(table.columns) != list(PAIR_COLUMNS):
        expected = " ".join(PAIR_COLUMNS[:3])
        raise ValueError(f"{path}: columns {' '.join(table.columns[:3])} ..., expected {expected} ...")
    if table["sample"].tolist() != list(range(1, samples + 1)):
        raise ValueError(f"{path}: {len(table)} rows, expected one for each sample 1 .. {samples} in order")
    values = table.to_numpy(dtype=float)
    if not (np.isfinite(values) & (values >= 0)).all():
        raise ValueError(f"{path}: a count or a speed that is negative or not finite")
    return table


def _shell_volumes(diameter, dim):
    edges = diameter * (1 + BIN_WIDTH * np.arange(BINS + 1))
    ball = 4 / 3 * np.pi * edges**3 if dim == 3 else np.pi * edges**2
    return np.diff(ball)


def contact_values(counts, particles, box, diameter, dim, share=0.5):
    """g(sigma+) of each snapshot from its pairs per shell (rows of ``counts``, one column per shell; ``box``
    the edge): the count over the ideal gas's, ``share`` (the part of the pairs counted: 1/2 for the
    approaching or the receding ones, 1 for all) of N(N - 1)/2 times the shell's part of the box, extrapolated
    to r = sigma by a least-squares line over the shells, weighted by the shells' volumes (an ideal gas's
    expected counts: fixed weights, so the value is a linear function of the counts)."""
    counts = np.asarray(counts, dtype=float)
    shells = _shell_volumes(diameter, dim)
    g = counts / (share * particles * (particles - 1) / 2 * shells / float(box) ** dim)
    x = BIN_WIDTH * (np.arange(BINS) + 0.5)  # the shells' middles, (r - sigma) / sigma
    design = np.stack([np.ones(BINS), x], axis=1) * np.sqrt(shells)[:, None]
    intercept = np.linalg.pinv(design)[0] * np.sqrt(shells)  # the intercept's weights on g of each shell
    return g @ intercept
