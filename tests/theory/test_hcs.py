"""Homogeneous cooling state: ODE, adiabatic approximation and linear theory."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from theory import Material, hcs_reduced, homogeneous_cooling, tau0, temperature_from_thermal_speed
from theory.coefficients import A21, A22, OMEGA0, Q0
from theory.hcs import (
    CONSTANT_VARIANTS,
    REGISTRY,
    VARIANTS,
    T_da2_dT,
    T_dzeta_dT,
    Variant,
    a2_adiabatic,
    applicable_variants,
    constant_restitution_variants,
    cooling_rate,
)
from theory.structure import carnahan_starling, contact_value, henderson, mean_free_time, packing_fraction


def test_linear_theory_is_small_delta_limit():
    # the acceptance numbers: 3% in T up to 10 tau0 at delta = 0.01, the gap halves at
    # delta = 0.005 (first order in delta), and a2 within 10% of max|a2|
    gaps = {}
    for delta in (0.01, 0.005):
        s = np.linspace(0.0, 10 * tau0(delta), 400)
        num, lin = hcs_reduced(delta, s), hcs_reduced(delta, s, "linear")
        gaps[delta] = np.max(np.abs(num["T_over_T0"] / lin["T_over_T0"] - 1))
        a2_gap = np.max(np.abs(num["a2"] - lin["a2"])) / np.max(np.abs(num["a2"]))
        assert a2_gap < 0.10
    assert gaps[0.01] < 0.03
    assert gaps[0.005] / gaps[0.01] == pytest.approx(0.5, abs=0.05)


def test_adiabatic_a2_follows_numerical_after_relaxation():
    # Figs. 1-2: after ~20 tau_c(0) the adiabatic a2 tracks the ODE for delta = 0.05 (here within 3%),
    # and it improves as the gas cools
    s = np.linspace(0.0, 1000.0, 2001)
    num, ad = hcs_reduced(0.05, s), hcs_reduced(0.05, s, "adiabatic")
    rel = np.abs(num["a2"] - ad["a2"]) / np.abs(num["a2"])
    assert np.max(rel[s > 20]) < 0.03
    assert np.max(rel[s > 200]) < np.max(rel[s > 20])
    # Fig. 4: the adiabatic T(t) is almost exact
    assert np.max(np.abs(num["T_over_T0"] / ad["T_over_T0"] - 1)) < 0.003


def test_elastic_limit():
    s = np.linspace(0, 100, 11)
    for variant in ("numerical", "adiabatic"):
        df = hcs_reduced(0.0, s, variant)
        assert np.allclose(df["T_over_T0"], 1.0) and np.allclose(df["a2"], 0.0)
    assert a2_adiabatic(0.0) == 0.0
    small = hcs_reduced(1e-6, s)
    assert np.max(np.abs(small["a2"])) < 1e-6


def test_a2_relaxes_from_non_maxwellian_start():
    # Fig. 3: from a2(0) != 0 the ODE relaxes to the adiabatic curve within 5-10 collisions
    s = np.linspace(0, 60, 601)
    for a2_0 in (-0.1, 0.1):
        num = hcs_reduced(0.1, s, a2_0=a2_0)
        ad = hcs_reduced(0.1, s, "adiabatic")
        assert num["a2"].iloc[0] == pytest.approx(a2_0)
        late = s > 30
        assert np.max(np.abs(num["a2"][late] - ad["a2"][late])) < 0.2 * abs(a2_0)


def test_linear_a2_solves_linearised_equation():
    # a2 of Eqs. a21gensolLi/eq:defwt (with a2(0) relaxing as w(0)/w(t)) solves the linearised Eq. eqa2:
    # da2/ds = k sqrt(theta) [-(12/75) omega0 delta' - (16/15) sqrt(2 pi) a2], k = 1/(2 sqrt(2 pi))
    delta, a2_0 = 0.02, 0.05
    k = 1 / (2 * math.sqrt(2 * math.pi))
    s0 = tau0(delta)

    def rhs(s, y):
        theta = (1 + s / s0) ** (-5 / 3)
        dp = delta * (2 * theta) ** 0.1
        return [k * math.sqrt(theta) * (-12 / 75 * OMEGA0 * dp - 16 / 15 * math.sqrt(2 * math.pi) * y[0])]

    s = np.linspace(0, 5 * s0, 200)
    ref = solve_ivp(rhs, (0, s[-1]), [a2_0], t_eval=s, rtol=1e-11, atol=1e-13).y[0]
    lin = hcs_reduced(delta, s, "linear", a2_0=a2_0)["a2"].to_numpy()
    assert lin == pytest.approx(ref, abs=1e-8)


@pytest.mark.parametrize("delta", [1e-3, 3e-3, 0.03, 0.3])
def test_linear_theory_has_no_overflow(delta):
    # w(t) = exp(1/(q0 delta) ...) overflows a double already for delta < 1/(709 q0) = 8e-3
    s = np.concatenate([[0.0], np.geomspace(1e-3, 1e6, 50)])
    df = hcs_reduced(delta, s, "linear")
    assert np.all(np.isfinite(df["a2"])) and np.all(np.isfinite(df["T_over_T0"]))
    assert np.all(df["a2"].iloc[1:] < 0)
    # late times: a2 -> the linear adiabatic value a21 delta'
    theta = df["T_over_T0"].iloc[-1]
    assert df["a2"].iloc[-1] == pytest.approx(A21 * delta * (2 * theta) ** 0.1, rel=0.05)


def test_temperature_derivatives_by_finite_differences():
    dp, h = 0.1, 1e-6
    # T d/dT = (delta'/10) d/d delta' since delta' ~ T^(1/10)
    fd = (a2_adiabatic(dp * (1 + h) ** 0.1) - a2_adiabatic(dp * (1 - h) ** 0.1)) / (2 * h)
    assert T_da2_dT(dp) == pytest.approx(fd, rel=1e-6)
    # zeta ~ B(T) (omega0 delta' - omega2 delta'^2), B ~ sqrt(T)
    zeta = lambda f: cooling_rate(math.sqrt(f), dp * f**0.1)  # noqa: E731
    assert T_dzeta_dT(1.0, dp) == pytest.approx((zeta(1 + h) - zeta(1 - h)) / (2 * h), rel=1e-6)
    assert A21 * dp / 10 + A22 * dp**2 / 5 == pytest.approx(T_da2_dT(dp))


def test_tau0_from_q0():
    assert tau0(0.1) == pytest.approx(5 / (16 * Q0 * 0.1))


def test_contact_values():
    assert carnahan_starling(0.0) == 1.0 and henderson(0.0) == 1.0
    assert carnahan_starling(0.2) == pytest.approx(0.9 / 0.512)
    assert henderson(0.2) == pytest.approx((1 - 1.4 / 16) / 0.64)
    n, sigma = 1e6, 1e-3
    assert packing_fraction(n, sigma) == pytest.approx(n * math.pi * sigma**3 / 6)
    assert contact_value(n, sigma) == pytest.approx(carnahan_starling(n * math.pi * sigma**3 / 6))


def test_physical_time_matches_reduced():
    material = Material(1e9, 0.3, 2500.0, 1e-3, 5e-7)
    T0 = temperature_from_thermal_speed(1.0, material.mass)
    n = 0.05 / (math.pi * 1e-9 / 6)
    tauc = mean_free_time(n, 1e-3, material.mass, T0)
    # tau_c^-1 = 4 sqrt(pi) g2 n sigma^2 sqrt(T/m)
    assert 1 / tauc == pytest.approx(
        4 * math.sqrt(math.pi) * carnahan_starling(0.05) * n * 1e-6 * math.sqrt(T0 / material.mass)
    )
    t = np.linspace(0, 50 * tauc, 6)
    df = homogeneous_cooling(material, n, T0, t)
    assert df["t_over_tauc0"].to_numpy() == pytest.approx(t / tauc)
    assert df["T"].to_numpy() == pytest.approx(df["T_over_T0"].to_numpy() * T0)


def test_two_dimensional_ode_runs_and_cools_faster_per_collision():
    s = np.linspace(0, 50, 6)
    df2, df3 = hcs_reduced(0.1, s, dim=2), hcs_reduced(0.1, s, dim=3)
    assert np.all(np.diff(df2["T_over_T0"]) < 0)
    assert df2["T_over_T0"].iloc[-1] < df3["T_over_T0"].iloc[-1]


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(delta=-0.1), "delta must be >= 0, got -0.1"),
        (dict(delta=float("nan")), "delta must be finite"),
        (dict(t_over_tauc0=[0.0, 2.0, 1.0]), "t_over_tauc0 must be increasing"),
        (dict(variant="exact"), "variant must be one of"),
        (dict(dim=4), "dim must be 2 or 3, got 4"),
        (dict(variant="linear", dim=2), "3D only"),
        (dict(a2_0=2.0), "a2_0 must lie in"),
    ],
)
def test_bad_input(kwargs, message):
    args = dict(delta=0.1, t_over_tauc0=[0.0, 1.0])
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        hcs_reduced(**args)


@pytest.mark.fault("theory input")
def test_bad_physical_input():
    material = Material(1e9, 0.3, 2500.0, 1e-3, 5e-7)
    with pytest.raises(ValueError, match="n must be > 0, got 0"):
        homogeneous_cooling(material, 0.0, 1.0, [0.0, 1.0])
    with pytest.raises(ValueError, match="T0 must be > 0, got -1.0"):
        homogeneous_cooling(material, 1e6, -1.0, [0.0, 1.0])


def test_two_dimensional_ode_relaxes_to_two_dimensional_adiabatic_a2():
    # the derived 2D moment matrices and the derived 2D a21, a22 are consistent with each other: after the
    # relaxation the ODE's a2 approaches the adiabatic one, and the gap (the neglected da2/dt) keeps
    # shrinking as the gas cools and delta' falls (here 8% at 50 tau_c(0), 4% at 400)
    s = np.linspace(0, 400, 801)
    num, ad = hcs_reduced(0.05, s, dim=2), hcs_reduced(0.05, s, "adiabatic", dim=2)
    gap = np.abs(num["a2"] / ad["a2"] - 1).to_numpy()
    late = s >= 50
    assert np.all(gap[late] < 0.1) and np.all(np.diff(gap[late]) < 0)
    assert gap[-1] < 0.6 * gap[np.searchsorted(s, 50)]


def test_every_registered_variant_is_solved_where_it_is_defined_and_drawn():
    s = [0.0, 1.0, 5.0]
    for name in VARIANTS:
        spec = REGISTRY[name]
        for dim in spec.dims:
            df = hcs_reduced(0.1, s, name, dim=dim)
            assert {"T_over_T0", "a2"} <= set(df.columns) and df["T_over_T0"].iloc[-1] < 1, (name, dim)
        assert name in applicable_variants(0.1, spec.dims[0])
    constant = constant_restitution_variants(0.9, s)
    assert {c.removeprefix("T_over_T0_") for c in constant.columns if c.startswith("T_over_T0_")} == set(
        CONSTANT_VARIANTS
    )
    assert set(REGISTRY) == {*VARIANTS, *CONSTANT_VARIANTS}


def test_a_variant_registered_without_a_figure_style_or_a_solver_is_refused():
    solve = REGISTRY["numerical"].solve
    for style in (None, ("C0",), ("", "-")):
        with pytest.raises(ValueError, match="figure style"):
            Variant("no style", style, solve)
    with pytest.raises(ValueError, match="needs a solver"):
        Variant("no solver", ("C0", "-"))


@pytest.mark.fault("theory input")
@pytest.mark.parametrize("dim, phi", [(3, 0.7), (2, 0.85)])
def test_a_gas_beyond_random_close_packing_is_refused(dim, phi):
    diameter = 1e-3
    n = phi / (math.pi * diameter**3 / 6) if dim == 3 else phi / (math.pi * diameter**2 / 4)
    with pytest.raises(ValueError, match="beyond random close packing"):
        contact_value(n, diameter, dim)
    assert contact_value(0.9 * n * (0.6 / phi), diameter, dim) > 1  # below it, a dense gas
