"""The shear wave in LIGGGHTS (hcs_pipeline.shear_wave): the box, what in.shear_wave reduces, the checks on
its output, and the decay fit on waves made to hold a known viscosity."""

import math

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.config.wave_box import shear_wave
from hcs_pipeline.engine.shear_wave_run import FIELD, _initial_state, read_field, read_runs, read_wave, run_wave
from hcs_pipeline.rundata.tables import write_table
from hcs_pipeline.transport.shear_wave_fit import decay_fit
from hcs_pipeline.transport.study import dem_rows
from theory.coefficients import C1
from theory.collision import delta_prime
from theory.dsmc_space import mean_free_path
from theory.laws import ConstantLaw, ExactLaw
from theory.transport import cooling_equivalent_restitution, enskog_viscosity_factor, eta0

from paths import ROOT

SETTINGS = {
    "material": {"youngs_modulus": 1e9, "poisson_ratio": 0.3, "density": 2500.0, "diameter": 1e-3},
    "initial_thermal_speed": 1.0,
    "g_max_over_thermal_speed": 5.0,
    "steps_per_collision": 50,
    "sampling_interval": 0.25,
    "dem": {"packing_fraction": 0.05, "particles": 500, "t_max": 2.0, "start": 0.5, "window": 1.5},
}


def test_the_box_is_one_wavelength_of_the_enskog_gas_at_its_packing_fraction():
    wave = shear_wave(SETTINGS, "g", 0.1, 0.5, 0.3)
    setup = wave.case
    lam = mean_free_path(3) * wave.thermal_speed * setup.tauc0  # <|v|> tau_c(0), tau_c(0) with g2
    assert wave.k * lam == pytest.approx(0.5)
    volume = math.prod(wave.lengths)
    assert 500 * math.pi * setup.material.diameter**3 / 6 / volume == pytest.approx(0.05)
    assert setup.delta == pytest.approx(0.1) and not setup.adaptive
    assert shear_wave(SETTINGS, "e", 0.0, 0.5, 0.3).case.material.A == 0.0  # elastic Hertz spheres


def test_enskogs_factor_is_the_dilute_one_at_low_density_and_adds_the_collisional_transfer():
    assert enskog_viscosity_factor(1e-6) == pytest.approx(1.0, abs=1e-5)
    assert enskog_viscosity_factor(1e-6, restitution=0.6) == pytest.approx(1.0, abs=1e-5)
    # with Carnahan-Starling's g2 = 1 + 2.5 phi + 4.5 phi^2: 1/g2 + 3.2 phi + 2.56 phi^2 g2 + (768/25 pi) phi^2 g2
    # is 1 + 0.7 phi + (1.75 + 2.56 + 768/25 pi) phi^2 + O(phi^3)
    phi = 1e-4
    expansion = 1 + 0.7 * phi + (1.75 + 2.56 + 768 / (25 * math.pi)) * phi**2
    assert enskog_viscosity_factor(phi) == pytest.approx(expansion, rel=1e-9)
    with pytest.raises(ValueError, match="packing_fraction"):
        enskog_viscosity_factor(1.2)
    with pytest.raises(ValueError, match="restitution"):
        enskog_viscosity_factor(0.05, restitution=1.1)
    # dissipation weakens the density corrections: Garzo & Dufty's factor at phi = 0.05 falls with alpha
    factors = [enskog_viscosity_factor(0.05, restitution=a) for a in (1.0, 0.9, 0.8, 0.7)]
    assert np.all(np.diff(factors) < 0) and factors[-1] > 1


def test_the_cooling_equivalent_restitution_of_a_law():
    assert cooling_equivalent_restitution(0.2, ConstantLaw(0.8)) == pytest.approx(0.8, rel=1e-9)
    # to first order, 1 - epsilon = C1 delta' g^(1/5), and <g^(1/5)> over u e^-u du (u = g^2/2) is
    # 2^(1/10) Gamma(2.1): 1 - alpha = C1 2^(1/10) Gamma(2.1) delta'
    small = 1e-5
    assert (1 - cooling_equivalent_restitution(small)) / small == pytest.approx(C1 * 2**0.1 * math.gamma(2.1), rel=1e-4)
    # the exact law at delta' = 0.3 against a direct quadrature over g
    g = np.linspace(1e-6, 12, 200001)
    eps = ExactLaw().epsilon(0.3 * g**0.2)
    weight = g**3 * np.exp(-(g**2) / 2)
    direct = np.sqrt(1 - np.trapezoid((1 - eps**2) * weight, g) / np.trapezoid(weight, g))
    assert cooling_equivalent_restitution(0.3) == pytest.approx(direct, rel=1e-6)


