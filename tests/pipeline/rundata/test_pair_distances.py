"""The pairs near contact (hcs_pipeline.rundata.pair_distances): counted, sorted by approach, and turned into the
contact value of the pair correlation."""

import numpy as np
import pytest
from scipy.integrate import quad

from hcs_pipeline.rundata.pair_distances import (
    BIN_WIDTH,
    BINS,
    PAIR_COLUMNS,
    SPEED_POWERS,
    contact_values,
    read_pair_distances,
    read_snapshot,
    shell_sums,
    snapshot_rows,
)

SIGMA = 1e-3


def _ideal_gas(rng, particles, box, dim=3):
    return rng.uniform(0, box, (particles, dim)), rng.normal(size=(particles, dim))


def _box(particles, phi, dim=3):
    volume = particles * (np.pi / 6 * SIGMA**3 if dim == 3 else np.pi / 4 * SIGMA**2) / phi
    return volume ** (1 / dim)


@pytest.mark.parametrize("dim", [3, 2])
def test_an_ideal_gas_has_a_contact_value_of_one_for_approaching_and_receding_pairs(dim):
    # uncorrelated positions and velocities: g = 1 at every distance, and half the pairs approach
    rng = np.random.default_rng(7)
    particles, box = 3000, _box(3000, 0.1, dim)
    sums = np.array([shell_sums(*_ideal_gas(rng, particles, box, dim), box, SIGMA) for _ in range(200)])
    for kind in (0, 1):
        g = contact_values(sums[:, kind], particles, box, SIGMA, dim)
        mean, error = g.mean(), g.std(ddof=1) / np.sqrt(len(g))
        assert error < 0.02 and abs(mean - 1) < 3.5 * error, (kind, mean, error)
    everyone = contact_values(sums[:, 0] + sums[:, 1], particles, box, SIGMA, dim, share=1.0)
    assert everyone == pytest.approx(0.5 * contact_values(sums[:, 0] + sums[:, 1], particles, box, SIGMA, dim))
    # the approaching pairs' mean normal speed: |g_n| of a relative velocity of variance 2 per component
    # the approaching pairs' |g_n|^k: a half-normal of variance 2 (the relative velocity's component)
    for k, expected in zip(SPEED_POWERS, (2 / np.sqrt(np.pi), 2, 8 / np.sqrt(np.pi), 12), strict=True):
        assert sums[:, 1 + k].sum() / sums[:, 0].sum() == pytest.approx(expected, rel=0.03), k


def test_a_pair_is_approaching_when_its_separation_shrinks_and_is_counted_across_the_box_edge():
    box = 10 * SIGMA
    positions = np.array([[0.2, 5.0, 5.0], [9.145, 5.0, 5.0]]) * SIGMA  # 1.055 sigma apart through x = 0
    toward = np.array([[-1.0, 0, 0], [1.0, 0, 0]])  # each moves toward the other through the edge
    sums = shell_sums(positions, toward, box, SIGMA)
    shell = int(0.055 / BIN_WIDTH)
    assert sums[0, shell] == 1 and sums[1].sum() == 0
    assert sums[2:, shell] == pytest.approx([2.0**k for k in SPEED_POWERS])  # each of the sums of |g_n|^k
    apart = shell_sums(positions, -toward, box, SIGMA)
    assert apart[1, shell] == 1 and apart[0].sum() == 0 and apart[2:].sum() == 0
    touching = shell_sums(np.array([[0.2, 5, 5], [9.25, 5, 5]]) * SIGMA, toward, box, SIGMA)
    assert touching.sum() == 0  # 0.95 sigma apart: in contact, not counted
    moved = shell_sums(positions + 3 * SIGMA, toward, box, SIGMA)  # the origin does not matter
    assert moved == pytest.approx(sums)


def test_the_straight_line_extrapolates_a_dilute_hard_sphere_gas_to_its_contact_value():
    # the expected counts of g(r) = 1 + n V(r), V the lens two spheres of radius sigma at r cut (first order in
    # the density), at phi = 0.05: the line over the shells misses g(sigma) by its curvature only
    phi, particles = 0.05, 4000
    box = _box(particles, phi)
    n = particles / box**3

    def g(r):
        return 1 + n * np.pi / 12 * (4 * SIGMA + r) * (2 * SIGMA - r) ** 2

    edges = SIGMA * (1 + BIN_WIDTH * np.arange(BINS + 1))
    counts = [
        0.5 * particles * (particles - 1) / 2 * quad(lambda r: 4 * np.pi * r**2 * g(r), a, b)[0] / box**3
        for a, b in zip(edges[:-1], edges[1:], strict=True)
    ]
    value = contact_values(np.array([counts]), particles, box, SIGMA, 3)[0]
    assert value == pytest.approx(g(SIGMA), abs=1.5e-3)
    assert abs(value - g(SIGMA)) > 1e-5  # the curvature is there; the bound above is its size


def test_snapshots_are_read_whole_and_their_rows_verified(tmp_path):
    rng = np.random.default_rng(1)
    box = _box(200, 0.1)
    positions, velocities = _ideal_gas(rng, 200, box)
    header = "ITEM: ...\n" * 9
    table = np.hstack([positions, velocities])
    rows = "\n".join(" ".join(f"{v:.9g}" for v in row) + " " for row in table)  # a dump's rows end with a space
    for sample in (3, 4):
        (tmp_path / f"snapshot_{sample}.txt").write_text(header + rows + "\n")
    x, v = read_snapshot(tmp_path / "snapshot_3.txt", 200, 3)
    assert x == pytest.approx(positions, rel=1e-8) and v == pytest.approx(velocities, rel=1e-8)
    text = snapshot_rows(tmp_path, 3, 4, 200, box, SIGMA, 3)
    path = tmp_path / "pair_distances.csv"
    path.write_text(" ".join(PAIR_COLUMNS) + "\n" + text.replace("3 ", "1 ", 1).replace("\n4 ", "\n2 ", 1))
    table = read_pair_distances(path, 2)
    assert table.iloc[0, 1:].to_numpy() == pytest.approx(shell_sums(positions, velocities, box, SIGMA).ravel())
    with pytest.raises(ValueError, match="one for each sample 1 .. 3"):
        read_pair_distances(path, 3)
    (tmp_path / "snapshot_3.txt").write_text(header + "\n".join(rows.splitlines()[:-1]) + "\n")
    with pytest.raises(ValueError, match="199 rows of 6, expected 200"):
        read_snapshot(tmp_path / "snapshot_3.txt", 200, 3)
    with pytest.raises(ValueError, match="snapshot_5.txt"):
        snapshot_rows(tmp_path, 4, 5, 200, box, SIGMA, 3)
