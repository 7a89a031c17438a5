"""Part (iv) split into shares (hcs_pipeline.beyond): the bookkeeping of the split."""

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import quad

from hcs_pipeline.analysis.beyond import SHARES, beyond_boltzmann, timestep_series
from hcs_pipeline.analysis.molecular_chaos import (
    chaos_cooling_rate,
    predicted_collision_rate,
    predicted_contact_loss,
    predicted_finite_n,
    predicted_stored_energy,
    predicted_uncounted_loss,
    propagate,
    snapshot_ratios,
)
from hcs_pipeline.config.settings import case_settings, setup_of
from theory import dsmc
from theory.collision import contact_energy_time, oblique_loss_ratio, thermal_speed
from theory.laws import ExactLaw

from factories import valid_config

TIMES = np.array([0.0, 5.0, 10.0, 20.0])
DEM_SHARES = {
    "share_rate": 0.004,
    "share_impact": -0.002,
    "share_realised": 0.003,
    "share_uncounted": -0.001,
    "share_stored": 0.0005,
}
CONTACT_SPLIT = {"share_two_body": 0.0035, "share_three_body": -0.0005}  # of share_realised
SIZE_SHARES = {"share_rate": -0.001, "share_impact": -0.0015}


def _frame(T, columns, err=1e-3):
    out = {"t_over_tauc0": TIMES, "T_over_T0": np.full(len(TIMES), T), "T_over_T0_err": err}
    for column, value in columns.items():
        out[column], out[f"{column}_err"] = np.full(len(TIMES), value), err
    return pd.DataFrame(out)


def _dem(T, flow):
    shares = {**DEM_SHARES, "share_flow": flow}
    ratios = {c: 1.0 for c in ("rate_ratio", "g1_ratio", "g2_ratio", "g3_ratio", "realised_ratio")}
    rebuilt = T * np.exp(-sum(shares.values()))
    contacts = {"contact_in": 1.1, "contact_out": 1.2, **{f"contact_in_g{k}": 1.1 for k in (1, 2, 3, 4)}}
    return _frame(T, {**shares, **CONTACT_SPLIT, **ratios, **contacts, "T_rebuilt_over_T0": rebuilt})


def _size(T):
    return _frame(T, {**SIZE_SHARES, "T_rebuilt_over_T0": T * np.exp(-sum(SIZE_SHARES.values()))})


def test_the_shares_and_remainder_add_up_to_part_iv():
    boltzmann, sized = 0.5, 0.5 * (1 - 0.0025)
    dem = 0.5 * 1.012
    row = beyond_boltzmann("c", _dem(dem, 0.006), _frame(boltzmann, {}), _size(sized), [10.0]).iloc[0]
    assert row["beyond"] == pytest.approx(0.012)
    # the diagnosed shares are measured against the DSMC of the same N, which has them too
    assert row["collision_rate"] == pytest.approx(0.004 - -0.001)
    assert row["impact_speeds"] == pytest.approx(-0.002 - -0.0015)
    assert row["finite_n"] == pytest.approx(-0.0025)
    assert row["sum_of_shares"] == pytest.approx(sum(row[s] for s in SHARES))
    assert row["sum_of_shares"] + row["remainder"] == pytest.approx(row["beyond"], abs=2e-4)  # first order
    assert row["collision_rate_err"] == pytest.approx(np.hypot(1e-3, 1e-3))
    assert row["contact_loss_two_body"] + row["contact_loss_three_body"] == pytest.approx(row["contact_loss"])
    assert row["contact_loss_three_body_err"] == pytest.approx(1e-3)


def test_a_dem_gas_without_defects_has_no_remainder():
    """A DEM gas that is the Boltzmann gas of its N, plus what its diagnostics measured, has remainder 0."""
    sized = 0.49
    flow = 0.01
    shares = sum(DEM_SHARES.values()) + flow
    dem = sized * np.exp(shares - sum(SIZE_SHARES.values()))
    row = beyond_boltzmann("c", _dem(dem, flow), _frame(0.5, {}), _size(sized), [20.0]).iloc[0]
    assert row["remainder"] == pytest.approx(0.0, abs=1e-12)


