"""Linear hydrodynamics of the cooling gas: its limits (elastic, constant restitution, small delta), the
noise's fluctuation-dissipation level, and the critical size the homogeneity guard uses."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from theory import hydrodynamics as hd
from theory.dsmc_space import elastic_units
from theory.structure import henderson
from theory.transport import enskog_viscosity_factor

BOX = hd.box_edge(1200, 0.05, 3)  # the default study's delta03 box, L / l0 = 12.66
T = np.linspace(0.0, 60.0, 121)


def test_the_unit_viscosity_and_conductivity_are_the_elastic_first_sonine_values():
    assert hd._ELASTIC_UNITS[3] == pytest.approx(elastic_units(3), rel=1e-12)
    assert hd._ELASTIC_UNITS[2] == pytest.approx((0.5, 2.0), rel=1e-12)


@pytest.mark.parametrize("dim", [3, 2])
@pytest.mark.parametrize("law", [{"delta": 0.0}, {"epsilon": 1.0}])
def test_the_elastic_gas_has_no_instability_and_stays_at_equipartition(dim, law):
    gas = hd.CoolingGas(dim, 0.05, **law)
    assert hd.critical_size(gas) == math.inf
    assert hd.critical_size(gas, mode="longitudinal") == math.inf
    excess = hd.shell_excess(gas, BOX, 1200, T)
    assert np.max(np.abs(excess.drop(columns="t_over_tauc0").to_numpy())) < 1e-9
    # the check can fail: noise above the fluctuation-dissipation value lifts every shell above equipartition
    louder = hd.mode_excess(gas, hd.wavenumbers(BOX)[1], T, noise=1.2)
    assert louder["transverse"].iloc[-1] == pytest.approx(0.2, rel=0.02)
    assert louder["longitudinal"].iloc[-1] == pytest.approx(0.2, rel=0.05)


def test_a_constant_restitution_gas_has_fixed_rates_in_scaled_time_and_never_restabilises():
    gas = hd.CoolingGas(3, 0.05, epsilon=0.8)
    k = hd.wavenumbers(BOX)[1]
    scaled = [hd.shear_rate(gas, k, theta) / math.sqrt(theta) for theta in (1.0, 0.1, 1e-4)]
    assert scaled == pytest.approx([scaled[0]] * 3, rel=1e-12)
    assert hd.critical_size(gas, 1e-4) == pytest.approx(hd.critical_size(gas, 1.0), rel=1e-12)
    assert hd.restabilisation(gas, 1.2 * hd.critical_size(gas)) == 0.0
    assert hd.restabilisation(gas, 0.8 * hd.critical_size(gas)) == 1.0


def test_the_stable_shear_mode_of_a_constant_restitution_gas_reaches_van_noije_ernst_enhancement():
    """In scaled time the mode's excess relaxes to zeta / (2 nu k^2 - zeta): S_perp = 1 / (1 - k_c^2 / k^2)."""
    gas = hd.CoolingGas(3, 0.05, epsilon=0.7)
    k = 2 * hd.critical_wavenumber(gas)
    t = np.linspace(0.0, 400.0, 81)
    excess = hd.mode_excess(gas, k, t, longitudinal=False)["transverse"].iloc[-1]
    ratio = (hd.critical_wavenumber(gas) / k) ** 2
    assert excess == pytest.approx(ratio / (1 - ratio), rel=1e-4)


def test_a_viscoelastic_box_restabilises_where_the_leading_order_says():
    """(k_c l)^2 ~ delta' ~ T^(1/10) at small delta, so L_c ~ T^(-1/20): a box at 1.1 L_c(0) heals at
    T*/T0 = 1.1^-20 = 0.149 (to O(delta'))."""
    gas = hd.CoolingGas(3, 0.05, delta=0.005)
    theta_star = hd.restabilisation(gas, 1.1 * hd.critical_size(gas))
    assert theta_star == pytest.approx(1.1**-20, rel=0.03)
    assert hd.critical_size(gas, theta_star) == pytest.approx(1.1 * hd.critical_size(gas), rel=1e-8)
    # at delta = 0.3 Table I's coefficients heal the same box at another T*
    assert hd.restabilisation(hd.CoolingGas(3, 0.05, delta=0.3), 1.1 * hd.critical_size(gas)) != pytest.approx(
        theta_star, rel=0.03
    )


def test_the_clustering_mode_is_stabler_than_the_shear_mode():
    for gas in (hd.CoolingGas(3, 0.05, delta=0.3), hd.CoolingGas(2, 0.03, delta=0.1)):
        assert hd.critical_size(gas, mode="longitudinal") > hd.critical_size(gas)


