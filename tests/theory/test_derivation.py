"""theory.derivation: the J integrals against quadrature and Monte Carlo, and every derived
coefficient against the package's closed forms (which carry the errata corrections)."""

import math

import numpy as np
import pytest
from numpy.polynomial.hermite import hermgauss
from scipy import integrate

sp = pytest.importorskip("sympy")
from theory import derivation as D  # noqa: E402
from theory.coefficients import OMEGA0, OMEGA1, table  # noqa: E402
from theory.moments import moment_matrices  # noqa: E402
from theory.printed import PRINTED_CLOSED_FORM  # noqa: E402

# (k, l, m, n, p, alpha): all three n, the three alphas the derivation uses, both parities
INDICES = [
    (0, 0, 0, 0, 0, 0),
    (0, 0, 0, 0, 2, 0),
    (2, 0, 0, 0, 2, 0),
    (0, 2, 2, 0, 0, 0),
    (2, 2, 0, 0, 1, 0),
    (0, 0, 0, 0, 2, 0.2),
    (0, 4, 0, 0, 2, 0.2),
    (2, 2, 2, 0, 3, 0.2),
    (4, 0, 0, 0, 4, 0.4),
    (0, 0, 1, 1, 1, 0),
    (2, 0, 1, 1, 1, 0.2),
    (0, 2, 1, 1, 3, 0.4),
    (0, 0, 3, 1, 1, 0.2),
    (0, 0, 0, 2, 0, 0),
    (0, 0, 0, 2, 2, 0.2),
    (2, 0, 2, 2, 2, 0.4),
    (0, 2, 0, 2, 4, 0.2),
    (0, 0, 1, 0, 2, 0.2),  # odd m with n = 0 vanishes by symmetry
]


def _j_quadrature(k, l, m, n, p, alpha, d):
    """J by quadrature, independent of the closed forms: e fixed along the last axis (factor Omega_d),
    Gauss-Hermite in C (weight exp(-2C^2), exact for polynomials), the radial part of c12 by quad and
    its direction by (dbl)quad over the half-sphere where c12.e < 0."""
    y, w = hermgauss(8)  # exact for the polynomial degrees in INDICES (<= 15)
    grids = np.meshgrid(*([y] * d), indexing="ij")
    C = np.stack([g.ravel() for g in grids], axis=1) / math.sqrt(2)
    weights = np.prod(np.meshgrid(*([w] * d), indexing="ij"), axis=0).ravel() * 2 ** (-d / 2)
    c_norm2 = np.sum(C**2, axis=1)

    def angular(unit):
        poly = c_norm2 ** (k / 2) * (C @ unit) ** m * C[:, -1] ** n
        return abs(unit[-1]) ** (1 + alpha) * unit[-1] ** p * np.dot(weights, poly)

    radial = integrate.quad(
        lambda r: r ** (d + l + m + p + alpha) * math.exp(-r * r / 2), 0, np.inf, epsabs=0, epsrel=1e-13
    )[0]
    if d == 3:
        ang = integrate.dblquad(
            lambda phi, th: (
                math.sin(th)
                * angular(np.array([math.sin(th) * math.cos(phi), math.sin(th) * math.sin(phi), math.cos(th)]))
            ),
            math.pi / 2,
            math.pi,
            0,
            2 * math.pi,
            epsabs=1e-13,
            epsrel=1e-11,
        )[0]
    else:
        ang = integrate.quad(
            lambda th: angular(np.array([math.cos(th), math.sin(th)])),
            math.pi,
            2 * math.pi,
            epsabs=1e-13,
            epsrel=1e-12,
            limit=200,
        )[0]
    surface = 2 * math.pi ** (d / 2) / math.gamma(d / 2)
    return surface * math.pi ** (-d) * radial * ang


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("idx", INDICES, ids=str)
def test_j_formula_quadrature(idx, d):
    k, l, m, n, p, alpha = idx
    exact = float(D.j_integral(k, l, m, n, p, sp.nsimplify(alpha), d))
    numeric = _j_quadrature(k, l, m, n, p, alpha, d)
    assert exact == pytest.approx(numeric, rel=1e-8, abs=1e-10)