def test_the_time_step_series_extrapolates_each_share_to_a_zero_step_and_sees_a_slope_where_there_is_one():
    """Three cases that differ only in n_dt: a share linear in 1 / n_dt is extrapolated to its intercept, and
    a share that does not move has no slope; a case that differs in anything else is no member."""
    config = valid_config()
    base = config["cases"][0]
    cases = [{**base, "name": f"n{n}", "steps_per_collision": n} for n in (25, 50, 100)]
    cases.append({**base, "name": "other", "steps_per_collision": 30, "packing_fraction": 0.04})
    config["cases"] = cases
    settings = {c["name"]: case_settings(config, c) for c in cases}
    rows = []
    for c in cases:
        row = {"case": c["name"], "t_over_tauc0": 5.0}
        for q in ("beyond", *SHARES, "remainder"):
            row[q], row[f"{q}_err"] = 0.001, 1e-4
        row["uncounted_loss"] = -0.002 + 0.05 / c["steps_per_collision"]
        # beyond.csv's predictions: the contact loss's, and beyond_predicted, which is no prediction of (iv)
        row["contact_loss_predicted"], row["beyond_predicted"] = 0.004, 0.5
        row["uncounted_loss_predicted"] = -0.001 + 0.03 / c["steps_per_collision"]  # follows the step
        rows.append(row)
    table = timestep_series(pd.DataFrame(rows), settings)
    assert set(table["cases"]) == {"n25, n50, n100"}
    uncounted = table[table["quantity"] == "uncounted_loss"].iloc[0]
    assert uncounted["at_zero_step"] == pytest.approx(-0.002) and uncounted["slope"] == pytest.approx(0.05)
    flat = table[table["quantity"] == "beyond"].iloc[0]
    assert flat["slope"] == pytest.approx(0.0, abs=1e-12) and flat["at_zero_step"] == pytest.approx(0.001)
    predicted = table.set_index("quantity")["predicted"]
    assert predicted["contact_loss"] == pytest.approx(0.004)
    assert predicted["uncounted_loss"] == pytest.approx(-0.001)  # the prediction's own line at dt -> 0
    assert predicted.drop(["contact_loss", "uncounted_loss"]).isna().all()


def test_the_contact_loss_share_is_predicted_from_isolated_collisions_without_the_dem_runs():
    config = valid_config()
    setup = setup_of(case_settings(config, config["cases"][0]))
    ensemble = _dem(1.0, 0.0).assign(a2=0.0, a3=0.0, flow=0.0)  # a gas held at T0
    share = predicted_contact_loss(ensemble, setup)
    flat = np.ones(len(TIMES))
    zeta, beta = chaos_cooling_rate(flat, 0 * flat, 0 * flat, 3, setup.restitution.law(), setup.delta)
    defect = oblique_loss_ratio(setup.T0, setup.material, nodes=6) - 1
    assert defect < -1e-3  # the softer a contact, the more its turning normal spares
    assert share == pytest.approx(propagate(TIMES, zeta, beta, np.full(3, defect)), rel=1e-9)
    dsmc = _frame(1.0, {}).assign(a2=0.0, a3=0.0)
    row = beyond_boltzmann("c", ensemble, dsmc, _size(1.0), [20.0], setup=setup).iloc[0]
    assert row["contact_loss_predicted"] == pytest.approx(share[-1])
    assert row["contact_loss_beyond"] == pytest.approx(row["contact_loss"] - share[-1])
    control = {**config["cases"][0], "restitution": "constant", "epsilon": 0.9}
    control.pop("delta")
    control_setup = setup_of(case_settings(config, control))
    zeta, beta = chaos_cooling_rate(flat, 0 * flat, 0 * flat, 3, control_setup.restitution.law(), control_setup.delta)
    control_defect = oblique_loss_ratio(control_setup.T0, control_setup.material, nodes=6, epsilon=0.9) - 1
    assert control_defect < -1e-3  # LIGGGHTS's constant-restitution contact spares energy when oblique too
    expected = propagate(TIMES, zeta, beta, np.full(3, control_defect))
    assert predicted_contact_loss(ensemble, control_setup) == pytest.approx(expected, rel=1e-9)


