"""Transport coefficients: limits, consistency of the two cooling-rate forms, vectorisation."""

import math

import numpy as np
import pytest

from theory import (
    Material,
    cooling_coefficient,
    eta0,
    kappa0,
    mu_coefficient,
    temperature_from_thermal_speed,
    thermal_conductivity,
    viscosity,
)
from theory.coefficients import table
from theory.collision import delta_prime
from theory.hcs import cooling_rate

MATERIAL = Material(1e9, 0.3, 2500.0, 1e-3, 3e-7)
T = temperature_from_thermal_speed(1.0, MATERIAL.mass)
N = 1e7


@pytest.mark.parametrize("dim", [2, 3])
def test_elastic_limit(dim):
    elastic = MATERIAL.with_A(0.0)
    assert viscosity(T, elastic, dim) == eta0(T, elastic, dim)
    assert thermal_conductivity(T, elastic, dim) == kappa0(T, elastic, dim)
    assert mu_coefficient(T, N, elastic, dim) == 0.0
    assert cooling_coefficient(T, N, elastic, dim, g2=1.0) == 0.0
    nearly = MATERIAL.with_A(1e-12)
    assert viscosity(T, nearly, dim) / eta0(T, nearly, dim) == pytest.approx(1.0, abs=1e-4)
    assert thermal_conductivity(T, nearly, dim) / kappa0(T, nearly, dim) == pytest.approx(1.0, abs=1e-3)


def test_elastic_values():
    sigma, m = MATERIAL.diameter, MATERIAL.mass
    assert eta0(T, MATERIAL) == pytest.approx(5 / (16 * sigma**2) * math.sqrt(m * T / math.pi))
    assert kappa0(T, MATERIAL) == pytest.approx(75 / (64 * sigma**2) * math.sqrt(T / (math.pi * m)))
    assert eta0(T, MATERIAL, 2) == pytest.approx(1 / (2 * sigma) * math.sqrt(m * T / math.pi))
    assert kappa0(T, MATERIAL, 2) == pytest.approx(2 / sigma * math.sqrt(T / (math.pi * m)))


@pytest.mark.parametrize("dim", [2, 3])
def test_table_cooling_rate_equals_eq_zetavisco(dim):
    # Eq. eq:zetax with Table I, n T/eta0 (zeta1 delta' + zeta2 delta'^2), is Eq. zetavisco / eq:zeta0_2D_visco
    zeta1, zeta2 = table(dim)["zeta1"], table(dim)["zeta2"]
    for temperature in (T, T / 100):
        dp = delta_prime(MATERIAL, temperature)
        table_form = N * temperature / eta0(temperature, MATERIAL, dim) * (zeta1 * dp + zeta2 * dp**2)
        assert cooling_coefficient(temperature, N, MATERIAL, dim, g2=1.0) == pytest.approx(table_form, rel=1e-13)
        B = math.sqrt(2 * temperature / MATERIAL.mass) * N * MATERIAL.diameter ** (dim - 1) * 1.5
        assert cooling_coefficient(temperature, N, MATERIAL, dim, g2=1.5) == pytest.approx(cooling_rate(B, dp, dim))


def test_temperature_dependence_beyond_sqrt_T():
    # eta / sqrt(T) grows with T because delta' ~ T^(1/10) (text after Eq. eq:eta_fin)
    temps = np.array([T / 100, T, 100 * T])
    ratio = viscosity(temps, MATERIAL) / np.sqrt(temps)
    assert np.all(np.diff(ratio) > 0)


def test_vectorised():
    temps = np.geomspace(T / 1e3, T * 1e3, 1000)
    for f in (viscosity, thermal_conductivity):
        out = f(temps, MATERIAL)
        assert out.shape == temps.shape and np.all(np.isfinite(out))
        assert out[10] == pytest.approx(f(temps[10], MATERIAL))


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: viscosity(0.0, MATERIAL), "T must be > 0, got 0.0"),
        (lambda: viscosity(T, MATERIAL, dim=1), "dim must be 2 or 3, got 1"),
        (lambda: mu_coefficient(T, -1.0, MATERIAL), "n must be > 0, got -1.0"),
        (lambda: cooling_coefficient(T, N, MATERIAL, g2=0.0), "g2 must be > 0, got 0.0"),
        (lambda: thermal_conductivity(np.array([T, np.inf]), MATERIAL), "T must be finite"),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()