def _sample(d, size, seed):
    rng = np.random.default_rng(seed)
    c1 = rng.normal(0, math.sqrt(0.5), (size, d))  # phi(c) = pi^(-d/2) exp(-c^2)
    c2 = rng.normal(0, math.sqrt(0.5), (size, d))
    e = rng.normal(size=(size, d))
    e /= np.linalg.norm(e, axis=1, keepdims=True)
    return c1, c2, e


@pytest.mark.parametrize("d", [2, 3])
def test_j_formula_monte_carlo(d):
    size = 400_000
    c1, c2, e = _sample(d, size, seed=d)
    C, g = (c1 + c2) / 2, c1 - c2
    ge, Ce, Cg = np.sum(g * e, 1), np.sum(C * e, 1), np.sum(C * g, 1)
    surface = 2 * math.pi ** (d / 2) / math.gamma(d / 2)
    for k, l, m, n, p, alpha in INDICES[::3]:
        f = (
            surface
            * (ge < 0)
            * np.abs(ge) ** (1 + alpha)
            * np.sum(C * C, 1) ** (k / 2)
            * np.sum(g * g, 1) ** (l / 2)
            * Cg**m
            * Ce**n
            * ge**p
        )
        mean, err = f.mean(), f.std(ddof=1) / math.sqrt(size)
        exact = float(D.j_integral(k, l, m, n, p, sp.nsimplify(alpha), d))
        assert abs(mean - exact) < 4.5 * err, (k, l, m, n, p, alpha, mean, err, exact)


def test_mu2_first_order_monte_carlo():
    # Erratum E1: mu2 = omega0 delta' + O(delta'^2) with omega0 = 6.4857 (including C1), not 5.6228
    d, size, dp = 3, 1_000_000, 1e-3
    c1, c2, e = _sample(d, size, seed=11)
    ge = np.sum((c1 - c2) * e, 1)
    eps = 1 - table(3)["C1"] * dp * np.abs(ge) ** 0.2 + 0.6 * (table(3)["C1"] * dp) ** 2 * np.abs(ge) ** 0.4
    # Delta(c1^2 + c2^2) = -(1 - eps^2)/2 ge^2, mu2 = -(1/2) <Theta |ge| Delta> integrated over e
    f = 4 * math.pi * (ge < 0) * np.abs(ge) * (1 - eps**2) / 4 * ge**2
    estimate, err = f.mean() / dp, f.std(ddof=1) / math.sqrt(size) / dp
    bias = OMEGA1 * dp  # the second-order term
    assert abs(estimate - OMEGA0) < 4 * err + bias
    assert abs(estimate - PRINTED_CLOSED_FORM[(3, "omega0")]) > 20 * err


@pytest.fixture(scope="module", params=[3, 2])
def derived(request):
    return request.param, D.derive(request.param)


KEYS = ["a21", "a22", "eta1", "eta2", "kappa1", "kappa2", "mu1", "mu2", "zeta1", "zeta2", "omega2", "q0"]


def test_derived_coefficients_equal_closed_forms(derived):
    dim, result = derived
    closed = table(dim)
    for key in KEYS:
        assert D.evaluate(result[key]) == pytest.approx(closed[key], rel=1e-10, abs=1e-12), key


def test_derived_matrices_equal_package_matrices(derived):
    dim, result = derived
    A, B = moment_matrices(dim)
    assert np.array(D.evaluate(result["A"])) == pytest.approx(A, rel=1e-10, abs=1e-12)
    assert np.array(D.evaluate(result["B"])) == pytest.approx(B, rel=1e-10, abs=1e-12)