def test_the_collision_rate_share_is_predicted_from_the_approaching_pairs_contact_value():
    # g_in(sigma+) 0.8 % below Enskog's g2 is a rate 0.8 % low, propagated like the measured share; its error
    # is the seeds' jackknife; the receding pairs' contact value plays no part
    config = valid_config()
    setup = setup_of(case_settings(config, config["cases"][0]))
    ensemble = _dem(1.0, 0.0).assign(a2=0.0, a3=0.0, flow=0.0, contact_in=setup.g2 * (1 - 0.008))
    share = predicted_collision_rate(ensemble, setup)
    flat = np.ones(len(TIMES))
    zeta, beta = chaos_cooling_rate(flat, 0 * flat, 0 * flat, 3, setup.restitution.law(), setup.delta)
    assert share == pytest.approx(propagate(TIMES, zeta, beta, np.full(3, -0.008)), rel=1e-9)
    assert share[-1] > 0.001  # rarer collisions: a hotter gas
    assert predicted_collision_rate(ensemble.assign(contact_out=2.0), setup) == pytest.approx(share, rel=1e-12)
    assert predicted_collision_rate(ensemble.assign(contact_in=setup.g2), setup) == pytest.approx(0.0, abs=1e-15)
    seeds = [ensemble.assign(contact_in=setup.g2 * (1 - 0.008 + x)) for x in (-0.01, 0.0, 0.004, 0.006)]
    dsmc = _frame(1.0, {}).assign(a2=0.0, a3=0.0)
    row = beyond_boltzmann("c", ensemble, dsmc, _size(1.0), [20.0], setup=setup, runs=seeds).iloc[0]
    assert row["collision_rate_predicted"] == pytest.approx(share[-1])
    slope = share[-1] / -0.008  # the share is linear in the defect: its jackknife error is the seeds' SE times it
    error = row["collision_rate_predicted_err"]
    assert error == pytest.approx(abs(slope) * np.std([-0.01, 0, 0.004, 0.006], ddof=1) / 2)
    assert row["collision_rate_beyond"] == pytest.approx(row["collision_rate"] - share[-1])
    assert row["collision_rate_beyond_err"] == pytest.approx(np.hypot(row["collision_rate_err"], error))
    assert row["contact_value_in"] == pytest.approx(-0.008)
    assert row["contact_value_out"] == pytest.approx(1.2 / setup.g2 - 1)


def test_approaching_pairs_with_molecular_chaos_velocities_imply_chaos_collisions():
    # at contact, the approaching pairs' |g_n| is half-normal with variance v_T^2 in a Maxwell gas: weighted by
    # their contact value g2, they imply Enskog's rate and chaos's impact moments; 3 % faster pairs, 3 % more
    # often and harder impacts (g^k by 1.03^k)
    from math import gamma

    # the gas cools fourfold over the window: each sample is measured in its own thermal speed
    config = valid_config()
    setup = setup_of(case_settings(config, config["cases"][0]))
    T = np.array([1.0, 0.7, 0.45, 0.25])

    def gas(scale):
        moments = {f"contact_in_g{j}": setup.g2 * (scale**2 * 2 * T) ** (j / 2) * gamma((j + 1) / 2) / np.sqrt(np.pi)
                   for j in (1, 2, 3, 4)}  # fmt: skip
        return _dem(1.0, 0.0).assign(T_over_T0=T, a2=0.0, a3=0.0, flow=0.0, **moments)

    ratios = snapshot_ratios(gas(1.0), setup, [20.0])
    for name, values in ratios.items():
        assert values == pytest.approx(1.0, abs=2e-3), name
    faster = snapshot_ratios(gas(1.03), setup, [20.0])
    assert faster["rate_ratio_snapshot"] == pytest.approx(1.03, abs=2e-3)
    for k in (1, 2, 3):
        assert faster[f"g{k}_ratio_snapshot"] == pytest.approx(1.03**k, abs=2e-3)


