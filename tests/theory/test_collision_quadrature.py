"""Collision moments by quadrature, restitution laws, and the HCS variants without the delta' expansion."""

import math

import numpy as np
import pytest

from theory import Material, epsilon_exact
from theory.collision_quadrature import MomentTable, moment_basis, mu, sonine_moment_matrix
from theory.hcs import _moment_ode, hcs_reduced
from theory.laws import X_MAX, ConstantLaw, ExactLaw, SeriesLaw, restitution_law
from theory.moments import moment_matrices

S = math.sqrt(2 * math.pi)


def test_exact_law_interpolates_the_collision_ode():
    m = Material(1e9, 0.3, 2500.0, 1e-3, 3e-6)
    g = np.geomspace(1e-3, 30.0, 9)
    x = m.A * m.alpha**0.4 * g**0.2
    assert ExactLaw().epsilon(x) == pytest.approx(epsilon_exact(g, m), abs=1e-10)
    with pytest.raises(ValueError, match="x = delta' g"):
        ExactLaw().epsilon(X_MAX * 1.01)


@pytest.mark.parametrize("eps", [0.0, 0.5, 0.9, 1.0])
def test_constant_law_mu2_closed_form(eps):
    # Brilliantov & Poeschel, Kinetic Theory of Granular Gases (2004): mu2 = sqrt(2 pi)(1-e^2)(1 + 3a2/16 + 9a2^2/1024)
    for a2 in (-0.1, 0.0, 0.2):
        assert mu(2, 0.0, a2, ConstantLaw(eps)) == pytest.approx(
            S * (1 - eps**2) * (1 + 3 * a2 / 16 + 9 * a2**2 / 1024), abs=1e-13
        )


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("eps", [0.5, 0.8, 0.95])
def test_constant_law_adiabatic_a2_is_van_noije_ernst(dim, eps):
    # van Noije & Ernst, Granular Matter 1, 57 (1998): the linearised (d+2) mu2 (1+a2) = mu4 gives
    # a2 = 16(1-e)(1-2e^2)/(9 + 24d - e(41 - 8d) + 30 e^2 (1-e))
    M2, M4 = moment_basis(2, 0.0, ConstantLaw(eps), dim), moment_basis(4, 0.0, ConstantLaw(eps), dim)
    m20, m21 = M2[0, 0], M2[0, 1] + M2[1, 0]
    m40, m41 = M4[0, 0], M4[0, 1] + M4[1, 0]
    a2 = (m40 - (dim + 2) * m20) / ((dim + 2) * (m20 + m21) - m41)
    vne = 16 * (1 - eps) * (1 - 2 * eps**2) / (9 + 24 * dim - eps * (41 - 8 * dim) + 30 * eps**2 * (1 - eps))
    assert a2 == pytest.approx(vne, rel=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_series_law_small_delta_limit_is_the_paper_expansion(dim):
    # mu_p(delta', a2) of the series law expanded in delta' reproduces the matrices of Eq. eq:A (3D) and
    # the 2D matrices of theory.derivation: rows 0-2 (orders delta'^0..2), columns a2^0..2
    A, B = moment_matrices(dim)
    dps = np.linspace(0.0, 0.004, 9)
    for p, matrix in ((2, A), (4, B)):
        basis = np.array([moment_basis(p, x, SeriesLaw(), dim) for x in dps])
        columns = [basis[:, 0, 0], basis[:, 0, 1] + basis[:, 1, 0], basis[:, 1, 1]]
        for n, y in enumerate(columns):
            fitted = np.polynomial.polynomial.polyfit(dps, y, 4)[:3]
            assert fitted == pytest.approx(matrix[:, n], rel=1e-6, abs=1e-9), (p, n)


@pytest.mark.parametrize("dim", [2, 3])
def test_elastic_limit(dim):
    elastic = ConstantLaw(1.0)
    for p in (2, 4, 6):
        assert mu(p, 0.0, 0.0, elastic, dim=dim) == pytest.approx(0.0, abs=1e-13)
    assert mu(2, 0.0, 0.3, elastic, a3=0.1, dim=dim) == pytest.approx(0.0, abs=1e-13)  # energy is conserved
    assert mu(4, 0.0, 0.1, elastic, dim=dim) > 0  # a Sonine deviation relaxes
    assert mu(2, 0.0, 0.0, SeriesLaw(), dim=dim) == pytest.approx(0.0, abs=1e-13)
    # the exact law is interpolated to 2e-11 (theory.laws), so its elastic limit holds to that accuracy
    assert mu(2, 0.0, 0.0, ExactLaw(), dim=dim) == pytest.approx(0.0, abs=1e-10)


def test_sonine_moment_matrix():
    L = sonine_moment_matrix(3)
    assert L[2, 0] == pytest.approx(15 / 4) and L[2, 1] == pytest.approx(15 / 4)  # <c^4> = 15/4 (1 + a2)
    assert L[3, 0] == pytest.approx(105 / 8)  # <c^6>_0
    assert L[2, 2] == pytest.approx(0.0, abs=1e-13)  # S3 is orthogonal to c^4
    L2 = sonine_moment_matrix(2)
    assert L2[2, 0] == pytest.approx(2.0) and L2[2, 1] == pytest.approx(2.0)  # d(d+2)/4 in 2D


def test_moment_table_matches_direct_quadrature():
    table = MomentTable(ExactLaw(), 0.4, orders=(2, 4, 6))
    for dp in (0.0, 0.0137, 0.2, 0.4):
        direct = np.array([moment_basis(p, dp, ExactLaw()) for p in (2, 4, 6)])
        assert table.basis(dp) == pytest.approx(direct, rel=1e-10, abs=1e-12)


def test_tabulated_ode_matches_direct_quadrature_ode():
    # the accuracy target: the tabulated moments change T and a2 by less than 1e-6 relative
    delta, s = 0.3, np.linspace(0.0, 20.0, 21)
    law = ExactLaw()
    theta, a = _moment_ode(delta, s, [0.0], 3, lambda dp, a: [mu(p, dp, a[0], law) for p in (2, 4)])
    tab = hcs_reduced(delta, s, "sonine_exact")
    assert tab["T_over_T0"].to_numpy() == pytest.approx(theta, rel=1e-6)
    assert tab["a2"].to_numpy() == pytest.approx(a[0], rel=1e-6, abs=1e-8)


def test_quadrature_variants_approach_the_paper_at_small_delta():
    # the paper drops O(delta'^3) in mu2: over a few collision times (little cooling) its ODE and
    # sonine_series differ by O(delta^3), so halving delta divides the gap by 8 (measured 7.82)
    s = np.linspace(0.0, 5.0, 11)
    gaps = []
    for delta in (0.005, 0.01):
        paper, series = hcs_reduced(delta, s), hcs_reduced(delta, s, "sonine_series")
        gaps.append(np.max(np.abs(series["T_over_T0"] / paper["T_over_T0"] - 1)))
    assert gaps[1] < 1e-5
    assert gaps[1] / gaps[0] == pytest.approx(8, rel=0.05)


def test_quadrature_variants_elastic_and_a3():
    s = np.linspace(0.0, 10.0, 11)
    for variant in ("sonine_exact", "sonine_series", "sonine3_exact"):
        df = hcs_reduced(0.0, s, variant)
        assert np.allclose(df["T_over_T0"], 1.0) and np.allclose(df["a2"], 0.0)
    df = hcs_reduced(0.1, s, "sonine3_exact", a2_0=0.05, a3_0=0.02)
    assert df["a2"].iloc[0] == pytest.approx(0.05) and df["a3"].iloc[0] == pytest.approx(0.02)
    assert abs(df["a3"].iloc[-1]) < 0.01  # relaxes within a few collisions


def test_restitution_law_factory():
    assert restitution_law("constant", 0.9).epsilon(0.3) == pytest.approx(0.9)
    with pytest.raises(ValueError, match="needs epsilon"):
        restitution_law("constant")
    with pytest.raises(ValueError, match="epsilon must lie"):
        ConstantLaw(1.5)
    with pytest.raises(ValueError, match="law must be one of"):
        restitution_law("hertz")


@pytest.mark.parametrize("dim", [2, 3])
def test_constant_restitution_theory(dim):
    # Haff's law with the van Noije-Ernst a2 against the moment equations with exact constant-eps moments:
    # after the relaxation they differ only by the first-Sonine error of a2 (a few per cent of a2)
    from theory.hcs import constant_restitution_variants, van_noije_ernst_a2

    eps = 0.8
    s = np.linspace(0.0, 40.0, 81)
    df = constant_restitution_variants(eps, s, dim=dim)
    M2, M4 = moment_basis(2, 0.0, ConstantLaw(eps), dim), moment_basis(4, 0.0, ConstantLaw(eps), dim)
    linear = (M4[0, 0] - (dim + 2) * M2[0, 0]) / ((dim + 2) * (M2[0, 0] + M2[0, 1] + M2[1, 0]) - M4[0, 1] - M4[1, 0])
    assert van_noije_ernst_a2(eps, dim) == pytest.approx(linear, rel=1e-12)
    assert df["a2_sonine_constant"].iloc[-1] == pytest.approx(van_noije_ernst_a2(eps, dim), rel=0.05)
    assert np.max(np.abs(df["T_over_T0_sonine_constant"] / df["T_over_T0_haff"] - 1)) < 0.005
    assert df["T_over_T0_haff"].iloc[0] == 1.0 and df["T_over_T0_haff"].iloc[-1] < 0.2
