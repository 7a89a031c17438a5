"""Collision model: material constants, restitution coefficient, collision time, delta."""

import math
import re

import numpy as np
import pytest

from theory import (
    Material,
    collision_duration_exact,
    delta,
    delta_prime,
    dissipation_for_delta,
    epsilon_exact,
    epsilon_series,
    hertz_contact_time,
    temperature_from_thermal_speed,
    thermal_speed,
)
from theory.coefficients import C1
from theory.collision import contact_energy_time, hertz_model_restitution, oblique_loss_ratio, oblique_restitution

GLASS = Material(63e9, 0.23, 2500.0, 1e-3, 2e-8)


def test_material_constants():
    m = GLASS
    assert m.mass == pytest.approx(2500 * math.pi * 1e-9 / 6, rel=1e-14)
    # rho_H = (2/3) Y sqrt(R_eff) / (1 - nu^2), R_eff = sigma/4
    assert m.rho_hertz == pytest.approx(2 / 3 * 63e9 * math.sqrt(2.5e-4) / (1 - 0.23**2), rel=1e-14)
    # alpha = (3/2)^(3/2) Y sqrt(R_eff) / (m_eff (1 - nu^2)) = (3/2)^(5/2) rho_H / m_eff
    assert m.alpha == pytest.approx(1.5**2.5 * m.rho_hertz / m.effective_mass, rel=1e-14)


def test_exact_epsilon_approaches_series_with_cubic_difference():
    # x = A alpha^(2/5) g^(1/5); halving x must shrink |eps_exact - eps_series| eightfold
    material = Material(1e9, 0.3, 2500.0, 0.01, 1.0)
    xs = np.array([0.04, 0.02, 0.01])
    g = (xs / (material.A * material.alpha**0.4)) ** 5
    diff = np.abs(epsilon_exact(g, material) - epsilon_series(g, material))
    ratios = diff[:-1] / diff[1:]
    assert ratios == pytest.approx([8.0, 8.0], rel=0.06)
    assert np.all(diff / xs**3 < 1.0)


def test_exact_epsilon_first_order_coefficient_is_C1():
    # (1 - eps)/x -> C1 as x -> 0 (Eq. epsilon); the correction is -(3/5) C1^2 x
    material = Material(1e9, 0.3, 2500.0, 0.01, 1.0)
    x = 1e-4
    g = (x / (material.A * material.alpha**0.4)) ** 5
    estimate = (1 - epsilon_exact(g, material)) / x
    assert estimate == pytest.approx(C1 - 0.6 * C1**2 * x, rel=1e-6)


def test_epsilon_vectorised_and_elastic_limit():
    g = np.array([0.1, 1.0, 10.0])
    eps = epsilon_exact(g, GLASS)
    assert eps.shape == (3,)
    assert np.all(np.diff(eps) < 0)  # more dissipative at higher speed
    assert epsilon_exact(1.0, GLASS.with_A(0.0)) == pytest.approx(1.0, abs=1e-10)


def test_hertz_time_matches_elastic_collision_duration():
    elastic = GLASS.with_A(0.0)
    for g in (0.01, 1.0, 30.0):
        assert collision_duration_exact(g, elastic) == pytest.approx(hertz_contact_time(g, elastic), rel=1e-8)
    # t_H ~ 3.218 (m_eff / rho_H)^(2/5) g^(-1/5)
    assert hertz_contact_time(1.0, elastic) == pytest.approx(
        3.2181 * (elastic.effective_mass / elastic.rho_hertz) ** 0.4, rel=1e-4
    )


def test_delta_and_delta_prime():
    T0 = temperature_from_thermal_speed(0.5, GLASS.mass)
    assert thermal_speed(T0, GLASS.mass) == pytest.approx(0.5)
    d = delta(GLASS, T0)
    assert delta_prime(GLASS, T0) == pytest.approx(2**0.1 * d, rel=1e-14)
    # delta' = delta (2T/T0)^(1/10)
    assert delta_prime(GLASS, T0 / 7) == pytest.approx(d * (2 / 7) ** 0.1, rel=1e-14)
    # delta'(T) = A alpha^(2/5) v_T^(1/5): the restitution parameter at the thermal speed
    assert delta_prime(GLASS, T0) == pytest.approx(GLASS.A * GLASS.alpha**0.4 * 0.5**0.2, rel=1e-14)