def test_the_finite_n_share_is_predicted_from_zero_total_momentum_along_the_large_n_dsmc():
    config = valid_config()
    setup = setup_of(case_settings(config, config["cases"][0]))
    dsmc = _frame(1.0, {}).assign(a2=0.0, a3=0.0)  # a gas held at T0
    share = predicted_finite_n(dsmc, setup)
    flat = np.ones(len(TIMES))
    zeta, beta = chaos_cooling_rate(flat, 0 * flat, 0 * flat, 3, setup.restitution.law(), setup.delta)
    defect = (1 + beta[1:]) * np.log(setup.particles / (setup.particles - 1))  # relative velocities' variance
    assert share == pytest.approx(np.expm1(propagate(TIMES, zeta, beta, defect)), rel=1e-9)
    assert (share[1:] < 0).all()  # the N-particle gas cools faster
    ensemble = _dem(1.0, 0.0).assign(a2=0.0, a3=0.0, flow=0.0)
    row = beyond_boltzmann("c", ensemble, dsmc, _size(1.0 - 0.004), [20.0], setup=setup).iloc[0]
    assert row["finite_n_predicted"] == pytest.approx(share[-1])
    assert row["finite_n_beyond"] == pytest.approx(-0.004 - share[-1])
    # the control has its prediction too (beta = 1/2), and it is of first order in 1/N
    control = {**config["cases"][0], "restitution": "constant", "epsilon": 0.9}
    control.pop("delta")
    twice = {**control, "particles": 2 * control["particles"]}
    once, half = (predicted_finite_n(dsmc, setup_of(case_settings(config, c))) for c in (control, twice))
    assert once[1:] == pytest.approx(2 * half[1:], rel=2 / control["particles"])


@pytest.mark.slow
def test_zero_total_momentum_accounts_for_most_of_the_dsmcs_finite_n_effect():
    # The DSMC of N = 100 (2000 seeds) against N = 100000 (4 seeds), delta = 0.3, 3D, at 10 and 20 tau_c(0):
    # measured/predicted was 0.90-1.02 (+- 0.08-0.11) at N = 150 for this gas, 0.82-0.91 in 2D at delta = 0.1
    # and 0.68-0.83 (+- 0.06-0.10) for constant eps = 0.9, 3200 seeds each: the momentum constraint carries
    # most of the N-particle gas's faster cooling, not all of it.  Far from both 0 and twice the prediction.
    config = valid_config()
    case = {**config["cases"][0], "delta": 0.3, "particles": 100}
    setup = setup_of(case_settings(config, case))
    large = dsmc.ensemble(0.3, 20, 100000, range(1, 5), ExactLaw(), sample_interval=2.5)
    small = dsmc.ensemble(0.3, 20, 100, range(1, 2001), ExactLaw(), sample_interval=2.5)
    rows = [4, 8]
    predicted = predicted_finite_n(large, setup)[rows]
    small, large = small.iloc[rows], large.iloc[rows]
    measured = (small["T_over_T0"] / large["T_over_T0"]).to_numpy() - 1
    error = np.hypot(*(f["T_over_T0_err"] / f["T_over_T0"] for f in (small, large))).to_numpy()
    assert (measured < -5 * error).all()
    assert (abs(measured - predicted) < 3 * error + 0.3 * abs(predicted)).all()
    assert (abs(measured - 2 * predicted) > 3 * error).all()


