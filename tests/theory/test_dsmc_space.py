"""The space-resolved DSMC (theory.dsmc_space) on elastic hard spheres, where the answers are known.

- the elastic first-Sonine units from theory.transport;
- a uniform gas cools as the homogeneous DSMC does (same collision kernel, cells of the mean density);
- the collisions between partners at different x transfer momentum as the square of the cell width, the
  cell-size error of Alexander, Garcia & Alder (their coefficient, 16 / 45 pi, is 14 % above the one measured);
- a shear wave gives the exact Boltzmann viscosity of hard spheres, 1.016034 times the first-Sonine value
  (Chapman & Cowling, The Mathematical Theory of Non-Uniform Gases, 3rd ed., sec. 10.21), at k lambda -> 0;
- a heat wave at uniform pressure gives the exact conductivity, 1.025218 times the first-Sonine value;
- each mode starts with its first-Sonine Navier-Stokes flux;
- the viscosity has converged in the time step at the study's step, and a step of one collision time shows;
- the density mode starts as a density wave at uniform T, and its fit tells kappa from mu.
"""

import numpy as np
import pandas as pd
import pytest

from theory import dsmc, dsmc_space
from theory.laws import ConstantLaw, ExactLaw

from cores import on_cores

ELASTIC = ConstantLaw(1.0)
#: Exact Boltzmann viscosity and conductivity of elastic hard spheres over their first Sonine approximations
#: (Chapman & Cowling).
EXACT_OVER_FIRST_SONINE_ETA = 1.016034
EXACT_OVER_FIRST_SONINE_KAPPA = 1.025218


def test_elastic_units_are_the_first_sonine_coefficients_in_collision_units():
    # eta0 / (n m v_T^2 tau_c) = (5/4) T / (m v_T^2) = 5/8 in 3D, 1/2 in 2D; kappa0 / (n v_T^2 tau_c) =
    # (75/16) T / (m v_T^2) = 75/32 in 3D, 2 in 2D (theory.transport's closed forms with tau_c of theory.hcs)
    assert dsmc_space.elastic_units(3) == pytest.approx((5 / 8, 75 / 32), rel=1e-12)
    assert dsmc_space.elastic_units(2) == pytest.approx((1 / 2, 2.0), rel=1e-12)
    assert dsmc_space.mean_free_path(3) == pytest.approx(2 / np.sqrt(np.pi))


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"mode": "sound"}, "mode"),
        ({"k_lambda": 0.0}, "k_lambda"),
        ({"k_lambda": 3.0}, "k_lambda"),
        ({"amplitude": -0.1}, "amplitude"),
        ({"particles": 100}, "particles"),
        ({"particles": 2e5}, "particles"),
        ({"cells_per_mfp": 0}, "cells_per_mfp"),
        ({"dim": 1}, "dim"),
        ({"polarization": "elliptic"}, "polarization"),
        ({"polarization": "circular", "mode": "heat"}, "polarization"),
        ({"polarization": "circular", "dim": 2}, "polarization"),
        ({"harmonics": (0, 1)}, "harmonics"),
        ({"harmonics": (2, 1)}, "harmonics"),
        ({"harmonics": (1, 1)}, "harmonics"),
        ({"harmonics": (1.0,)}, "harmonics"),
        ({"harmonics": ()}, "harmonics"),
        ({"harmonics": (1, 17)}, "harmonics"),
        ({"harmonics": (1, 2), "mode": "density"}, "harmonics"),
        ({"harmonics": (1, 2), "mode": "heat"}, "harmonics"),
        ({"harmonics": (1, 7)}, "harmonics"),  # 7 k_lambda = 2.1 > 2
    ],
)
def test_bad_arguments_name_the_field(kwargs, field):
    args = {"mode": "shear", "k_lambda": 0.3, "amplitude": 0.1, "particles": 20000, "seed": 1, "law": ELASTIC}
    with pytest.raises(ValueError, match=field):
        dsmc_space.run(**{**args, **kwargs}, t_max=1.0)