def test_derived_3d_matches_printed_closed_forms_exactly():
    result = D.paper_form(D.derive(3))
    w0, w1, s = D.OMEGA0_SYMBOL, D.OMEGA1_SYMBOL, sp.sqrt(2 * sp.pi)
    R = sp.Rational
    expected = {  # Eqs. eq:A, eq:Omega_www, eq:u0u1u2_kappa_vis, a2adiab, eta1eta2, kappa12visco
        "A": [[0, 0, 0], [w0, R(6, 25) * w0, R(21, 2500) * w0], [-w1, -R(119, 400) * w1, -R(4641, 640000) * w1]],
        "B": [
            [0, 4 * s, s / 8],
            [R(28, 5) * w0, R(903, 125) * w0, -R(567, 12500) * w0],
            [-R(77, 10) * w1, -R(476973, 44000) * w1, R(4459833, 70400000) * w1],
        ],
        "a21": -3 * w0 / (20 * s),
        "a22": R(12063, 640000) * w0**2 / sp.pi + R(27, 40) * w1 / s,
        "eta1": R(359, 3840) * s / sp.pi * w0,
        "eta2": R(41881, 2304000) * w0**2 / sp.pi - R(567, 28160) * w1 * s / sp.pi,
        "kappa1": R(487, 6400) * s * w0 / sp.pi,
        "kappa2": (R(2872113, 51200000) * w0**2 + R(78939, 140800) * s * w1) / sp.pi,
        "mu1": R(19, 80) * w0 * s / sp.pi,
        # erratum E2: the printed closed form has -1/40
        "mu2": (R(58813, 640000) * w0**2 + R(1, 40) * s * w1) / sp.pi,
    }
    for key, value in expected.items():
        assert (
            sp.simplify(sp.Matrix(result[key]) - sp.Matrix(value)) == sp.zeros(*sp.Matrix(value).shape)
            if key in ("A", "B")
            else sp.simplify(result[key] - value) == 0
        ), key
    w = result["w"]
    assert [w["w0"], w["w0_a2"], w["w1"], w["w1_a2"], w["w2"], w["w2_a2"]] == [
        4 * s,
        -s / 8,
        w0 / 15,
        -w0 / 500,
        R(97, 165) * w1,
        -R(679, 44000) * w1,
    ]
    u = result["u"]
    assert [u["u0"], u["u0_a2"], u["u1"], u["u1_a2"], u["u2"], u["u2_a2"]] == [
        4 * s,
        s / 8,
        R(17, 5) * w0,
        -R(9, 500) * w0,
        R(1817, 440) * w1,
        -R(1113, 352000) * w1,
    ]


def test_elastic_law_gives_elastic_values():
    result = D.derive(3, D.ELASTIC)
    for key in ("a21", "a22", "eta1", "eta2", "kappa1", "kappa2", "mu1", "mu2", "zeta1", "zeta2"):
        assert result[key] == 0, key
    assert D.paper_form(result["eta0_prefactor"]) == sp.Rational(5, 16) / sp.sqrt(sp.pi)  # Eq. etaelastic
    assert D.paper_form(result["kappa0_prefactor"]) == sp.Rational(75, 64) / sp.sqrt(sp.pi)  # Eq. kapelastic
    two_d = D.paper_form(D.derive(2, D.ELASTIC))
    assert two_d["eta0_prefactor"] == 1 / (2 * sp.sqrt(sp.pi))  # Eq. eq:eta012_2D_visco
    assert two_d["kappa0_prefactor"] == 2 / sp.sqrt(sp.pi)  # Eq. eq:kappa012_2D_visco
    # collision moments of elastic spheres: only the a2 terms of mu4 survive
    assert all(x == 0 for row in result["A"] for x in row)
    assert result["B"][1] == [0, 0, 0] and result["B"][2] == [0, 0, 0]


@pytest.mark.parametrize("dim, expected", [(3, -1 / 4), (2, -1 / 2)])
def test_another_restitution_law_constant_epsilon(dim, expected):
    # exponent 0 makes epsilon = 1 - x a constant; the adiabatic condition is then the stationary state
    # of van Noije & Ernst (1998), a2 = 16(1-e)(1-2e^2) / (9 + 24d - e(41 - 8d) + 30(1-e)e^2),
    # which is -(1-e)/(2(d-1)) to first order in 1-e: -1/4 in 3D, -1/2 in 2D
    law = D.RestitutionLaw(sp.Integer(0), (-1, 0))
    result = D.derive(dim, law)
    assert D.evaluate(result["a21"], law) == pytest.approx(expected, rel=1e-12)