def test_the_uncounted_loss_share_is_predicted_from_isolated_collisions_and_moves_only_with_them():
    """beyond.csv's prediction of the uncounted loss is molecular_chaos.predicted_uncounted_loss of the case's
    isolated collisions, the measured share minus it is uncounted_loss_beyond with both errors; twice the
    pairs' excess doubles the prediction and leaves every measured share as it was."""
    config = valid_config()
    setup = setup_of(case_settings(config, config["cases"][0]))
    ensemble = _dem(1.0, 0.0).assign(a2=0.0, a3=0.0, flow=0.0)  # a gas held at T0
    dsmc = _frame(1.0, {}).assign(a2=0.0, a3=0.0)

    def pairs(excess):
        k = np.arange(8)
        return pd.DataFrame(
            {"T_over_T0": 1.0, "speed": 1.0, "tangential": 0.0, "phase": k, "dt": 1e-7, "rebuilt_loss": 1.0}
        ).assign(engine_loss=1 + excess * (1 + 0.1 * (-1) ** k))

    rows = [
        beyond_boltzmann("c", ensemble, dsmc, _size(1.0), [20.0], setup=setup, pairs=pairs(x)).iloc[0]
        for x in (1e-3, 2e-3)
    ]
    share, share_err = predicted_uncounted_loss(ensemble, setup, pairs(1e-3))
    assert rows[0]["uncounted_loss_predicted"] == pytest.approx(share[-1]) and share[-1] < 0
    assert rows[0]["uncounted_loss_predicted_err"] == pytest.approx(share_err[-1]) and share_err[-1] > 0
    assert rows[0]["uncounted_loss_beyond"] == pytest.approx(rows[0]["uncounted_loss"] - share[-1])
    assert rows[0]["uncounted_loss_beyond_err"] == pytest.approx(np.hypot(rows[0]["uncounted_loss_err"], share_err[-1]))
    assert rows[1]["uncounted_loss_predicted"] == pytest.approx(2 * share[-1])
    assert rows[1][list(SHARES)].equals(rows[0][list(SHARES)])


def test_the_stored_energy_share_is_predicted_from_head_on_contacts_at_chaos_rate():
    """A gas held at T0 (a2 = 0): chaos's collisions, rate nu g e^(-g^2/2) dg in the normal speed, each holding
    int V dt of elastic energy, give u = nu <int V dt> / (3 T0) (a quadrature of its own here), and the share
    run_diagnostics makes of a constant u; the measured fraction of the DEM moves the measured share only."""
    config = valid_config()
    setup = setup_of(case_settings(config, config["cases"][0]))
    ensemble = _dem(1.0, 0.0).assign(a2=0.0, a3=0.0, flow=0.0)
    u, share = predicted_stored_energy(ensemble, setup)
    v_T = float(thermal_speed(setup.T0, setup.material.mass))
    held, _ = quad(lambda g: g * np.exp(-g * g / 2) * contact_energy_time(g * v_T, setup.material), 0, 12)
    assert u == pytest.approx(np.full(len(TIMES), held / setup.tauc0 / (3 * setup.T0)), rel=1e-4)
    flat = np.ones(len(TIMES))
    zeta, beta = chaos_cooling_rate(flat, 0 * flat, 0 * flat, 3, setup.restitution.law(), setup.delta)
    expected = propagate(TIMES, zeta, beta, -(1 + beta[1:]) * u[1:]) - u
    assert share == pytest.approx(expected, rel=1e-9)
    dsmc = _frame(1.0, {}).assign(a2=0.0, a3=0.0)
    rows = [
        beyond_boltzmann("c", ensemble.assign(share_stored=x), dsmc, _size(1.0), [20.0], setup=setup).iloc[0]
        for x in (0.0005, 0.001)
    ]
    assert rows[0]["stored_energy_predicted"] == pytest.approx(share[-1]) == rows[1]["stored_energy_predicted"]
    assert rows[1]["stored_energy_beyond"] - rows[0]["stored_energy_beyond"] == pytest.approx(0.0005)
    control = {**config["cases"][0], "restitution": "constant", "epsilon": 0.9}
    control.pop("delta")
    control_setup = setup_of(case_settings(config, control))
    held, _ = quad(lambda g: g * np.exp(-g * g / 2) * contact_energy_time(g * v_T, setup.material, 0.9), 0, 12)
    u_control = predicted_stored_energy(ensemble, control_setup)[0]
    assert u_control == pytest.approx(np.full(len(TIMES), held / setup.tauc0 / (3 * setup.T0)), rel=1e-4)