def test_a_uniform_gas_cools_as_the_homogeneous_dsmc():
    # delta = 0.3, exact law, a shear mode too weak to matter (its heating is U^2 / 4 = 2.5e-5 of T0):
    # T/T0 after 10 tau_c(0) against theory.dsmc with the same N, 6 seeds each
    particles, seeds, t_max = 20000, range(6), 10.0
    space = [
        dsmc_space.run("shear", 1.0, 0.01, particles, s, ExactLaw(), t_max, delta=0.3).samples["T_over_T0"].iloc[-1]
        for s in seeds
    ]
    homogeneous = dsmc.ensemble(0.3, t_max, particles, [100 + s for s in seeds], ExactLaw(), sample_interval=t_max)
    mean, err = np.mean(space), np.std(space, ddof=1) / np.sqrt(len(space))
    difference = mean - homogeneous["T_over_T0"].iloc[-1]
    assert abs(difference) < 4 * np.hypot(err, homogeneous["T_over_T0_err"].iloc[-1]), (mean, difference, err)
    assert mean < 0.5  # it did cool: Haff-like decay to about 0.43 T0


def _steady_transfer(cells_per_mfp, seed):
    """One shear run: its momentum balance (the mode's change, the kinetic flux's part, the counted
    collisional transfer) and the transfer over the kinetic part from 5 tau_c on, after the start."""
    run = dsmc_space.run(
        "shear", 0.3, 0.25, 200000, seed, ELASTIC, 12.0, cells_per_mfp=cells_per_mfp, sample_interval=0.1
    )
    s = run.samples
    t, stress = s["t_over_tauc0"].to_numpy(), s["stress"].to_numpy()
    kinetic = run.k * np.concatenate([[0.0], np.cumsum(0.5 * (stress[1:] + stress[:-1]) * np.diff(t))])
    transfer = s["shear_transfer"].to_numpy()
    change = s["shear"].iloc[-1] - s["shear"].iloc[0]
    steady = t >= 5.0
    ratio = (transfer[-1] - transfer[steady][0]) / (kinetic[-1] - kinetic[steady][0])
    return change, kinetic[-1] + transfer[-1], ratio, run.cell_width / dsmc_space.mean_free_path(3)


def test_collisions_across_a_cell_transfer_momentum_as_the_cell_width_squared():
    # The mode's change is the kinetic flux's (trapezoids over samples 0.1 tau_c apart) plus the counted
    # collisional transfer (closes to 1e-4), and the transfer over the kinetic flux grows as (dx / lambda)^2.
    # Measured 0.097 +- 0.003 at dx = lambda and 0.023 +- 0.004 at lambda / 2: 0.86 of Alexander, Garcia &
    # Alder's (16 / 45 pi)(dx / lambda)^2, a 14 % difference recorded here and left open (at the study's
    # lambda / 8 either is 0.15-0.18 % of eta). From t = 0 the old start (no flux) had hidden it: 0.1117.
    per_size = []
    for cells_per_mfp in (1, 2):
        runs = on_cores(_steady_transfer, [(cells_per_mfp, seed) for seed in range(3)])
        for change, balance, _, _ in runs:
            assert balance == pytest.approx(change, rel=1e-3), (change, balance)
        coefficient = [ratio / width**2 for _, _, ratio, width in runs]
        per_size.append((np.mean(coefficient), np.std(coefficient, ddof=1) / np.sqrt(len(coefficient))))
    (wide, wide_err), (narrow, narrow_err) = per_size
    assert abs(wide - narrow) < 3 * np.hypot(wide_err, narrow_err), per_size
    assert wide > 10 * wide_err  # a transfer there to measure


def _conducted_transfer(cells_per_mfp, seed):
    """One heat-mode run from 5 tau_c on: the energy mode's change by the counted collisional transfer over
    its change by the particles' flight (-k times the kinetic heat flux's mode, integrated), and dx / lambda."""
    run = dsmc_space.run(
        "heat", 0.3, 0.25, 200000, seed, ELASTIC, 12.0, cells_per_mfp=cells_per_mfp, sample_interval=0.1
    )
    s = run.samples[run.samples["t_over_tauc0"] >= 5.0]
    t, flux = s["t_over_tauc0"].to_numpy(), s["heat_flux"].to_numpy()
    streamed = -run.k * np.sum(0.5 * (flux[1:] + flux[:-1]) * np.diff(t))
    transfer = s["energy_transfer"].iloc[-1] - s["energy_transfer"].iloc[0]
    return transfer / streamed, run.cell_width / dsmc_space.mean_free_path(3)


