"""theory.transport_quadrature: the first-Sonine Chapman-Enskog coefficients with quadrature collision
integrals, checked against the exact derivation (theory.derivation, sympy) where both apply:

- at delta' = 0 the collision integrals W = -Omega_eta and U = -Omega_kappa (and their a2 parts) are the
  derivation's w0, u0;
- for the paper's series law their slopes in delta' are its w1, u1 (the law is the derivation's, so the two
  agree to every order the derivation keeps);
- solved without truncation, the coefficients' Taylor series at small delta' are Table I's
  (eta1 ... zeta2) and the adiabatic a2's (a21, a22);
- the solution does not depend on where its start (see the module) is put.
"""

import numpy as np
import pytest

from theory import derivation, transport_quadrature
from theory.coefficients import table
from theory.hcs import cooling_rate
from theory.laws import ConstantLaw, ExactLaw, SeriesLaw
from theory.structure import collision_units
from theory.transport import reduced_coefficient


@pytest.fixture(scope="module", params=[3, 2])
def derived(request):
    dim = request.param
    return dim, derivation.evaluate(derivation.derive(dim))


def test_the_elastic_collision_integrals_are_the_derivations(derived):
    dim, d = derived
    W0, W0_a2, U0, U0_a2 = transport_quadrature.omega_integrals(0.0, SeriesLaw(), dim)
    expected = (d["w"]["w0"], d["w"]["w0_a2"], d["u"]["u0"], d["u"]["u0_a2"])
    assert (W0, W0_a2, U0, U0_a2) == pytest.approx(expected, rel=1e-11)


def test_the_first_order_collision_integrals_are_the_derivations(derived):
    # W = w0 + w1 delta' - w2 delta'^2 + ...: (W(h) - W(0)) / h + w2 h = w1 + O(h^2)
    dim, d = derived
    h = 1e-3
    at_h = transport_quadrature.omega_integrals(h, SeriesLaw(), dim)
    at_0 = transport_quadrature.omega_integrals(0.0, SeriesLaw(), dim)
    for i, (family, key) in enumerate([("w", "w"), ("w", "w_a2"), ("u", "u"), ("u", "u_a2")]):
        first, second = d[family][key.replace(family, f"{family}1")], d[family][key.replace(family, f"{family}2")]
        slope = (at_h[i] - at_0[i]) / h + second * h
        assert slope == pytest.approx(first, rel=2e-4, abs=1e-6), (key, slope, first)


@pytest.mark.parametrize("dim", [3, 2])
def test_the_solution_expands_to_table_I(dim):
    # (f(x) - f(0)) / x = c1 + c2 x + O(x^2): a quadratic through delta' = 0.0005 ... 0.004 gives c1 and c2,
    # c2 to a few 1e-3 of the larger of the two (the fit's truncation and the collocation's 1e-9 over x^2)
    c = table(dim)
    x = np.linspace(0.0, 0.004, 9)
    for name, first, second, at_zero in [
        ("eta", "eta1", "eta2", 1.0),
        ("kappa", "kappa1", "kappa2", 1.0),
        ("mu", "mu1", "mu2", 0.0),
        ("zeta", "zeta1", "zeta2", 0.0),  # Table I's fourth row
        ("a2", "a21", "a22", 0.0),
    ]:
        values = transport_quadrature.first_sonine(name, x, SeriesLaw(), dim)
        assert values[0] == pytest.approx(at_zero, abs=1e-8), name  # collocation: a few 1e-9
        fit = np.polyfit(x[1:], (values[1:] - values[0]) / x[1:], 2)[::-1]
        assert fit[0] == pytest.approx(c[first], rel=1e-5), name
        assert fit[1] == pytest.approx(c[second], abs=5e-3 * max(abs(c[first]), abs(c[second]))), name


def test_the_solution_forgets_where_it_starts():
    # solved from 2 x 0.35 and from 2 x 0.5 down: the same coefficients on [0, 0.35], to 1e-5 of them up to
    # 0.3; at 0.35, where the start at 0.7 is least forgotten, they differ by 3.4e-5 (mu, measured): far below
    # the DSMC's resolution (3e-3), and bounded here at 1e-4

    x = np.linspace(0.0, 0.35, 8)
    for name in ("eta", "kappa", "mu"):
        near = transport_quadrature.first_sonine(name, x, ExactLaw(), delta_prime_max=0.35)
        far = transport_quadrature.first_sonine(name, x, ExactLaw(), delta_prime_max=0.5)
        assert near[x <= 0.3] == pytest.approx(far[x <= 0.3], rel=1e-5), name
        assert near == pytest.approx(far, rel=1e-4), name


@pytest.mark.parametrize("dim", [3, 2])
def test_table_Is_cooling_coefficient_is_the_cooling_rate_in_its_units(dim):
    # zeta eta0 / (n T) = (d + 2)/4 zeta tau_c: Eq. eq:zetax against Eq. zetavisco (theory.hcs.cooling_rate at
    # B tau_c(0), T = T0), to roundoff
    dp = np.array([0.01, 0.1, 0.3])
    rate = cooling_rate(collision_units(dim), dp, dim)
    assert reduced_coefficient("zeta", dp, dim) == pytest.approx((dim + 2) / 4 * rate, rel=1e-13)


@pytest.mark.parametrize("dim", [3, 2])
def test_the_cooling_coefficient_at_the_adiabatic_a2_is_the_first_sonine_one(dim):
    for dp in (0.05, 0.3):
        a2 = float(transport_quadrature.first_sonine("a2", dp, ExactLaw(), dim))
        at = transport_quadrature.first_sonine_zeta_at(dp, a2, ExactLaw(), dim)
        assert at == pytest.approx(float(transport_quadrature.first_sonine("zeta", dp, ExactLaw(), dim)), rel=1e-7)
        # and a2 matters: 0.01 more a2 cools the gas faster by about 3/16 of it (mu_2's a2 term)
        assert transport_quadrature.first_sonine_zeta_at(dp, a2 + 0.01, ExactLaw(), dim) > at * 1.001


def test_the_elastic_gas_has_the_elastic_coefficients():
    for law in (ExactLaw(), ConstantLaw(1.0)):
        values = [float(transport_quadrature.first_sonine(n, 0.0, law)) for n in ("eta", "kappa", "mu")]
        assert values == pytest.approx([1.0, 1.0, 0.0], abs=1e-10), law


@pytest.mark.fault("theory input")
def test_bad_arguments_name_the_field():
    with pytest.raises(ValueError, match="delta_prime"):
        transport_quadrature.first_sonine("eta", 0.6, ExactLaw())
    with pytest.raises(ValueError, match="delta_prime_max"):
        transport_quadrature.first_sonine("eta", 0.1, ExactLaw(), delta_prime_max=1.0)
    with pytest.raises(ValueError, match="name"):
        transport_quadrature.first_sonine("xi", 0.1, ExactLaw())
