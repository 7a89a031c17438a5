"""The exact Boltzmann transport coefficients of elastic hard spheres and disks (theory.chapman_enskog): the
anchors the transport study's elastic DSMC must reach, computed by the Sonine expansion and checked against
the literature's closed forms and decimals."""

import pytest

from theory import chapman_enskog
from theory.chapman_enskog import exact_elastic, sonine_ratio


def test_the_second_sonine_approximation_of_hard_spheres_is_chapman_and_cowlings():
    # Chapman & Cowling, 3rd ed., sec. 10.21: [mu]_2 = (1 + 3/202) [mu]_1, [lambda]_2 = (1 + 1/44) [lambda]_1
    assert sonine_ratio("eta", 3, order=2) == pytest.approx(1 + 3 / 202, abs=1e-12)
    assert sonine_ratio("kappa", 3, order=2) == pytest.approx(1 + 1 / 44, abs=1e-12)


def test_the_converged_hard_sphere_values_are_pekeris_and_altermans():
    # Pekeris & Alterman, PNAS 43, 998 (1957): 1.016034 and 1.025218, to their six decimals
    assert exact_elastic("eta", 3) == pytest.approx(1.016034, abs=6e-7)
    assert exact_elastic("kappa", 3) == pytest.approx(1.025218, abs=6e-7)


def test_the_hard_disk_anchors_of_the_2d_column():
    # computed: eta/eta0 = 1.021970, kappa/kappa0 = 1.029722 (order 8; the second approximation is 1 + 1/50 and
    # 1 + 1/38); Gass, J. Chem. Phys. 54, 1898 (1971), gives about 1.022 and 1.029
    assert sonine_ratio("eta", 2, order=2) == pytest.approx(1 + 1 / 50, abs=1e-12)
    assert sonine_ratio("kappa", 2, order=2) == pytest.approx(1 + 1 / 38, abs=1e-12)
    assert exact_elastic("eta", 2) == pytest.approx(1.021970, abs=2e-6)
    assert exact_elastic("kappa", 2) == pytest.approx(1.029722, abs=2e-6)
    assert exact_elastic("eta", 2) == pytest.approx(1.022, abs=1e-3)
    assert exact_elastic("kappa", 2) == pytest.approx(1.029, abs=1e-3)


@pytest.mark.parametrize("dim", [3, 2])
@pytest.mark.parametrize("kind", ["eta", "kappa"])
def test_the_ritz_values_rise_towards_the_limit_in_ever_smaller_steps(kind, dim):
    values = [sonine_ratio(kind, dim, order) for order in range(1, chapman_enskog.EXACT_ORDER + 1)]
    steps = [b - a for a, b in zip(values, values[1:], strict=False)]
    assert all(step > 0 for step in steps)
    assert all(later < 0.5 * earlier for earlier, later in zip(steps[1:], steps[2:], strict=False))
    assert steps[-1] < 3e-6  # so the last value is within about 2e-6 of the limit


@pytest.mark.parametrize("dim", [3, 2])
@pytest.mark.parametrize("kind", ["eta", "kappa"])
def test_the_source_projects_on_the_first_sonine_polynomial_only(kind, dim):
    # orthogonality of the Sonine polynomials under the Maxwell weight, evaluated by the module's own quadrature
    _, b = chapman_enskog._bracket_matrix(kind, 6, dim)
    assert abs(b[1:] / b[0]).max() < 1e-12


@pytest.mark.parametrize(
    "kwargs, field",
    [({"kind": "mu"}, "kind"), ({"kind": "eta", "dim": 4}, "dim"), ({"kind": "eta", "order": 0}, "order")],
)
def test_bad_arguments_are_refused_by_name(kwargs, field):
    with pytest.raises(ValueError, match=field):
        sonine_ratio(**kwargs)