def test_collisions_across_a_cell_conduct_heat_as_alexander_garcia_alder_say():
    # The energy counterpart of the shear test: in a heat mode the collisional transfer across a cell adds
    # to the conduction, as (32 / 225 pi)(dx / lambda)^2 of kappa (Alexander, Garcia & Alder 1998).
    # Measured 0.039 +- 0.005 at dx = lambda and 0.052 +- 0.008 at lambda / 2 (3 seeds each), against 0.0453.
    coefficients = []
    for cells_per_mfp in (1, 2):
        runs = on_cores(_conducted_transfer, [(cells_per_mfp, seed) for seed in range(3)])
        c = [ratio / width**2 for ratio, width in runs]
        coefficients.append((np.mean(c), np.std(c, ddof=1) / np.sqrt(len(c))))
    (wide, wide_err), (narrow, narrow_err) = coefficients
    assert abs(wide - narrow) < 3 * np.hypot(wide_err, narrow_err), coefficients
    weights = np.array([wide_err, narrow_err]) ** -2
    pooled = np.average([wide, narrow], weights=weights)
    pooled_err = weights.sum() ** -0.5
    assert pooled > 5 * pooled_err  # the transfer adds to the conduction, and is resolved
    assert abs(pooled - 32 / (225 * np.pi)) < 3 * pooled_err, (pooled, pooled_err)


def _constitutive_ratio(mode, k_lambda, seed):
    run = dsmc_space.run(mode, k_lambda, 0.25, 1_000_000, seed, ELASTIC, 25.0, step=0.1)
    ratio = dsmc_space.constitutive_ratio(run.samples, mode)
    return ratio[run.samples["t_over_tauc0"] >= 5.0].mean()


def _navier_stokes_limit(mode, k_lambda, seeds=5):
    """The constitutive ratio of elastic hard spheres, sample by sample from 5 tau_c on, 1e6 particles, 25
    tau_c, ``seeds`` seeds per k lambda, extrapolated linearly in (k lambda)^2: (limit, error, per k values
    and errors)."""
    values, errors = [], []
    for kl in k_lambda:
        ratios = on_cores(_constitutive_ratio, [(mode, kl, seed) for seed in range(seeds)])
        values.append(np.mean(ratios))
        errors.append(np.std(ratios, ddof=1) / np.sqrt(len(ratios)))
    limit, limit_err, _, _ = dsmc_space.hydrodynamic_limit(k_lambda, values, errors)
    return limit, limit_err, values, errors


@pytest.mark.slow
def test_a_shear_wave_gives_the_exact_boltzmann_viscosity_of_hard_spheres():
    # eta / eta0 from the kinetic stress over the velocity gradient at k lambda = 0.1 and 0.2, as the transport
    # study (8 seeds: 1.0074 +- 0.0059, 1.0108 +- 0.0050, 1.0089 +- 0.0046 at 0.1, 0.15, 0.2). One seed's
    # value scatters by 1.3-1.7 %, so 3 seeds were too few: seeds 0-2 gave 0.9968, 0.9921, 0.9998 at 0.2, an
    # error estimate of 0.0023 from 2 degrees of freedom, and a limit (with 0.3) 3.9 of those below.
    limit, limit_err, values, errors = _navier_stokes_limit("shear", [0.1, 0.2])
    assert abs(limit - EXACT_OVER_FIRST_SONINE_ETA) < 3 * limit_err, (limit, limit_err, values, errors)