def test_dissipation_for_delta_round_trip():
    T0 = temperature_from_thermal_speed(1.0, GLASS.mass)
    for target in (1e-3, 0.05, 0.3):
        A = dissipation_for_delta(target, GLASS, T0)
        assert delta(GLASS.with_A(A), T0) == pytest.approx(target, rel=1e-13)


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "field, value",
    [
        ("youngs_modulus", 0.0),
        ("youngs_modulus", -1.0),
        ("youngs_modulus", float("nan")),
        ("poisson_ratio", 0.5),
        ("poisson_ratio", -1.0),
        ("poisson_ratio", float("inf")),
        ("density", 0.0),
        ("diameter", -1e-3),
        ("A", -1e-9),
        ("A", float("nan")),
    ],
)
def test_bad_material_names_field_and_value(field, value):
    kwargs = dict(youngs_modulus=1e9, poisson_ratio=0.3, density=2500.0, diameter=0.01, A=1e-6)
    kwargs[field] = value
    with pytest.raises(ValueError, match=rf"{field}.*{value}"):
        Material(**kwargs)


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: epsilon_exact(0.0, GLASS), "g"),
        (lambda: epsilon_series(-1.0, GLASS), "g"),
        (lambda: hertz_contact_time(float("nan"), GLASS), "g"),
        (lambda: delta(GLASS, 0.0), "T0"),
        (lambda: delta_prime(GLASS, -1.0), "T"),
        (lambda: dissipation_for_delta(-0.1, GLASS, 1.0), "delta"),
    ],
)
def test_bad_arguments_name_the_argument(call, name):
    with pytest.raises(ValueError, match=rf"^{name} must"):
        call()


@pytest.mark.fault("theory input")
@pytest.mark.parametrize("g", [1e300, 1e10])
def test_an_impact_beyond_the_models_range_is_refused_before_integrating(g):
    # once: 1e300 hung in the collision ODE, 1e10 ended in RuntimeError("collision did not end")
    material = Material(1e9, 0.3, 2500.0, 1e-3, A=3e-7)
    with pytest.raises(ValueError, match=r"g = .* m/s is beyond the viscoelastic model's range.*up to 4.11e\+09 m/s"):
        epsilon_exact([1.0, g], material)
    assert 0 < epsilon_exact(4e9, material) < 1e-3  # just inside the range: it still ends


@pytest.mark.fault("theory input")
@pytest.mark.parametrize("value", [True, "1e9", [1e9], None])
def test_a_material_constant_that_is_not_a_real_number_is_refused(value):
    with pytest.raises(ValueError, match=f"youngs_modulus must be a real number, got {re.escape(repr(value))}"):
        Material(youngs_modulus=value, poisson_ratio=0.3, density=2500.0, diameter=1e-3)


def test_an_oblique_collision_is_the_head_on_one_at_zero_tangential_speed_and_rebounds_more_when_oblique():
    m = GLASS.with_A(2e-6)
    assert oblique_restitution(0.7, 0.0, m) == pytest.approx(epsilon_exact(0.7, m), rel=1e-10)
    rebounds = [oblique_restitution(0.7, 0.7 * ratio, m) for ratio in (0.5, 1.0, 2.0)]
    assert epsilon_exact(0.7, m) < rebounds[0] < rebounds[1] < rebounds[2] < 1


def test_the_oblique_loss_deficit_vanishes_like_the_overlap_in_the_hard_sphere_limit():
    """At the same reduced damping (A ~ Y^(-2/5)) the deficit scales as xi_max / sigma ~ Y^(-2/5)."""
    soft = Material(1e9, 0.3, 2500.0, 1e-3, 1e-6)
    hard = Material(32e9, 0.3, 2500.0, 1e-3, 1e-6 * 32**-0.4)
    T = temperature_from_thermal_speed(1.0, soft.mass)
    deficits = [1 - oblique_loss_ratio(T, m) for m in (soft, hard)]
    assert deficits[0] > 1e-3
    assert deficits[1] / deficits[0] == pytest.approx(32**-0.4, rel=0.03)
    assert 0 < 1 - oblique_loss_ratio(T, soft, dim=2) < deficits[0]  # in a plane fewer grazing impacts


