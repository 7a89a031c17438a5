"""Collisions one by one: the reconstruction from sightings, the energy closure of a real LIGGGHTS run,
and the DSMC zero check of the comparison with molecular chaos."""

import dataclasses
import gzip
import json
import math
from functools import partial

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import solve_ivp

from hcs_pipeline.analysis.molecular_chaos import (
    chaos_cooling_rate,
    chaos_ratios,
    dsmc_diagnostics,
    propagate,
    run_diagnostics,
)
from hcs_pipeline.config.contact import elastic_energy
from hcs_pipeline.config.restitution import Restitution
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.hcs_run import run_hcs
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.engine.isolated_collisions import collide_pairs
from hcs_pipeline.rundata.moments import read_moments
from hcs_pipeline.rundata.rebuilt_collisions import (
    ContactForce,
    collisions,
    contact_stride,
    read_collisions,
    read_dump,
    read_sightings,
    sample_sums,
    sighting_records,
    write_collisions,
)
from theory import dsmc, epsilon_exact, thermal_speed
from theory.collision_quadrature import impact_statistics
from theory.laws import ConstantLaw, ExactLaw
from theory.statistics import standard_error

from factories import valid_config
from paths import IN_HCS


def _setup(**case):
    config = valid_config()
    config["cases"][0].update(case)
    return case_setup({**config, "adaptive_time_step": True}, config["cases"][0])


def _oblique_collision(force, sigma, g, v_t, stride_time, offset):
    """The full two-body motion (relative coordinates in the plane of the motion) of a collision at normal
    impact speed g and tangential speed v_t, sampled every ``stride_time`` from ``offset`` after touching:
    the sightings (time, overlap, approach, tangential) and the exact rebound speed and duration."""

    def rhs(_, y):
        x, z, vx, vz = y
        r = math.hypot(x, z)
        xi = sigma - r
        u = -(x * vx + z * vz) / r  # approach speed d xi / dt
        contact = -force.rho_over_mass * math.sqrt(max(xi, 0.0)) * (xi + force.viscous * u)
        contact -= force.hertz_damping * max(xi, 0.0) ** 0.25 * u
        accel = -contact  # along the outward normal r / |r|
        return [vx, vz, accel * x / r, accel * z / r]

    def separated(_, y):
        return math.hypot(y[0], y[1]) - sigma

    separated.terminal, separated.direction = True, 1
    y0 = [sigma, 0.0, -g, v_t]  # touching, approaching along -x
    sol = solve_ivp(rhs, (0, 1.0), y0, events=separated, rtol=1e-12, atol=1e-18, dense_output=True, max_step=1e-7)
    end = sol.t_events[0][0]
    x, z, vx, vz = sol.y_events[0][0]
    rebound = (x * vx + z * vz) / sigma
    times = np.arange(offset, end, stride_time)
    rows = []
    for t in times:
        x, z, vx, vz = sol.sol(t)
        r = math.hypot(x, z)
        u = -(x * vx + z * vz) / r
        rows.append((t, sigma - r, u, abs(x * vz - z * vx) / r))
    return np.array(rows), rebound, end


