"""The transport study's bookkeeping (hcs_pipeline.transport_study): run sets, windows, seeds, the k -> 0 line
and Table I beside each measurement; on samples made to hold a known coefficient, and on one small real run."""

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.transport.study import coefficients, run_set, run_sets, run_settings
from theory.collision import delta_prime_reduced
from theory.dsmc_space import elastic_units, mean_free_path
from theory.laws import ExactLaw
from theory.transport import reduced_coefficient
from theory.transport_quadrature import first_sonine, first_sonine_zeta_at

TRANSPORT = {
    "dimension": 3,
    "particles": 20000,
    "seeds": 3,
    "amplitude": 0.2,
    "k_lambda": [0.3, 0.5],
    "t_max": 12.0,
    "start": 2.0,
    "window": 5.0,
    "cells_per_mfp": 4,
    "step": 0.1,
    "polarization": "linear",
    "modes": ["shear", "heat"],
    "gases": [{"name": "elastic", "delta": 0.0}, {"name": "visco", "delta": 0.2}],
}


def _samples(mode, k_lambda, delta, value, rng, seeds=3, dim=3):
    """Samples whose constitutive ratio is value * (1 + 0.1 (k lambda)^2), with noise per seed."""
    t = np.arange(0, 12.5, 0.5)
    T = np.exp(-0.05 * t) if delta else np.ones_like(t)
    k = k_lambda / mean_free_path(dim)
    eta_unit, kappa_unit = elastic_units(dim)
    frames = []
    for seed in range(1, seeds + 1):
        true = value * (1 + 0.1 * k_lambda**2) + rng.normal(0, 0.01)
        frame = {"t_over_tauc0": t, "T_over_T0": T, "seed": seed, "k": k}
        frame["delta_prime"] = delta_prime_reduced(delta, T)
        if mode == "shear":
            frame |= {"shear": 0.2 * np.exp(-0.03 * t), "density": 0.0, "temperature": 0.0, "conduction": 0.0}
            frame["heat_flux"] = 0.0
            frame["stress"] = -true * eta_unit * np.sqrt(T) * k * frame["shear"]
            frame["cell_stress"], frame["viscous_drive"] = frame["stress"], k * frame["shear"]  # no heating wave
        else:
            theta = 0.2 * np.exp(-0.05 * t)
            frame |= {"shear": 0.0, "stress": 0.0, "temperature": theta, "density": theta}  # n_k/n = -T_k/T
            frame |= {"cell_stress": 0.0, "viscous_drive": 0.0}
            frame["conduction"] = theta  # to first order
            frame["heat_flux"] = true * kappa_unit * np.sqrt(T) * k * theta * T / 2
        frames.append(pd.DataFrame(frame))
    return pd.concat(frames, ignore_index=True)


def test_run_sets_cover_every_gas_mode_and_k_and_the_half_amplitude_shear():
    sets = run_sets(TRANSPORT)
    assert len(sets) == 2 * (2 * 2 + 1)
    assert ("visco", "shear", 0.3, 0.1) in sets and ("elastic", "heat", 0.5, 0.2) in sets