def test_a_circular_shear_wave_closes_both_momentum_balances_and_its_polarizations_are_independent():
    # u_y = U sin kx decays by k P_xy (cosine), u_z = U cos kx by -k P_xz (sine), each plus its counted
    # collisional transfer: both balances close to 1e-3 of the change. The two polarizations measure eta with
    # thermal noises that do not correlate (<P_xy P_xz> = 0 in an isotropic gas): the samples' ratios, 0.5
    # tau_c apart over 3-12 tau_c (nearly independent: the stress's correlation time is about 0.8 tau_c),
    # correlate by less than 3 / sqrt(n) between y and z, and agree within their errors.
    eta_unit = dsmc_space.elastic_units(3)[0]
    y_values, z_values, products = [], [], []
    for seed in range(3):
        run = dsmc_space.run(
            "shear", 0.3, 0.25, 200000, seed, ELASTIC, 12.0, sample_interval=0.1, polarization="circular"
        )
        s = run.samples
        t = s["t_over_tauc0"].to_numpy()

        def integrated(flux, t=t, k=run.k):
            return k * np.sum(0.5 * (flux[1:] + flux[:-1]) * np.diff(t))

        change_y, change_z = (s[c].iloc[-1] - s[c].iloc[0] for c in ("shear", "shear_z"))
        balance_y = integrated(s["stress"].to_numpy()) + s["shear_transfer"].iloc[-1]
        balance_z = -integrated(s["stress_z"].to_numpy()) + s["shear_z_transfer"].iloc[-1]
        assert balance_y == pytest.approx(change_y, rel=1e-3) and balance_z == pytest.approx(change_z, rel=1e-3)
        late = s[s["t_over_tauc0"] >= 3.0].iloc[::5]  # every 0.5 tau_c
        scale = late["k"] * eta_unit * np.sqrt(late["T_over_T0"])
        ratio_y = (-late["stress"] / late["shear"] / scale).to_numpy()
        ratio_z = (late["stress_z"] / late["shear_z"] / scale).to_numpy()
        y_values.append(ratio_y.mean())
        z_values.append(ratio_z.mean())
        products.append((ratio_y - ratio_y.mean()) * (ratio_z - ratio_z.mean()) / (ratio_y.std() * ratio_z.std()))
    correlation = np.mean(np.concatenate(products))
    assert abs(correlation) < 3 / np.sqrt(np.concatenate(products).size), correlation
    difference = np.array(y_values) - np.array(z_values)
    assert abs(difference.mean()) < 3 * difference.std(ddof=1) / np.sqrt(difference.size), (y_values, z_values)


def test_the_shared_fundamental_of_k_lambdas_makes_each_a_whole_multiple():
    assert dsmc_space.shared_fundamental([0.1, 0.15, 0.2]) == (pytest.approx(0.05), [2, 3, 4])
    assert dsmc_space.shared_fundamental([0.1, 0.2]) == (pytest.approx(0.1), [1, 2])
    assert dsmc_space.shared_fundamental([0.1, 0.1234]) is None


def test_one_box_carries_several_harmonics_each_with_its_own_balance_and_amplitude():
    # A circular shear wave at n = 1, 2, 3 of k lambda = 0.1: each harmonic's u_y and u_z start at U (less the
    # start's free-streaming blur, a few per cent at 3k) and change by their own flux plus their counted
    # transfer (the angle-addition recurrence of the kernel against the sums'), to 1e-3; the thermal T is one.
    run = dsmc_space.run(
        "shear", 0.1, 0.25, 200000, 4, ELASTIC, 6.0, sample_interval=0.1, polarization="circular", harmonics=(1, 2, 3)
    )
    for n, s in run.samples.groupby("harmonic"):
        t = s["t_over_tauc0"].to_numpy()
        assert s["k"].iloc[0] == pytest.approx(n * run.k)
        assert s["shear"].iloc[0] == pytest.approx(0.25, rel=0.05) and s["shear_z"].iloc[0] == pytest.approx(
            0.25, rel=0.05
        )
        for field, flux, transfer, sign in (
            ("shear", "stress", "shear_transfer", 1),
            ("shear_z", "stress_z", "shear_z_transfer", -1),
        ):
            f = s[flux].to_numpy()
            streamed = sign * n * run.k * np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t))
            change = s[field].iloc[-1] - s[field].iloc[0]
            assert streamed + s[transfer].iloc[-1] == pytest.approx(change, rel=1e-3), (n, field)
    assert run.samples.groupby("t_over_tauc0")["T_over_T0"].nunique().max() == 1


@pytest.mark.parametrize("mode, polarization", [("shear", "linear"), ("shear", "circular"), ("heat", "linear")])
def test_each_mode_starts_with_its_first_sonine_flux(mode, polarization):
    # free streaming for eta0 / p (kappa0 / (c_p p)) from local equilibrium puts the first-Sonine flux in.
    # The first sample's ratio at k lambda = 0.1 and 1e6 particles scatters by 0.05 (shear) and 0.02 (heat)
    # from seed to seed; 8 seeds gave 1.003 +- 0.019 and 0.970 +- 0.009 (the streaming's blur, about 3 % of
    # the heat flux). Without the streaming the ratio starts at 0, with it reversed at -1.
    first = [
        dsmc_space.constitutive_ratio(
            dsmc_space.run(
                mode, 0.1, 0.25, 1_000_000, seed, ELASTIC, 0.1, sample_interval=0.1, polarization=polarization
            ).samples,
            mode,
        ).iloc[0]
        for seed in range(6)
    ]
    mean, err = np.mean(first), np.std(first, ddof=1) / np.sqrt(len(first))
    assert abs(mean - 1.0) < 4 * err + 0.03, (mean, err)