@pytest.mark.parametrize("restitution", [None, 0.9])
@pytest.mark.parametrize("v_t", [0.0, 1.5])
def test_an_isolated_collision_is_rebuilt_from_its_sightings(restitution, v_t):
    setup = _setup() if restitution is None else _setup(restitution="constant", epsilon=restitution)
    setup = dataclasses.replace(setup, restitution=Restitution(restitution))
    force, material = ContactForce.of(setup), setup.material
    g = 0.8
    stride_time = 7.3e-7
    sightings, rebound, duration = _oblique_collision(force, material.diameter, g, v_t, stride_time, 3.1e-7)
    assert len(sightings) >= 4
    steps = 10 * np.arange(len(sightings)) + 1000
    table = pd.DataFrame(
        {
            "step": steps,
            "id_lo": 1,
            "id_hi": 2,
            "overlap": sightings[:, 1],
            "approach": sightings[:, 2],
            "tangential": sightings[:, 3],
            "multiple": 0,
        }
    )
    t0 = sightings[0, 0]

    def time_of(step):
        return t0 + (np.asarray(step) - 1000) / 10 * stride_time

    row = collisions(table, time_of, force, material, 10).iloc[0]
    # RK4 with 400 steps per contact from a sighting, against the adaptive ODE solution: measured 6e-8
    # (viscoelastic) and 3e-7 (model hertz, whose damping ~ xi^{1/4} has a cusp at the surface)
    assert row["impact_speed"] == pytest.approx(g, rel=1e-6)
    assert row["rebound_speed"] == pytest.approx(rebound, rel=1e-6)
    assert row["onset"] == pytest.approx(0.0, abs=1e-11)
    assert row["duration"] == pytest.approx(duration, rel=1e-6)
    assert row["energy_lost"] == pytest.approx(0.25 * material.mass * (g**2 - rebound**2), rel=1e-6)
    # an oblique contact rebounds harder than a head-on one: the normal turns during the contact
    if v_t > 0:
        _, head_on, _ = _oblique_collision(force, material.diameter, g, 0.0, stride_time, 3.1e-7)
        assert rebound > head_on * (1 + 1e-4)


def test_a_new_impact_within_a_stride_is_a_new_collision():
    setup = _setup()
    force = ContactForce.of(setup)
    sightings = pd.DataFrame(
        {
            "step": [10, 20, 30, 40],
            "id_lo": 1,
            "id_hi": 2,
            "overlap": [1e-7, 1e-7, 1e-7, 1e-7],
            "approach": [0.5, -0.5, 0.5, -0.5],  # separating, then approaching again at the next sighting
            "tangential": 0.0,
            "multiple": 0,
        }
    )
    table = collisions(sightings, lambda s: np.asarray(s) * 1e-7, force, setup.material, 10)
    assert len(table) == 2 and (table["sightings"] == 2).all()


def _random_sightings(n, seed=3):
    rng = np.random.default_rng(seed)
    return pd.DataFrame(
        {
            "step": 10 * np.arange(n),
            "id_lo": rng.integers(1, 50, n),
            "id_hi": rng.integers(50, 100, n),
            "overlap": rng.random(n) * 1e-6,
            "approach": rng.normal(size=n) / 3,
            "tangential": rng.random(n) * np.pi,
            "multiple": rng.integers(0, 2, n),
        }
    )


def test_the_checkpoint_keeps_sightings_exactly(tmp_path):
    seen = _random_sightings(1000)
    path = tmp_path / "sightings.bin"
    path.write_bytes(sighting_records(seen.iloc[:400]) + sighting_records(seen.iloc[400:]))  # two segments
    back = read_sightings(path)
    pd.testing.assert_frame_equal(back, seen, check_dtype=False)
    doubles = ["overlap", "approach", "tangential"]
    assert (back[doubles].to_numpy() == seen[doubles].to_numpy()).all()  # bit for bit, not to a tolerance


@pytest.mark.fault("run data")
def test_a_cut_sightings_file_is_refused(tmp_path):
    path = tmp_path / "sightings.bin"
    path.write_bytes(sighting_records(_random_sightings(10))[:-3])
    with pytest.raises(ValueError, match="not a whole number"):
        read_sightings(path)


def test_only_contacts_with_a_third_sphere_are_integrated_and_the_others_are_unchanged():
    """A pair with a third sphere gets its damping work along the two-body motion; every other contact keeps
    the two-body (m/4)(g_in^2 - g_out^2), whatever the busy pair's sightings are."""
    setup = _setup()
    force = ContactForce.of(setup)
    rows = []
    for pair, multiple in ((1, 0), (2, 1), (3, 0)):
        for k, (xi, u) in enumerate(((2e-7, 0.4), (4e-7, 0.1), (3e-7, -0.3))):
            rows.append(
                {
                    "step": 10 * (k + 1),
                    "id_lo": pair,
                    "id_hi": 10 + pair,
                    "overlap": xi,
                    "approach": u,
                    "tangential": 0.05,
                    "multiple": multiple,
                }
            )
    sightings = pd.DataFrame(rows)
    table = collisions(sightings, lambda s: np.asarray(s) * 1e-7, force, setup.material, 10)
    two_body = 0.25 * setup.material.mass * (table["impact_speed"] ** 2 - table["rebound_speed"] ** 2)
    alone = table["multiple"] == 0
    assert len(table) == 3 and alone.sum() == 2
    assert (table["energy_lost"][alone] == two_body[alone]).all()
    assert table["energy_lost"][~alone].iloc[0] != pytest.approx(two_body[~alone].iloc[0], rel=1e-6)