def test_coefficients_recover_a_known_ratio_its_k_limit_and_table_I():
    rng = np.random.default_rng(3)
    samples = {
        (gas["name"], mode, kl, TRANSPORT["amplitude"]): _samples(mode, kl, gas["delta"], 1.05, rng)
        for gas in TRANSPORT["gases"]
        for mode in ("shear", "heat")
        for kl in (0.3, 0.5)
    }
    table = coefficients(samples, TRANSPORT)
    limits = table[table["k_lambda"] == 0]
    # elastic: one window; the cooling gas: windows of 5 tau_c from t = 2 (2-7, 7-12)
    assert sorted(limits.groupby("gas").size().to_dict().items()) == [("elastic", 2), ("visco", 4)]
    # the line in (k lambda)^2 through 1.05 (1 + 0.1 x) returns 1.05 at x = 0, within the seeds' noise
    assert np.abs(limits["measured"] - 1.05).max() < 4 * limits["measured_err"].max()
    visco = limits[(limits["gas"] == "visco") & (limits["coefficient"] == "eta")].iloc[0]
    assert visco["table_I"] == pytest.approx(float(reduced_coefficient("eta", visco["delta_prime"])))
    heat = limits[(limits["gas"] == "visco") & (limits["coefficient"] == "kappa_heat_mode")].iloc[0]
    kappa, mu = (reduced_coefficient(c, heat["delta_prime"]) for c in ("kappa", "mu"))
    assert heat["density_over_temperature_gradient"] == pytest.approx(-1.0)
    assert heat["table_I"] == pytest.approx(float(kappa - mu))
    # beside Table I, the first-Sonine equations without the delta' expansion, for the gas's own law
    assert visco["first_sonine"] == pytest.approx(float(first_sonine("eta", visco["delta_prime"], ExactLaw())))
    kappa, mu = (first_sonine(c, heat["delta_prime"], ExactLaw()) for c in ("kappa", "mu"))
    assert heat["first_sonine"] == pytest.approx(float(kappa - mu))
    assert table["delta_truncation"].to_numpy() == pytest.approx((table["table_I"] - table["first_sonine"]).to_numpy())
    elastic = limits[limits["gas"] == "elastic"]
    assert elastic["first_sonine"].to_numpy() == pytest.approx(1.0, abs=1e-8)
    # the exact Boltzmann values of elastic hard spheres (Pekeris & Alterman's 1.016034, 1.025218)
    assert sorted(limits["exact_elastic"].round(6).unique()) == [1.016034, 1.025218]


def test_a_2d_gas_beside_a_3d_one_is_measured_against_the_2d_column():
    rng = np.random.default_rng(5)
    transport = {**TRANSPORT, "gases": [*TRANSPORT["gases"], {"name": "disks", "delta": 0.2, "dimension": 2}]}
    assert run_settings(transport, "disks")["dimension"] == 2 and run_settings(transport, "visco")["dimension"] == 3
    samples = {
        (gas["name"], mode, kl, TRANSPORT["amplitude"]): _samples(
            mode, kl, gas["delta"], 1.05, rng, dim=gas.get("dimension", 3)
        )
        for gas in transport["gases"]
        for mode in ("shear", "heat")
        for kl in (0.3, 0.5)
    }
    limits = coefficients(samples, transport).query("k_lambda == 0")
    assert limits.groupby("gas")["dimension"].unique().map(list).to_dict() == {
        "disks": [2],
        "elastic": [3],
        "visco": [3],
    }
    assert np.abs(limits["measured"] - 1.05).max() < 4 * limits["measured_err"].max()  # the 2D units too
    disks = limits[(limits["gas"] == "disks") & (limits["coefficient"] == "eta")].iloc[0]
    assert disks["table_I"] == pytest.approx(float(reduced_coefficient("eta", disks["delta_prime"], 2)))
    assert disks["table_I"] != pytest.approx(float(reduced_coefficient("eta", disks["delta_prime"], 3)), abs=1e-3)
    sonine = first_sonine("eta", disks["delta_prime"], ExactLaw(), 2)
    assert disks["first_sonine"] == pytest.approx(float(sonine))
    # the exact Boltzmann values of elastic hard disks (theory.chapman_enskog: 1.021970, 1.029722)
    assert sorted(limits.loc[limits["gas"] == "disks", "exact_elastic"].round(6).unique()) == [1.02197, 1.029722]


def test_a_real_run_set_has_the_columns_the_table_reads():
    samples = run_set(run_settings(TRANSPORT, "visco"), 0.2, "heat", 0.5, 0.2)
    assert sorted(samples["seed"].unique()) == [1, 2, 3]
    table = coefficients({("visco", "heat", 0.5, 0.2): samples}, {**TRANSPORT, "k_lambda": [0.5]} | {"modes": ["heat"]})
    assert np.isfinite(table["measured"]).all() and (table["seeds"] == 3).all()


