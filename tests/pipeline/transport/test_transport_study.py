"""The transport study's bookkeeping (hcs_pipeline.transport_study): run sets, windows, seeds, the k -> 0 line
and Table I beside each measurement; on samples made to hold a known coefficient, and on one small real run."""

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.transport.study import EXACT_ELASTIC, coefficients, run_set, run_sets
from theory.collision import delta_prime_reduced
from theory.dsmc_space import elastic_units, mean_free_path
from theory.laws import ExactLaw
from theory.transport import reduced_coefficient
from theory.transport_quadrature import first_sonine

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
    "modes": ["shear", "heat"],
    "gases": [{"name": "elastic", "delta": 0.0}, {"name": "visco", "delta": 0.2}],
}


def _samples(mode, k_lambda, delta, value, rng, seeds=3):
    """Samples whose constitutive ratio is value * (1 + 0.1 (k lambda)^2), with noise per seed."""
    t = np.arange(0, 12.5, 0.5)
    T = np.exp(-0.05 * t) if delta else np.ones_like(t)
    k = k_lambda / mean_free_path(3)
    eta_unit, kappa_unit = elastic_units(3)
    frames = []
    for seed in range(1, seeds + 1):
        true = value * (1 + 0.1 * k_lambda**2) + rng.normal(0, 0.01)
        frame = {"t_over_tauc0": t, "T_over_T0": T, "seed": seed, "k": k}
        frame["delta_prime"] = delta_prime_reduced(delta, T)
        if mode == "shear":
            frame |= {"shear": 0.2 * np.exp(-0.03 * t), "density": 0.0, "temperature": 0.0, "conduction": 0.0}
            frame["heat_flux"] = 0.0
            frame["stress"] = -true * eta_unit * np.sqrt(T) * k * frame["shear"]
        else:
            theta = 0.2 * np.exp(-0.05 * t)
            frame |= {"shear": 0.0, "stress": 0.0, "temperature": theta, "density": theta}  # n_k/n = -T_k/T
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
    assert set(limits["exact_elastic"]) == {EXACT_ELASTIC["eta"], EXACT_ELASTIC["kappa_heat_mode"]}


def test_a_real_run_set_has_the_columns_the_table_reads():
    samples = run_set(TRANSPORT, 0.2, "heat", 0.5, 0.2)
    assert sorted(samples["seed"].unique()) == [1, 2, 3]
    table = coefficients({("visco", "heat", 0.5, 0.2): samples}, {**TRANSPORT, "k_lambda": [0.5]} | {"modes": ["heat"]})
    assert np.isfinite(table["measured"]).all() and (table["seeds"] == 3).all()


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