def _wave_text(wave, amplitude, drift=0.0, rows=None):
    setup = wave.case
    n = setup.particles
    steps = np.arange(setup.samples + 1) * setup.sample_every
    a = amplitude(steps * setup.dt / setup.tauc0) * wave.thermal_speed
    v2 = 3 * setup.T0 / setup.material.mass * n + n * a**2 / 2
    table = pd.DataFrame(
        {"step": steps, "sum_vx": drift, "sum_vy": 0.0, "sum_vz": 0.0, "sum_v2": v2, "sum_wave_sin": n * a / 2}
    )
    table["sum_wave_cos"] = 0.0
    text = table.to_csv(sep=" ", index=False)
    return text if rows is None else "\n".join(text.splitlines()[: rows + 1])


def test_the_wave_table_removes_the_waves_energy_from_the_temperature():
    wave = shear_wave(SETTINGS, "g", 0.1, 0.5, 0.3)
    table = read_wave(_wave_text(wave, lambda t: 0.3 * np.exp(-t)), wave)
    assert table["T_over_T0"].to_numpy() == pytest.approx(1.0, rel=1e-12)
    assert table["amplitude"].to_numpy() == pytest.approx(0.3 * np.exp(-table["t_over_tauc0"].to_numpy()))


@pytest.mark.fault("run data")
@pytest.mark.parametrize(
    "damage, message",
    [
        (lambda w: _wave_text(w, lambda t: 0.3 + 0 * t, rows=4), "expected 9 samples"),
        (lambda w: _wave_text(w, lambda t: 0.3 + 0 * t, drift=1e-3), "momentum per particle drifted"),
        (lambda w: _wave_text(w, lambda t: 0.3 + 0 * t).replace("sum_wave_cos", "other"), "columns"),
        (lambda w: _wave_text(w, lambda t: 0.3 + 0 * t)[:-8], "no empty field"),
    ],
    ids=["cut", "momentum drift", "columns", "cut line"],
)
def test_a_damaged_wave_table_is_refused(damage, message):
    wave = shear_wave(SETTINGS, "g", 0.1, 0.5, 0.3)
    with pytest.raises(ValueError, match=message):
        read_wave(damage(wave), wave)


def _decaying_runs(wave, eta_star, seeds, noise, rng):
    """Seeds' tables of a wave that decays at eta_star E eta0(T) k^2 / (m n) along a Haff-like T(t)."""
    setup = wave.case
    t = np.arange(setup.samples + 1) * setup.sample_every * setup.dt / setup.tauc0
    T = 1 / (1 + 0.05 * t) ** 2
    rate = wave.enskog_factor(T) * eta0(T * setup.T0, setup.material) * wave.k**2 / (setup.material.mass * setup.n)
    s = np.concatenate([[0.0], np.cumsum(np.diff(t) * setup.tauc0 * (rate[1:] + rate[:-1]) / 2)])
    runs = []
    for seed in range(seeds):
        a = wave.amplitude * np.exp(-eta_star * s) + rng.normal(0, noise, len(t))
        runs.append(pd.DataFrame({"t_over_tauc0": t, "T_over_T0": T, "amplitude": a, "seed": seed}))
    return runs


def test_the_decay_fit_returns_the_viscosity_the_wave_decays_with():
    settings = {**SETTINGS, "dem": {**SETTINGS["dem"], "t_max": 20.0}}
    wave = shear_wave(settings, "g", 0.1, 0.5, 0.3)
    exact = _decaying_runs(wave, 1.07, 3, 0.0, np.random.default_rng(1))
    value, error, dp = decay_fit(exact, wave, (2, 20))
    assert value == pytest.approx(1.07, rel=1e-9) and error < 1e-9
    mean_T = exact[0]["T_over_T0"][exact[0]["t_over_tauc0"].between(2, 20)].mean()
    assert dp == pytest.approx(float(delta_prime(wave.case.material, mean_T * wave.case.T0)))
    # noisy seeds: the jackknife error covers the scatter of the fits (40 ensembles of 8 seeds)
    rng = np.random.default_rng(2)
    z = [
        (lambda v, e, _: (v - 1.07) / e)(*decay_fit(_decaying_runs(wave, 1.07, 8, 0.01, rng), wave, (2, 20)))
        for _ in range(40)
    ]
    assert abs(np.mean(z)) < 0.6 and 0.6 < np.std(z) < 1.5