def test_the_stride_sees_the_shortest_contact_several_times():
    setup = _setup()
    assert contact_stride(setup) == math.floor(setup.steps_per_collision / 5)
    assert setup.steps_per_collision / contact_stride(setup) >= 5


def _closure(run_dir, setup, initial):
    moments = read_moments(run_dir / "moments.txt", setup, initial)
    table = read_collisions(run_dir / "collisions.csv.gz", setup)
    sums = sample_sums(table, setup)
    m = setup.material.mass
    v_T0 = math.sqrt(2 * setup.T0 / m)
    kinetic = 0.5 * m * np.concatenate([[initial["sum_v2"]], moments["sum_v2"].to_numpy()])
    stored = np.concatenate([[0.0], elastic_energy(setup.material, moments["overlap_moment"].to_numpy())])
    dissipated = kinetic[0] - kinetic - stored
    counted = np.cumsum(sums["energy_removed"].to_numpy()) * m * v_T0**2
    t = np.arange(len(kinetic)) * setup.sample_time
    onset, end = table["onset"].to_numpy(), (table["onset"] + table["duration"]).to_numpy()
    in_progress = np.array([((onset <= tk) & (end > tk)).sum() for tk in t])
    open_loss = np.array([table["energy_lost"].to_numpy()[(onset <= tk) & (end > tk)].sum() for tk in t])
    return moments, table, dissipated, counted, in_progress, open_loss, stored