@pytest.mark.slow
def test_a_heat_wave_gives_the_exact_boltzmann_conductivity_of_hard_spheres():
    # q_k / (k G_k) sample by sample from 5 tau_c on, at k lambda = 0.1 and 0.2, 1e6 particles, 5 seeds each,
    # extrapolated linearly in (k lambda)^2. With 8 seeds at k lambda 0.1, 0.15, 0.2: 1.0170 +- 0.0034,
    # 0.9991 +- 0.0045, 0.9738 +- 0.0033, a limit of 1.0314 +- 0.0044 (+1.4 sigma). Read to first order in U
    # from Fourier sums, the limit was 1.0366 +- 0.0042 (+2.7 sigma); started from local equilibrium with
    # n0 (1 - U cos kx), 0.989 (-9 sigma).
    limit, limit_err, values, errors = _navier_stokes_limit("heat", [0.1, 0.2])
    assert abs(limit - EXACT_OVER_FIRST_SONINE_KAPPA) < 3 * limit_err, (limit, limit_err, values, errors)


@pytest.mark.parametrize("dim", [3, 2])
def test_the_cells_heat_flux_is_each_cells_sum_about_its_mean_velocity(dim):
    # the heat mode reads T and q cell by cell from the cells' sums; against the sums over each cell's
    # particles done directly, on a drifting, anisotropic sample
    rng = np.random.default_rng(4)
    length, cells = 10.0, 7
    x = rng.uniform(0.0, length, 3000)
    v = rng.normal(size=(3000, dim)) * np.linspace(0.5, 1.5, dim) + np.sin(x)[:, None]
    sums = dsmc_space._cell_sums(x, v, length, cells)
    index = np.minimum((x / length * cells).astype(int), cells - 1)
    direct = []
    for c in range(cells):
        w = v[index == c]
        peculiar = w - w.mean(axis=0)
        direct.append(0.5 * np.sum((peculiar**2).sum(axis=1) * peculiar[:, 0]))
    assert dsmc_space._cell_heat_flux(sums, dim) == pytest.approx(direct, rel=1e-9, abs=1e-9)
    assert sums[:, 0].sum() == 3000


@pytest.mark.parametrize("dim", [3, 2])
def test_the_shear_waves_viscous_drive_from_the_cells_sees_through_the_waves_heating(dim):
    # A wave u_y = U sin kx whose heating made T = T(1 + a cos 2kx) at uniform pressure (n as 1/T), each cell's
    # stress exactly Navier-Stokes's with eta ~ sqrt(T): the cells' estimator gives eta back to 1e-5, while the
    # Fourier sums' ratio -P_k / (k J_k), J the momentum density, is off by about -a/4
    cells, particles, U, a, eta = 512, 10**7, 0.3, 0.04, 0.7
    length = 50.0
    k = 2 * np.pi / length
    x = (np.arange(cells) + 0.5) * length / cells
    T = 0.5 * (1 + a * np.cos(2 * k * x))
    n = particles / cells * (1 / T) / np.mean(1 / T)
    u, gradient = U * np.sin(k * x), U * k * np.cos(k * x)
    T_mean = np.sum(n * T) / np.sum(n)  # the gas's T, over its particles
    stress = -particles / cells * eta * np.sqrt(T / T_mean) * gradient  # per cell volume: n0 = particles / cells
    sums = np.zeros((cells, 3 + 2 * dim))
    sums[:, 0], sums[:, 2] = n, n * u
    sums[:, 1 + dim] = n * (u**2 + dim * T)
    sums[:, 3 + dim], sums[:, 4 + dim] = n * T, stress
    fields = dsmc_space._local_fields(sums, sums, particles, dim, k, length)
    assert fields["flow_y"] == pytest.approx(U, rel=1e-9)
    assert -fields["cell_stress"] / fields["viscous_drive"] == pytest.approx(eta, rel=1e-5)
    momentum = 2 * np.mean(n * u * np.sin(k * x)) * cells / particles
    fourier = -2 * np.mean(stress * np.cos(k * x)) * cells / particles / (k * momentum)
    assert fourier / eta - 1 == pytest.approx(-a / 4, rel=0.1)