def test_a_circular_shear_wave_runs_in_the_3d_gases_and_a_linear_one_in_the_2d_gases():
    transport = {
        **TRANSPORT,
        "polarization": "circular",
        "gases": [*TRANSPORT["gases"], {"name": "disks", "delta": 0.2, "dimension": 2}],
    }
    assert run_settings(transport, "visco")["polarization"] == "circular"
    assert run_settings(transport, "disks")["polarization"] == "linear"
    spheres = run_set(run_settings(transport, "visco"), 0.2, "shear", 0.5, 0.2)
    flat = run_set(run_settings(transport, "disks"), 0.2, "shear", 0.5, 0.2)
    assert "shear_z" in spheres and "shear_z" not in flat
    assert spheres["shear_z"].iloc[0] == pytest.approx(0.2, abs=0.05)  # u_z = U cos kx at the start
    samples = {("visco", "shear", 0.5, 0.2): spheres}
    table = coefficients(samples, {**transport, "k_lambda": [0.5], "modes": ["shear"], "gases": TRANSPORT["gases"]})
    assert np.isfinite(table["measured"]).all() and (table["measured_err"] > 0).all()


def test_a_liggghts_row_stands_beside_the_dsmc_at_its_k_lambda_and_delta_prime():
    rng = np.random.default_rng(4)
    samples = {("visco", "shear", kl, 0.2): _samples("shear", kl, 0.2, 1.05, rng) for kl in (0.3, 0.5)}
    dsmc = coefficients(samples, TRANSPORT)
    windows = dsmc[(dsmc["k_lambda"] == 0.3) & (dsmc["amplitude"] == 0.2)].sort_values("delta_prime")
    between = float(windows["delta_prime"].mean())
    row = {"method": "LIGGGHTS", "gas": "visco", "delta": 0.2, "mode": "shear", "coefficient": "eta", "t_start": 3.0}
    row |= {"t_end": 9.0, "measured": 1.1, "measured_err": 0.02, "seeds": 4, "packing_fraction": 0.05}
    row |= {"enskog_factor": 1.07, "density_over_temperature_gradient": np.nan, "chi2_per_dof": np.nan}
    rows = [
        {**row, "amplitude": 0.4, "k_lambda": 0.3, "delta_prime": between},
        {**row, "amplitude": 0.4, "k_lambda": 0.5, "delta_prime": 2 * windows["delta_prime"].max()},  # beyond
        {**row, "amplitude": 0.4, "k_lambda": 0.4, "delta_prime": between},  # no DSMC at this k lambda
    ]
    table = coefficients(samples, {**TRANSPORT, "dem": {"amplitude": 0.4}}, rows)
    dem = table[table["method"] == "LIGGGHTS"].set_index("k_lambda")
    expected = np.interp(between, windows["delta_prime"], windows["measured"])
    assert dem.loc[0.3, "dsmc_same_k"] == pytest.approx(expected)
    assert dem.loc[0.3, "dem_minus_dsmc"] == pytest.approx(1.1 - expected)
    z = (1.1 - expected) / np.hypot(0.02, np.interp(between, windows["delta_prime"], windows["measured_err"]))
    assert dem.loc[0.3, "dem_minus_dsmc_z"] == pytest.approx(z)
    assert np.isnan(dem.loc[0.5, "dsmc_same_k"]) and np.isnan(dem.loc[0.4, "dsmc_same_k"])
    # three k lambda of the LIGGGHTS rows at the main amplitude give their own k -> 0 line
    assert ((table["method"] == "LIGGGHTS") & (table["k_lambda"] == 0)).sum() == 1
    assert dem.loc[0.3, "table_I"] == pytest.approx(float(reduced_coefficient("eta", between)))