@pytest.mark.liggghts
def test_counted_collisions_account_for_the_energy_lost(tmp_path):
    """The closure check: energy lost by the whole gas (kinetic energy drop minus the elastic energy in
    contacts, both reduced inside LIGGGHTS) against the sum of the losses of the collisions rebuilt one
    by one from the contact dumps.  The collisions that started count in full, so the two differ at a
    sample's end by the unfinished part of the contacts then in progress: at least 0, at most their
    whole losses.  The slack is what the data say they cannot know: the overlap histogram's 0.4 % on
    the stored energy, and for contacts with a third sphere the difference between their damping work
    and the two-body (m/4)(g_in^2 - g_out^2).  Nothing here is fitted."""
    setup = _setup(particles=600, t_max=4)
    make_initial_state(setup, 5, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    run_hcs(IN_HCS, setup, tmp_path / "initial.data", initial, tmp_path / "moments.txt", tmp_path / "log")
    moments, table, dissipated, counted, in_progress, open_loss, stored = _closure(tmp_path, setup, initial)
    assert len(table) > 500
    # the rebuilt contacts are the contacts LIGGGHTS counts at every sample's end
    assert in_progress[1:].tolist() == moments["contact_pairs"].astype(int).tolist()
    multiple = table["multiple"].to_numpy() > 0
    two_body = 0.25 * setup.material.mass * (table["impact_speed"] ** 2 - table["rebound_speed"] ** 2).to_numpy()
    unknown = np.abs(table["energy_lost"].to_numpy() - two_body) * multiple
    onset = table["onset"].to_numpy()
    t = np.arange(len(counted)) * setup.sample_time
    slack = 0.004 * stored + np.array([unknown[onset <= tk].sum() for tk in t])
    gap = counted - dissipated
    assert np.all(gap >= -slack), gap / table["energy_lost"].mean()
    assert np.all(gap <= open_loss + slack), (gap - open_loss) / table["energy_lost"].mean()
    assert (table["sightings"] >= 2).all()


def _pooled(runs, dim, law, delta, particles):
    """Seed means and standard errors of the pooled ratios over all samples."""
    values = []
    for r in runs:
        ratios = chaos_ratios(r.samples, particles, dim, law, delta)
        w = ratios["predicted"].to_numpy()
        values.append(
            [
                np.average(ratios[c], weights=w) - 1
                for c in ("rate_ratio", "g1_ratio", "g2_ratio", "g3_ratio", "loss_ratio")
            ]
        )
    values = np.array(values)
    return values.mean(axis=0), values.std(axis=0, ddof=1) / math.sqrt(len(values))


@pytest.mark.parametrize("law, delta, dim", [(ExactLaw(), 0.3, 3), (ExactLaw(), 0.3, 2), (ConstantLaw(0.8), 0.0, 3)])
def test_dsmc_counts_its_collisions_as_molecular_chaos_predicts(law, delta, dim):
    """The zero check: the DSMC samples the Boltzmann equation's collisions exactly, so its counted
    collision frequency, impact moments and loss per collision, compared by the same code as the DEM's,
    must equal the molecular-chaos values (from each sample's T, a2, a3) within their errors."""
    N = 20000
    runs = [dsmc.run(delta, 10.0, N, seed, law, dim=dim) for seed in range(1, 9)]
    mean, err = _pooled(runs, dim, law, delta, N)
    assert np.all(err < 0.003)  # 8 x 10^5 collisions resolve a 0.3 % defect
    assert np.all(np.abs(mean) < 4 * err), (mean, err)


@pytest.mark.parametrize("dim", [2, 3])
def test_the_energy_balance_of_the_dsmc_closes(dim):
    """The closure share's zero check: a DSMC removes exactly what its collisions' losses sum to, so the
    energy lost (from T) over the counted losses is 1, interval by interval; this also checks the units."""
    r = dsmc.run(0.3, 5.0, 2000, 1, ExactLaw(), dim=dim)
    gas = r.samples.assign(flow=0.0, contact_energy_fraction=0.0, binary_loss=r.samples["energy_removed"])
    gas = gas.assign(energy_removed_multiple=0.0, binary_loss_multiple=0.0)
    out = run_diagnostics(gas, 2000, dim, ExactLaw(), 0.3)
    assert np.abs(out["share_uncounted"]).max() < 1e-12


@pytest.mark.slow
def test_the_diagnostics_see_what_a_small_n_does():
    """The zero check at a DEM's N: a Boltzmann gas of 50 particles cools faster than the large-N gas (its
    partners' velocities are correlated by the zero total momentum), and its collision counts see it:
    the rebuilt T of the small gas is the large gas's T.  This is why the DEM's shares are measured
    against the DSMC of the same N (beyond.py)."""
    law, delta, N = ExactLaw(), 0.3, 50
    small = dsmc.ensemble(
        delta, 10.0, N, range(1, 601), law, derived=partial(dsmc_diagnostics, particles=N, dim=3, law=law, delta=delta)
    ).iloc[-1]
    large = dsmc.ensemble(delta, 10.0, 20000, range(1, 5), law).iloc[-1]

    def against_large(column):
        ratio = small[column] / large["T_over_T0"]
        relative = (small[f"{column}_err"] / small[column], large["T_over_T0_err"] / large["T_over_T0"])
        return ratio - 1, ratio * math.hypot(*relative)

    finite_n, finite_n_err = against_large("T_over_T0")
    rebuilt, rebuilt_err = against_large("T_rebuilt_over_T0")
    assert finite_n < -4 * finite_n_err, (finite_n, finite_n_err)
    assert abs(rebuilt) < 3 * rebuilt_err and rebuilt_err < 0.5 * abs(finite_n), (rebuilt, rebuilt_err)


def test_molecular_chaos_statistics_of_a_maxwell_gas():
    s = impact_statistics(0.0, law=ConstantLaw(0.9))
    # flux-weighted normal speed g e^{-g^2/2}: <g> = sqrt(pi/2), <g^2> = 2, <g^3> = 3 sqrt(pi/2)
    assert s["rate"] == pytest.approx(1.0, rel=1e-12)
    assert s["g1"] == pytest.approx(math.sqrt(math.pi / 2), rel=1e-12)
    assert s["g2"] == pytest.approx(2.0, rel=1e-12)
    assert s["g3"] == pytest.approx(3 * math.sqrt(math.pi / 2), rel=1e-12)
    assert s["loss"] == pytest.approx(2 * (1 - 0.81), rel=1e-12)
    # the collision frequency of a Sonine gas: 1 - a2/16 to first order (Goldshtein & Shapiro 1995)
    a2 = 1e-3
    assert (impact_statistics(a2)["rate"] - 1) / a2 == pytest.approx(-1 / 16, rel=1e-3)


def test_propagation_of_a_constant_defect_in_haffs_law():
    # Haff: d ln T/dt = -zeta0 sqrt(T) (1 + D); with beta = 1/2 the linear response to D is exact to O(D^2)
    t = np.linspace(0, 20, 81)
    zeta0, D = 0.2, 1e-4
    T = (1 + zeta0 * t / 2) ** -2
    T_d = (1 + zeta0 * (1 + D) * t / 2) ** -2
    y = propagate(t, zeta0 * np.sqrt(T), np.full_like(t, 0.5), np.full(len(t) - 1, D))
    assert y == pytest.approx(np.log(T_d / T), rel=1e-3, abs=1e-12)


def _chaos_counts(t, T, law, particles):
    """Per-interval collision sums of a gas whose collisions are molecular chaos's at T (a2 = a3 = 0),
    with the interval's values the mean of those at its two ends."""
    stats = [impact_statistics(0.0, law=law) for _ in T]
    per = {
        "rate": np.array([s["rate"] for s in stats]) * np.sqrt(T),
        **{f"g{k}": np.array([s[f"g{k}"] for s in stats]) * T ** (k / 2) for k in (1, 2, 3)},
        "loss": 0.25 * T * np.array([s["loss"] for s in stats]),
    }
    mean = {k: 0.5 * (v[1:] + v[:-1]) for k, v in per.items()}
    n = 0.5 * particles * mean["rate"] * np.diff(t)
    sums = {"collisions": n, **{f"sum_g{k}": n * mean[f"g{k}"] for k in (1, 2, 3)}, "energy_removed": n * mean["loss"]}
    sums["binary_loss"] = sums["energy_removed"]
    sums["energy_removed_multiple"] = sums["binary_loss_multiple"] = np.zeros_like(n)
    return {k: np.concatenate([[0.0], v]) for k, v in sums.items()}


def test_energy_held_in_flow_and_contacts_is_rebuilt():
    """A Haff gas whose collisions are exactly molecular chaos's at its thermal temperature T (1 - f), but
    which holds a fraction f of its kinetic energy in flow and u in contacts (both growing from 0): the
    held energy escapes dissipation, so the gas cools more slowly than the Boltzmann gas, by far more
    than f + u as it accumulates.  The rebuilt T must be the Boltzmann gas's, to second order in f, u."""
    law, particles, f0, u0 = ConstantLaw(0.9), 1000, 0.02, 0.004
    zeta0 = chaos_cooling_rate([1.0], [0.0], [0.0], 3, law, 0.0)[0][0]
    flow = lambda t: f0 * (1 - np.exp(-t / 3))  # noqa: E731
    stored = lambda t: u0 * (1 - np.exp(-t))  # noqa: E731

    def energy(t, y):  # ln of the total energy (kinetic plus stored) over its initial value
        T = np.exp(y[0]) / (1 + stored(t))
        return [-zeta0 * np.sqrt(T * (1 - flow(t))) * (1 - flow(t)) / (1 + stored(t))]

    t = np.linspace(0, 100, 401)
    E = np.exp(solve_ivp(energy, (0, 100), [0.0], t_eval=t, rtol=1e-11, atol=1e-13).y[0])
    T = E / (1 + stored(t))
    ts = pd.DataFrame(
        {
            "t_over_tauc0": t,
            "T_over_T0": T,
            "a2": 0.0,
            "a3": 0.0,
            "flow": flow(t),
            "contact_energy_fraction": stored(t),
            **_chaos_counts(t, T * (1 - flow(t)), law, particles),
        }
    )
    out = run_diagnostics(ts, particles, 3, law, 0.0)
    boltzmann = (1 + zeta0 * t / 2) ** -2
    assert T[-1] / boltzmann[-1] - 1 > 2 * (f0 + u0)  # the effect accumulates beyond the held fraction
    assert np.abs(out["rate_ratio"][1:] - 1).max() < 1e-12 and np.abs(out["loss_ratio"][1:] - 1).max() < 1e-12
    assert np.abs(out["T_rebuilt_over_T0"] / boltzmann - 1).max() < (f0 + u0) ** 2


@pytest.mark.parametrize("busy_ratio", [0.99, 1.05])
def test_the_contacts_with_a_third_sphere_move_only_the_three_body_part_of_the_contact_loss_share(busy_ratio):
    """The split of the contact-loss share can fail: a Haff gas of molecular chaos's collisions whose contacts
    without a third sphere lose 0.99 times what head-on collisions at their speeds would (oblique contacts
    spare some damping), and 3 % of whose head-on loss is in contacts with a third sphere, losing
    ``busy_ratio`` times it.  The two-body part is the propagated defect of -1 % whatever those do; the
    three-body part is 0 when they lose as the others do, and the propagated 3 % of (busy_ratio - 0.99)
    when they lose more; the two parts add up to the share."""
    law, particles = ConstantLaw(0.9), 1000
    zeta0 = chaos_cooling_rate([1.0], [0.0], [0.0], 3, law, 0.0)[0][0]
    t = np.linspace(0, 40, 161)
    T = (1 + zeta0 * t / 2) ** -2
    counts = _chaos_counts(t, T, law, particles)
    busy = 0.03 * counts["binary_loss"]
    removed_busy = busy_ratio * busy
    counts.update(energy_removed=removed_busy + 0.99 * (counts["binary_loss"] - busy))
    counts.update(energy_removed_multiple=removed_busy, binary_loss_multiple=busy)
    ts = pd.DataFrame(
        {"t_over_tauc0": t, "T_over_T0": T, "a2": 0.0, "a3": 0.0, "flow": 0.0, "contact_energy_fraction": 0.0}
    ).assign(**counts)
    out = run_diagnostics(ts, particles, 3, law, 0.0)
    zeta, beta = chaos_cooling_rate(T, np.zeros_like(T), np.zeros_like(T), 3, law, 0.0)
    defect = np.full(len(t) - 1, 1.0)
    assert out["share_two_body"].to_numpy() == pytest.approx(propagate(t, zeta, beta, -0.01 * defect), rel=1e-9)
    three_body = propagate(t, zeta, beta, 0.03 * (busy_ratio - 0.99) * defect)
    assert out["share_three_body"].to_numpy() == pytest.approx(three_body, rel=1e-9, abs=1e-15)
    assert (abs(out["share_three_body"].iloc[-1]) > 1e-3) == (busy_ratio > 0.99)
    total = (out["share_two_body"] + out["share_three_body"]).to_numpy()
    assert out["share_realised"].to_numpy() == pytest.approx(total, abs=1e-15)


@pytest.mark.parametrize("excess", [0.0, 2e-3])
def test_the_uncounted_share_sees_an_excess_loss_and_not_the_contacts_in_progress(excess):
    """A Haff gas of 1000 spheres sampled so coarsely that an interval holds 25 collisions (as a late interval
    of the delta = 0.3 case does), whose counted losses scatter as their number does, and a random part of
    whose counted loss (up to 8 %: the contacts in progress at the interval's end, counted whole at their
    onset) is lost only in the next interval; the gas loses ``excess`` more than its counted collisions.  The
    uncounted share is the propagated excess (-0.262 % of T at 60 tau_c(0)) to 1e-4, and 0 without one: over
    seeds 0-4 it is off by -0.4e-4 to -0.6e-4 (the contacts in progress correlate with the interval's energy
    drop); the mean of the intervals' ratios of lost to counted losses puts -0.20 % to -0.29 % of T in it
    without any excess."""
    law, particles, dim = ConstantLaw(0.9), 1000, 3
    rng = np.random.default_rng(7)
    zeta0 = chaos_cooling_rate([1.0], [0.0], [0.0], dim, law, 0.0)[0][0]
    t = np.linspace(0, 60, 2401)
    energy, counted, lost, held = [dim * particles / 4], [], [], 0.0
    for dt in np.diff(t):
        expected = zeta0 * (4 * energy[-1] / (dim * particles)) ** 0.5 * energy[-1] * dt
        counted.append(expected * rng.poisson(25) / 25)
        in_progress = rng.uniform(0, 0.08) * counted[-1]
        lost.append((1 + excess) * counted[-1] - in_progress + held)
        held = in_progress
        energy.append(energy[-1] - lost[-1])
    T = np.array(energy) * 4 / (dim * particles)
    counts = {**_chaos_counts(t, T, law, particles), "energy_removed": np.concatenate([[0.0], counted])}
    ts = pd.DataFrame({"t_over_tauc0": t, "T_over_T0": T, "a2": 0.0, "a3": 0.0, "flow": 0.0, **counts})
    out = run_diagnostics(ts.assign(contact_energy_fraction=0.0), particles, dim, law, 0.0)
    zeta, beta = chaos_cooling_rate(T, np.zeros_like(T), np.zeros_like(T), dim, law, 0.0)
    expected_share = propagate(t, zeta, beta, np.full(len(t) - 1, excess))
    assert out["share_uncounted"].iloc[-1] == pytest.approx(expected_share[-1], abs=1e-4)
    naive = propagate(t, zeta, beta, np.array(lost) / np.array(counted) - 1 - excess)
    assert naive[-1] < -1.5e-3  # the estimator this test guards against: biased by the contacts in progress


def _dump_text(snapshots, digits, trailing=""):
    """A text dump (LIGGGHTS's and LAMMPS's layout) of ``snapshots`` ({step: rows})."""
    parts = []
    for step, rows in snapshots.items():
        parts.append(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ENTRIES\n{len(rows)}\nITEM: BOX BOUNDS pp pp pp\n")
        parts.append("0 1\n0 1\n0 1\nITEM: ENTRIES c_a[1] c_a[2] c_a[3]\n")
        parts.extend(" ".join(f"{x:.{digits}g}" for x in row) + trailing + "\n" for row in rows)
    return "".join(parts)


@pytest.mark.parametrize("digits, trailing", [(10, ""), (17, " ")])  # LIGGGHTS's contacts, LAMMPS's atoms
def test_a_dump_is_read_to_the_doubles_python_reads_step_by_step(tmp_path, digits, trailing):
    rng = np.random.default_rng(digits)
    snapshots = {
        10 * k: rng.normal(size=(int(rng.integers(0, 5)), 3)) * 10.0 ** rng.integers(-9, 3, size=(1, 3))
        for k in range(200)
    }
    path = tmp_path / "contacts.txt"
    path.write_text(_dump_text(snapshots, digits, trailing))
    steps, values = read_dump(path, 3)
    tokens = [row.split() for k, rows in snapshots.items() for row in _dump_text({k: rows}, digits).splitlines()[9:]]
    assert values.tolist() == [[float(t) for t in row] for row in tokens]
    assert steps.tolist() == [k for k, rows in snapshots.items() for _ in rows]
    (tmp_path / "empty.txt").write_text(_dump_text({0: np.empty((0, 3))}, digits))
    assert read_dump(tmp_path / "empty.txt", 3)[1].shape == (0, 3)
    lines = _dump_text(snapshots, digits).splitlines()
    for cut in (lines[:-1], [*lines[:-1], lines[-1].rsplit(" ", 1)[0]]):  # its last row gone, or a number of it
        path.write_text("\n".join(cut) + "\n")
        with pytest.raises(ValueError, match="contacts.txt: "):
            read_dump(path, 3)


@pytest.mark.liggghts
def test_a_liggghts_collision_loses_more_than_the_law_and_its_rebuild_gives_the_law(tmp_path):
    # the uncounted-loss share of the gas (#29): is the time step's bias in the dynamics or in the bookkeeping?
    # Head-on collisions at delta = 0.3, g = v_T(0), their onsets at 24 phases across a dump stride
    # (engine.isolated_collisions; the phases are fixed, so the numbers are the same on every run). Measured,
    # mean and standard error over the phases, at n_dt = 50 and 100: the engine loses (1.07 +- 0.20)e-3 and
    # (0.53 +- 0.07)e-3 more than the exact law (ratio 0.49 +- 0.11), the rebuilt loss is the law's to
    # (-0.07 +- 0.16)e-3 and (0.14 +- 0.08)e-3, so the rebuild misses (1.14 +- 0.34)e-3 and (0.39 +- 0.14)e-3 of
    # the engine's loss. It integrates the exact law from the first and last sightings to the surface: the excess
    # of a contact's first and last steps stays out of the counted loss, and the DEM's T carries it. (The
    # rebuild's own part grows as dt falls, so what it misses falls faster than the engine's excess:
    # test_isolated_collisions measures order 1.5 over the gas's speeds.)
    excess, missed = {}, {}
    for n_dt in (50, 100):
        config = valid_config()
        case = {**config["cases"][0], "delta": 0.3, "particles": 1200, "packing_fraction": 0.05}
        setup = case_setup({**config, "adaptive_time_step": True}, {**case, "steps_per_collision": n_dt})
        g = float(thermal_speed(setup.T0, setup.material.mass))
        law = 0.25 * setup.material.mass * g**2 * (1 - float(epsilon_exact(g, setup.material)) ** 2)
        pairs = collide_pairs(IN_HCS, setup, 1.0, tmp_path / f"ndt{n_dt}", speeds=(1.0,), tangential=(0.0,))
        engine, rebuilt = pairs["engine_loss"] / law - 1, pairs["rebuilt_loss"] / law - 1
        excess[n_dt] = engine.mean(), standard_error(engine)
        assert engine.mean() > 3 * standard_error(engine)  # the engine loses more than the law
        # the rebuild gives the law, not the engine's loss: it keeps less than a third of the excess
        assert abs(rebuilt.mean()) < engine.mean() / 3
        missed[n_dt] = (engine - rebuilt).mean(), standard_error(engine - rebuilt)
    # what the rebuild misses: 3.4 standard errors at n_dt = 50; at 100 (2.8) the 24 phases do not resolve it,
    # the 648 pairs of test_isolated_collisions do
    assert missed[50][0] > 3 * missed[50][1]
    (coarse, coarse_err), (fine, fine_err) = excess[50], excess[100]
    ratio = fine / coarse
    assert abs(ratio - 0.5) < 2 * ratio * math.hypot(coarse_err / coarse, fine_err / fine)  # first order in dt


def test_collisions_are_written_as_pandas_writes_them_and_byte_for_byte_again(tmp_path):
    # write_collisions formats a row at a time: the text of pandas's to_csv, whatever the magnitudes
    rng = np.random.default_rng(3)
    table = pd.DataFrame(
        {
            "onset": np.concatenate([[0.0, 1e-7, 0.1, 123456.789012345], rng.exponential(1e-3, 46)]),
            "impact_speed": rng.lognormal(0.0, 2.0, 50),
            "sightings": rng.integers(1, 10**12, 50),
            "multiple": rng.integers(0, 2, 50),
        }
    )
    first, second = tmp_path / "a.csv.gz", tmp_path / "b.csv.gz"
    write_collisions(table, first)
    write_collisions(table, second)
    assert first.read_bytes() == second.read_bytes()
    assert gzip.decompress(first.read_bytes()).decode() == table.to_csv(index=False, float_format="%.10g")