def test_the_theory_variant_predicts_the_dem_t_from_the_box_gas_and_the_predicted_shares_alone():
    """unexplained = T_DEM / (the box's Boltzmann gas of the DEM's N times the predicted contact-loss, stored-energy
    and uncounted-loss shares) - 1: the DEM's measured shares do not enter it (its defects moved by a point each
    leave it as it was), its T does (one point more is one point more), and so do the predictions; with the
    collision rate the DEM's contact value predicts, unexplained_structure; a missing prediction counts as 0."""
    config = valid_config()
    setup = setup_of(case_settings(config, config["cases"][0]))
    ensemble = _dem(1.0, 0.0).assign(a2=0.0, a3=0.0, flow=0.0, contact_in=setup.g2 * (1 - 0.008))
    dsmc = _frame(1.0, {}).assign(a2=0.0, a3=0.0)
    box = pd.concat([pd.DataFrame({"seed": s, "t_over_tauc0": TIMES, "share_flow": 0.003}) for s in (1, 2)])
    k = np.arange(8)
    pairs = pd.DataFrame(
        {"T_over_T0": 1.0, "speed": 1.0, "tangential": 0.0, "phase": k, "dt": 1e-7, "rebuilt_loss": 1.0}
    ).assign(engine_loss=1 + 1e-3 * (1 + 0.1 * (-1) ** k))

    def row(ensemble, setup=setup):
        arguments = dict(box=box, setup=setup, pairs=pairs, runs=[ensemble] * 3)
        return beyond_boltzmann("c", ensemble, dsmc, _size(0.99), [20.0], **arguments).iloc[0]

    base = row(ensemble)
    predicted = 0.003 + sum(base[f"{s}_predicted"] for s in ("contact_loss", "stored_energy", "uncounted_loss"))
    assert base["unexplained"] == pytest.approx(1.0 / (0.99 * np.exp(predicted)) - 1, rel=1e-12)
    assert base["unexplained"] != pytest.approx(base["beyond_predicted"], abs=1e-4)  # the predictions are in it
    variance = (1e-3 / 1.0) ** 2 + (1e-3 / 0.99) ** 2 + base["uncounted_loss_predicted_err"] ** 2  # box seeds alike
    assert base["unexplained_err"] == pytest.approx((1 + base["unexplained"]) * np.sqrt(variance), rel=1e-9)
    defects = {c: ensemble[c] + 0.01 for c in ("share_rate", "share_impact", "share_realised", "share_uncounted")}
    assert row(ensemble.assign(**defects))["unexplained"] == pytest.approx(base["unexplained"], rel=1e-12)
    hotter = row(ensemble.assign(T_over_T0=1.01))["unexplained"]  # the predictions move a little with the T path
    assert hotter == pytest.approx((1 + base["unexplained"]) * 1.01 - 1, abs=1e-4)
    assert base["unexplained_structure"] == pytest.approx(
        (1 + base["unexplained"]) * np.exp(-base["collision_rate_predicted"]) - 1, rel=1e-12
    )
    assert base["collision_rate_predicted"] > 1e-3  # rarer collisions: the structure explains a hotter DEM
    control = {**config["cases"][0], "restitution": "constant", "epsilon": 0.9}
    control.pop("delta")
    constant = row(ensemble, setup=setup_of(case_settings(config, control)))
    assert constant["contact_loss_predicted"] > 1e-3 and np.isfinite(constant["unexplained"])