def test_the_density_mode_gives_kappa_and_mu_rows_over_the_whole_run():
    t = np.arange(0, 12.5, 0.5)
    T = np.exp(-0.05 * t)
    _, kappa_unit = elastic_units(3)
    frames = []
    for seed in (1, 2, 3):
        conduction, density = -0.15 * np.sin(0.1 * t + seed), -0.25 * np.cos(0.1 * t + seed)
        flux = (1.3 * conduction + 0.45 * -density) * 0.3 / mean_free_path(3) * (T / 2) * kappa_unit * np.sqrt(T)
        frame = {"t_over_tauc0": t, "T_over_T0": T, "seed": seed, "k": 0.3 / mean_free_path(3), "shear": 0.0}
        frame |= {"stress": 0.0, "temperature": conduction, "conduction": conduction, "density": density}
        frame |= {"heat_flux": flux, "delta_prime": delta_prime_reduced(0.2, T)}
        frames.append(pd.DataFrame(frame))
    transport = {**TRANSPORT, "modes": ["density"], "k_lambda": [0.3]}
    table = coefficients({("visco", "density", 0.3, 0.2): pd.concat(frames)}, transport)
    assert sorted(table["coefficient"]) == ["kappa", "mu"]
    assert list(table["t_start"]) == [2.0, 2.0] and list(table["t_end"]) == [12.0, 12.0]  # one window, not 5 long
    by_name = table.set_index("coefficient")
    assert by_name.loc["kappa", "measured"] == pytest.approx(1.3) and by_name.loc["mu", "measured"] == pytest.approx(
        0.45
    )
    dp = by_name.loc["mu", "delta_prime"]
    assert by_name.loc["mu", "table_I"] == pytest.approx(float(reduced_coefficient("mu", dp)))
    assert by_name.loc["mu", "first_sonine"] == pytest.approx(float(first_sonine("mu", dp, ExactLaw())))
    assert by_name.loc["mu", "exact_elastic"] == 0.0 and by_name.loc["mu", "first_sonine_elastic"] == 0.0


@pytest.mark.parametrize("dim", [3, 2])
def test_the_cooling_mode_recovers_a_known_cooling_coefficient_against_table_Is_fourth_row(dim):
    # theta^(-1/2) = 1 + zeta~ s / (2 u) is a gas cooling at the constant zeta~ = zeta eta0/(nT), u = eta0/(nT tau_c)
    zeta, unit = 0.02, 2 * elastic_units(dim)[0]
    t = np.arange(0, 12.5, 0.5)
    frames = []
    for seed in (1, 2, 3):
        theta = (1 + zeta * (1 + 0.01 * seed) * t / (2 * unit)) ** -2
        frames.append(pd.DataFrame({"t_over_tauc0": t, "T_over_T0": theta, "a2": 0.01, "seed": seed}))
    samples = pd.concat(frames, ignore_index=True)
    samples["delta_prime"] = delta_prime_reduced(0.2, samples["T_over_T0"])
    transport = {**TRANSPORT, "dimension": dim, "modes": ["cooling"]}
    assert run_sets(transport) == [("visco", "cooling", 0.0, 0.0)]  # none for the elastic gas
    table = coefficients({("visco", "cooling", 0.0, 0.0): samples}, transport)
    assert list(table["coefficient"]) == ["zeta", "zeta"] and (table["k_lambda"] == 0).all()  # windows 2-7, 7-12
    assert table["measured"].to_numpy() == pytest.approx(zeta * 1.02, rel=1e-12)
    assert table["measured_err"].to_numpy() == pytest.approx(zeta * 0.01 / np.sqrt(3), rel=1e-9)  # over the seeds
    row = table.iloc[0]
    assert row["table_I"] == pytest.approx(float(reduced_coefficient("zeta", row["delta_prime"], dim)))
    assert row["first_sonine"] == pytest.approx(float(first_sonine("zeta", row["delta_prime"], ExactLaw(), dim)))
    at_a2 = first_sonine_zeta_at(row["delta_prime"], 0.01, ExactLaw(), dim)
    assert row["first_sonine_measured_a2"] == pytest.approx(at_a2) and row["exact_elastic"] == 0.0


@pytest.mark.slow
def test_the_homogeneous_dsmc_cools_as_the_first_sonine_theory_at_its_own_a2():
    # 20000 particles, 3 seeds, delta = 0.2, windows 2-7 and 7-12 tau_c(0): the DSMC's zeta eta0/(nT) within
    # 3 standard errors and 1 % of the first-Sonine value at its measured a2 (what lies beyond: a3 and higher)
    settings = run_settings({**TRANSPORT, "particles": 20000}, "visco")
    samples = run_set(settings, 0.2, "cooling", 0.0, 0.0)
    table = coefficients({("visco", "cooling", 0.0, 0.0): samples}, {**TRANSPORT, "modes": ["cooling"]})
    gap = table["measured"] - table["first_sonine_measured_a2"]
    assert (abs(gap) < 3 * table["measured_err"]).all() and (abs(gap) < 0.01 * table["measured"]).all()
    assert (table["measured_err"] < 0.01 * table["measured"]).all()