def test_the_box_edge_is_the_dem_box_in_mean_free_units():
    # N = 1200 at phi = 0.05: L = (1200 pi / 6 / 0.05)^(1/3) sigma; l0 = v_T tau_c = 1 / (4 sqrt(pi / 2) g2 n sigma^2)
    phi, n = 0.05, 0.05 / (math.pi / 6)
    g2 = (1 - phi / 2) / (1 - phi) ** 3
    assert BOX == pytest.approx((1200 / n) ** (1 / 3) * 4 * math.sqrt(math.pi / 2) * g2 * n, rel=1e-12)


def test_the_transverse_excess_of_the_delta03_box_is_positive_and_grows_with_the_box():
    gas = hd.CoolingGas(3, 0.05, delta=0.3)
    small = hd.shell_excess(gas, hd.box_edge(600, 0.05), 600, T, longitudinal=False)
    large = hd.shell_excess(gas, BOX, 1200, T, longitudinal=False)
    assert small["flow1_transverse"].iloc[-1] > 0
    # the excess per mode grows towards the critical size faster than 1 / N falls
    assert large["flow1_transverse"].iloc[-1] * 1200 > small["flow1_transverse"].iloc[-1] * 600


def test_a_seed_starts_from_its_own_shell_amplitudes():
    gas = hd.CoolingGas(3, 0.05, delta=0.1)
    start = {1: {"transverse": 0.5, "longitudinal": -0.3}}
    both = hd.shell_excess(gas, BOX, 1200, T[:3], initial=start)
    scale = 2 / (3 * 1200) * 3
    assert both["flow1_transverse"].iloc[0] == pytest.approx(scale * 2 * 0.5, rel=1e-9)
    assert both["flow1"].iloc[0] == pytest.approx(scale * (2 * 0.5 - 0.3), rel=1e-9)


def test_the_enskog_factor_of_hard_disks_is_gass():
    phi = 0.03
    g2 = henderson(phi)
    assert enskog_viscosity_factor(phi, dim=2) == pytest.approx(1 / g2 + 2 * phi + (1 + 8 / math.pi) * phi**2 * g2)
    assert enskog_viscosity_factor(1e-7, restitution=0.6, dim=2) == pytest.approx(1.0, abs=1e-6)


def test_bad_gases_are_refused_by_name():
    with pytest.raises(ValueError, match="delta or epsilon"):
        hd.CoolingGas(3, 0.05)
    with pytest.raises(ValueError, match="coefficients"):
        hd.CoolingGas(3, 0.05, delta=0.1, coefficients="burnett")
    with pytest.raises(ValueError, match="kappa and mu"):
        hd.longitudinal_matrix(hd.CoolingGas(3, 0.05, epsilon=0.9), 0.3, 1.0)


def test_the_seeded_mode_peaks_when_the_box_restabilises():
    gas = hd.CoolingGas(3, 0.1, delta=0.3)
    box = 1.1 * hd.critical_size(gas)
    t_star = hd.restabilisation_time(gas, box)
    t = np.linspace(0.0, 2 * t_star, 801)
    growth = hd.shear_amplitude(gas, 2 * math.pi / box, t)
    assert t[np.argmax(growth)] == pytest.approx(t_star, abs=t[1])
    # along the gas's own T(t) given as a curve the same growth (only nu is taken from the gas then), to the
    # trapezoid rule's error on this 0.27 tau_c(0) grid (the runs sample every 0.25): 0.04 % of ln G
    theta = np.exp(
        solve_ivp(lambda _, y: [-gas.cooling_rate(np.exp(y[0]))], (0, t[-1]), [0.0], t_eval=t, rtol=1e-11).y[0]
    )
    assert hd.shear_amplitude(gas, 2 * math.pi / box, t, theta) == pytest.approx(growth, rel=1e-3, abs=1e-4)
    assert theta[np.argmin(np.abs(t - t_star))] == pytest.approx(hd.restabilisation(gas, box), rel=0.01)


def test_the_constant_restitution_mode_grows_at_a_fixed_rate_in_scaled_time_and_the_elastic_one_not_at_all():
    gas = hd.CoolingGas(3, 0.1, epsilon=0.9)
    box = 1.1 * hd.critical_size(gas)
    assert hd.restabilisation_time(gas, box) == math.inf
    t = np.linspace(0.0, 100.0, 401)
    growth = hd.shear_amplitude(gas, 2 * math.pi / box, t)
    tau = hd.scaled_time(t, (1 + gas.cooling_rate(1.0) * t / 2) ** -2)  # Haff's law
    slope = np.diff(growth) / np.diff(tau)
    assert slope == pytest.approx(hd.shear_rate(gas, 2 * math.pi / box, 1.0), rel=1e-3)
    assert hd.restabilisation_time(gas, 0.9 * hd.critical_size(gas)) == 0.0
    elastic = hd.CoolingGas(3, 0.1, delta=0.0)
    assert hd.shear_amplitude(elastic, 2 * math.pi / box, t, np.ones_like(t))[-1] < 0