def test_the_rows_have_one_window_for_an_elastic_gas_and_windows_along_the_cooling():
    settings = {**SETTINGS, "dem": {**SETTINGS["dem"], "t_max": 8.0, "start": 2.0, "window": 3.0}}
    rng = np.random.default_rng(3)
    for delta, windows in ((0.0, [(2.0, 8.0)]), (0.1, [(2.0, 5.0), (5.0, 8.0)])):
        wave = shear_wave(settings, "g", delta, 0.5, 0.3)
        rows = dem_rows(_decaying_runs(wave, 1.0, 3, 0.003, rng), wave, "g", delta, settings["dem"])
        assert [(r["t_start"], r["t_end"]) for r in rows] == windows
        assert all(r["method"] == "LIGGGHTS" for r in rows)
        # E at each window's mean T: elastic, 1.074 throughout; the dissipative gas's below, rising as it cools
        factors = [r["enskog_factor"] for r in rows]
        assert factors == pytest.approx(
            [wave.enskog_factor(1 / (1 + 0.05 * (a + b) / 2) ** 2)[0] for a, b in windows], rel=2e-3
        )
        if delta == 0:
            assert factors == pytest.approx([enskog_viscosity_factor(0.05, wave.case.g2)])
        else:
            assert factors[0] < factors[1] < enskog_viscosity_factor(0.05, wave.case.g2)


@pytest.mark.liggghts
def test_liggghts_reduces_the_wave_as_the_initial_state_holds_it(tmp_path):
    wave = shear_wave(SETTINGS, "g", 0.1, 0.5, 0.3)
    output = tmp_path / "seed3.csv"
    run_wave(ROOT / "liggghts_inputs" / "in.shear_wave", wave, 3, output)
    table = pd.read_csv(output)
    assert len(table) == wave.case.samples + 1 and (table["seed"] == 3).all()
    assert not any(p.name.startswith(".") for p in tmp_path.iterdir())  # the scratch folder is gone
    # the same state, read back from the data file it was written to
    _initial_state(wave, 3, tmp_path / "initial.data")
    lines = (tmp_path / "initial.data").read_text().splitlines()
    start = lines.index("Atoms") + 2
    atoms = np.array([line.split() for line in lines[start : start + 500]], dtype=float)
    first = lines.index("Velocities") + 2
    velocities = np.array([line.split() for line in lines[first : first + 500]], dtype=float)
    x, vy = atoms[:, 4], velocities[:, 2]
    v_T = wave.thermal_speed
    assert table["amplitude"][0] == pytest.approx(2 * np.sum(vy * np.sin(wave.k * x)) / 500 / v_T, rel=1e-10)
    assert table["amplitude_cos"][0] == pytest.approx(2 * np.sum(vy * np.cos(wave.k * x)) / 500 / v_T, abs=1e-12)
    assert 0.25 < table["amplitude"][0] < 0.35  # U = 0.3 and the thermal noise of 500 particles
    assert table["T_over_T0"].iloc[-1] < table["T_over_T0"][0]  # the gas cools


def _field_text(wave, snapshots, counts=None):
    """field.txt as fix ave/spatial writes it: a header, then per snapshot its step and bins^2 rows."""
    setup, bins = wave.case, FIELD["bins"]
    counts = np.full(bins * bins, setup.particles / bins**2) if counts is None else counts
    lines = ["# Spatial-averaged data", "# Timestep Number-of-bins", "# Bin Coord1 Coord2 Ncount vx vy vz"]
    for i in range(1, snapshots + 1):
        lines.append(f"{i * FIELD['every'] * setup.sample_every} {bins * bins}")
        lines += [f"  {b + 1} 0.1 0.1 {c:g} 0.01 {0.02 * wave.thermal_speed:g} -0.01" for b, c in enumerate(counts)]
    return "\n".join(lines) + "\n"