def test_liggghts_hertz_model_restitutes_head_on_exactly_as_asked_at_every_speed_and_material():
    # Tsuji's damping ~ xi^(1/4) makes the Hertz contact's restitution the linear spring's formula exactly
    for e in (0.3, 0.7, 0.9, 0.99):
        assert hertz_model_restitution(e) == pytest.approx(e, abs=1e-9)
    for m in (GLASS, Material(1e9, 0.3, 2500.0, 1e-3)):
        for g in (0.01, 1.0):
            assert oblique_restitution(g, 0.0, m, epsilon=0.9) == pytest.approx(0.9, abs=1e-9)


def test_an_oblique_hertz_model_collision_rebounds_more_and_its_loss_deficit_vanishes_like_the_overlap():
    soft, hard = Material(1e9, 0.3, 2500.0, 1e-3), Material(32e9, 0.3, 2500.0, 1e-3)
    rebounds = [oblique_restitution(0.7, 0.7 * ratio, soft, epsilon=0.9) for ratio in (0.5, 1.0, 2.0)]
    assert 0.9 < rebounds[0] < rebounds[1] < rebounds[2] < 1
    T = temperature_from_thermal_speed(1.0, soft.mass)
    deficits = [1 - oblique_loss_ratio(T, m, epsilon=0.9) for m in (soft, hard)]
    assert deficits[0] > 1e-3  # measured 8.3e-3
    assert deficits[1] / deficits[0] == pytest.approx(32**-0.4, rel=0.03)  # xi_max / sigma ~ Y^(-2/5)
    assert 0 < 1 - oblique_loss_ratio(T, soft, dim=2, epsilon=0.9) < deficits[0]


@pytest.mark.fault("theory input")
@pytest.mark.parametrize("epsilon", [0.0, 1.0, 1.2, -0.5])
def test_a_hertz_model_restitution_outside_zero_to_one_is_refused(epsilon):
    with pytest.raises(ValueError, match=f"epsilon must lie in \\(0.0, 1.0\\), got {re.escape(repr(epsilon))}"):
        oblique_restitution(1.0, 0.5, GLASS, epsilon=epsilon)


@pytest.mark.fault("theory input")
def test_the_oblique_loss_ratio_of_an_elastic_material_is_refused():
    with pytest.raises(ValueError, match="A = 0"):
        oblique_loss_ratio(1e-9, Material(1e9, 0.3, 2500.0, 1e-3))


def test_the_energy_a_contact_stores_is_four_ninths_of_its_kinetic_energy_when_elastic_and_less_when_damped():
    # the virial theorem of the xi^(5/2) potential over a contact (xi xi' is 0 at both ends): <V> = (4/9) E
    elastic = Material(1e9, 0.3, 2500.0, 1e-3)
    g = np.array([0.1, 1.0, 3.0])
    expected = 4 / 9 * 0.5 * elastic.effective_mass * g**2 * hertz_contact_time(g, elastic)
    assert contact_energy_time(g, elastic) == pytest.approx(expected, rel=1e-9)
    # damping: a shallower compression and a shorter stay, the less the softer the impact (b ~ g^(1/5)); at
    # delta = 0.3 the ratio is 0.82, 0.74, 0.69 at 0.1, 1, 3 v_T: the elastic virial is no estimate
    damped = elastic.with_A(dissipation_for_delta(0.3, elastic, temperature_from_thermal_speed(1.0, elastic.mass)))
    ratio = contact_energy_time(g, damped) / contact_energy_time(g, elastic)
    assert np.all(ratio < 1) and np.all(np.diff(ratio) < 0)
    # LIGGGHTS's constant-restitution contact (model hertz): one reduced collision, so the same ratio at every
    # speed; it tends to the elastic one as epsilon -> 1
    constant = contact_energy_time(g, elastic, epsilon=0.9) / contact_energy_time(g, elastic)
    assert np.all(constant < 1) and np.ptp(constant) < 1e-12
    assert contact_energy_time(1.0, elastic, epsilon=0.999) / contact_energy_time(1.0, elastic) > 0.999