def test_the_conduction_fit_tells_kappa_from_mu_where_the_gradients_move_apart():
    # q_k / (k kappa0 T) = kappa* G_k + mu* n_k/n0 on samples whose gradients move apart, as in a sound wave
    t = np.linspace(3.0, 30.0, 55)
    T = np.exp(-0.02 * t)
    _, kappa_unit = dsmc_space.elastic_units(3)
    samples = {"t_over_tauc0": t, "T_over_T0": T, "k": 0.1, "conduction": -0.15 * np.sin(0.08 * t)}
    samples["density"] = -0.25 * np.cos(0.08 * t)  # n_k / n0 = -density
    flux = 1.2 * samples["conduction"] + 0.4 * -samples["density"]
    samples["heat_flux"] = flux * 0.1 * (T / 2) * kappa_unit * np.sqrt(T)
    frame = pd.DataFrame(samples)
    assert dsmc_space.conduction_fit(frame) == pytest.approx((1.2, 0.4), rel=1e-10)
    locked = frame.assign(density=-frame["conduction"] * (1 + 1e-4 * np.cos(t)))  # a heat mode: n_k/n = -T_k/T
    with pytest.raises(ValueError, match="cannot tell kappa from mu"):
        dsmc_space.conduction_fit(locked)


def test_the_density_mode_starts_as_a_density_wave_at_uniform_temperature():
    run = dsmc_space.run("density", 0.2, 0.25, 200000, 1, ELASTIC, 0.5, sample_interval=0.5)
    start = run.samples.iloc[0]
    assert start["density"] == pytest.approx(-0.25, abs=0.01)  # n = n0 (1 + U cos kx)
    assert abs(start["temperature"]) < 0.01 and abs(start["flow_x"]) < 0.01 and abs(start["shear"]) < 0.01


def _viscosity_at_step(step, seeds):
    """eta / eta0 of elastic hard spheres at k lambda = 0.2 from 5 tau_c on, 5e5 particles, time step ``step``
    (sampled every max(0.5, step) tau_c, a whole number of steps): one value per seed."""
    values = on_cores(_viscosity_of_seed, [(step, seed) for seed in range(seeds)])
    return np.mean(values), np.std(values, ddof=1) / np.sqrt(seeds)


def _viscosity_of_seed(step, seed):
    run = dsmc_space.run("shear", 0.2, 0.25, 500_000, seed, ELASTIC, 20.0, step=step, sample_interval=max(0.5, step))
    assert run.step == pytest.approx(step)
    return dsmc_space.constitutive_ratio(run.samples, "shear")[run.samples["t_over_tauc0"] >= 5.0].mean()


@pytest.mark.slow
def test_the_viscosity_has_converged_in_the_time_step_at_the_studys_step():
    # The study's step is 0.1 tau_c(0). Measured with 8 seeds each (5e5 particles): 1.0022 +- 0.0063 at 0.05,
    # 0.9955 +- 0.0054 at 0.1, 1.0060 +- 0.0053 at 1/6, 1.0037 +- 0.0051 at 0.25; with 4 seeds 1.0298 +- 0.0035
    # at 0.5 and 1.0456 +- 0.0058 at 1.0. So no step up to 0.25 changes eta by more than the 0.5 % errors,
    # and the error seen at a step of one collision time shows that the test can see one.
    (fine, fine_err), (coarser, coarser_err) = _viscosity_at_step(0.1, 4), _viscosity_at_step(0.25, 4)
    assert abs(coarser - fine) < 3 * np.hypot(fine_err, coarser_err), (fine, fine_err, coarser, coarser_err)
    coarse, coarse_err = _viscosity_at_step(1.0, 8)
    converged, converged_err = (fine + coarser) / 2, np.hypot(fine_err, coarser_err) / 2
    assert coarse - converged > 3 * np.hypot(coarse_err, converged_err), (coarse, coarse_err, converged)


def test_the_navier_stokes_limit_is_a_line_in_k_lambda_squared_or_in_k_lambda():
    k_lambda, errors = np.array([0.1, 0.15, 0.2]), np.full(3, 0.01)
    limit, limit_err, slope, chi2 = dsmc_space.hydrodynamic_limit(k_lambda, 1.0 - 2.0 * k_lambda**2, errors)
    assert (limit, slope, chi2) == pytest.approx((1.0, -2.0, 0.0), abs=1e-9) and limit_err > 0.01  # extrapolated
    assert dsmc_space.hydrodynamic_limit(k_lambda, 1.0 + 0.3 * k_lambda, errors, power=1)[0] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="power"):
        dsmc_space.hydrodynamic_limit(k_lambda, k_lambda, errors, power=3)