@pytest.mark.fault("run data")
def test_the_field_snapshots_are_read_on_the_runs_grid_and_a_damaged_file_is_refused():
    wave = shear_wave({**SETTINGS, "dem": {**SETTINGS["dem"], "t_max": 10.0}}, "g", 0.1, 0.5, 0.3)
    bins = FIELD["bins"]
    field = read_field(_field_text(wave, 2), wave)
    assert len(field) == 2 * bins**2 and field["uy"].to_numpy() == pytest.approx(0.02, rel=1e-5)
    assert sorted(set(field["t_over_tauc0"].round(9))) == pytest.approx([5.0, 10.0], rel=2e-3)
    assert set(zip(field["ix"], field["iy"], strict=True)) == {(i, j) for i in range(bins) for j in range(bins)}
    with pytest.raises(ValueError, match="expected 2 snapshots"):
        read_field(_field_text(wave, 1), wave)
    with pytest.raises(ValueError, match="expected step"):
        read_field(_field_text(wave, 2).replace(f"\n{FIELD['every'] * wave.case.sample_every} ", "\n7 "), wave)
    one_short = np.full(bins * bins, wave.case.particles / bins**2)
    one_short[0] -= 1
    with pytest.raises(ValueError, match="not N"):
        read_field(_field_text(wave, 2, one_short), wave)


@pytest.mark.liggghts
def test_liggghts_coarse_grains_the_flow_that_holds_the_wave(tmp_path):
    wave = shear_wave({**SETTINGS, "dem": {**SETTINGS["dem"], "t_max": 5.0}}, "g", 0.1, 0.5, 0.3)
    run_wave(ROOT / "liggghts_inputs" / "in.shear_wave", wave, 3, tmp_path / "seed3.csv", field=tmp_path / "f.csv")
    table, field = pd.read_csv(tmp_path / "seed3.csv"), pd.read_csv(tmp_path / "f.csv")
    assert len(field) == FIELD["bins"] ** 2 and (field["seed"] == 3).all()
    weight = field["count"] / wave.case.particles
    # momentum is zero: the pencils' means weighted by their counts add up to it
    assert [float((weight * field[u]).sum()) for u in ("ux", "uy", "uz")] == pytest.approx([0, 0, 0], abs=1e-5)
    # and they hold the wave the run reduced over the same samples, the pencils' width aside (seed 3: 0.142
    # against 0.139)
    bins, x = FIELD["bins"], (field["ix"] + 0.5) / FIELD["bins"]
    sinc = np.sin(np.pi / bins) / (np.pi / bins)
    mode = 2 * float((weight * field["uy"] * np.sin(2 * np.pi * x)).sum()) / sinc
    reduced = table["amplitude"].iloc[-FIELD["repeat"] :].mean()
    assert mode == pytest.approx(reduced, abs=0.03), (mode, reduced)


@pytest.mark.fault("run data")
def test_a_seeds_table_copied_to_another_seed_is_refused(tmp_path):
    wave = shear_wave({**SETTINGS, "dem": {**SETTINGS["dem"], "t_max": 8.0}}, "g", 0.1, 0.5, 0.3)
    runs = _decaying_runs(wave, 1.0, 2, 0.0, np.random.default_rng(5))
    for seed, run in zip((1, 2), runs, strict=True):
        write_table(run.assign(seed=seed), tmp_path / f"seed{seed}.csv", [])
    assert len(read_runs([tmp_path / "seed1.csv", tmp_path / "seed2.csv"], [1, 2])) == 2
    for name in ("seed2.csv", "seed2.csv.origin.json"):  # the table with its stamp
        (tmp_path / name).write_text((tmp_path / name.replace("seed2", "seed1")).read_text())
    with pytest.raises(ValueError, match="seed2.csv: holds the run of seed \\[1\\], expected 2"):
        read_runs([tmp_path / "seed1.csv", tmp_path / "seed2.csv"], [1, 2])


@pytest.mark.fault("run data")
def test_a_wave_lost_in_the_noise_is_refused_not_fitted():
    wave = shear_wave({**SETTINGS, "dem": {**SETTINGS["dem"], "t_max": 8.0}}, "g", 0.1, 0.5, 0.3)
    runs = [
        run.assign(amplitude=run["amplitude"] - 0.31)
        for run in _decaying_runs(wave, 1.0, 2, 0.0, np.random.default_rng(6))
    ]
    with pytest.raises(ValueError, match="lost in the noise"):
        decay_fit(runs, wave, (2.0, 8.0))
