"""The paper's claims, tested on constructed data where each verdict is known."""

import numpy as np
import pandas as pd

from hcs_pipeline.analysis.claims import CLAIMS, evaluate_claims

S = np.linspace(0.0, 40.0, 161)


def _case(name, delta, a2_exact, a2_adiabatic, a2_numerical=None, T_lin_factor=1.0, a2_start=None):
    """A case whose DSMC has a2 = a2_exact (relaxing from a2_start), the paper's ODE a2_numerical."""
    T = 1 / (1 + S / 10) ** 2
    a2 = np.full(S.size, a2_exact, dtype=float)
    if a2_start is not None:
        a2 = a2_exact + (a2_start - a2_exact) * np.exp(-S / 1.0)
    dsmc = pd.DataFrame({"t_over_tauc0": S, "T_over_T0": T, "T_over_T0_err": 1e-3 * T, "a2": a2, "a2_err": 0.004})
    numerical = a2_adiabatic if a2_numerical is None else a2_numerical
    theory = pd.DataFrame(
        {
            "t_over_tauc0": S,
            "T_over_T0_adiabatic": T,
            "T_over_T0_numerical": T,
            "a2_adiabatic": np.full(S.size, a2_adiabatic),
            "a2_numerical": np.full(S.size, numerical),
            "T_over_T0_linear": T * T_lin_factor,
            "a2_linear": np.zeros(S.size),
        }
    )
    return {"name": name, "delta": delta, "dimension": 3, "theory": theory, "dsmc": dsmc}


RESTITUTION = pd.DataFrame({"g": [0.1, 1.0, 10.0], "eps_liggghts": [0.85, 0.76, 0.66]})


def test_every_claim_has_a_verdict_from_the_numbers():
    cases = [
        _case("a", 0.05, -0.01, -0.011, T_lin_factor=1.02),
        _case("b", 0.2, -0.02, -0.019, T_lin_factor=1.10),
        _case("c", 0.1, -0.015, -0.015, T_lin_factor=1.05, a2_start=0.1),
    ]
    table = evaluate_claims(cases, RESTITUTION, 0.2, 1.0).set_index("claim")
    assert list(table.index) == list(CLAIMS.values())
    for claim in ("adiabatic_small_delta", "adiabatic_up_to_02", "adiabatic_temperature"):
        assert table.loc[CLAIMS[claim], "verdict"] == (
            "holds within the paper's theory; holds against the Boltzmann solution"
        ), claim
    for claim in ("linear_fails", "fast_relaxation", "epsilon_at_02"):
        assert table.loc[CLAIMS[claim], "verdict"] == "holds", claim
    assert "0.760" in table.loc[CLAIMS["epsilon_at_02"], "number"]
    assert "collisions" in table.loc[CLAIMS["fast_relaxation"], "number"]


def test_claims_that_fail_or_cannot_be_tested_say_so():
    # the paper's adiabatic a2 agrees with its own ODE but not with the Boltzmann solution
    split = evaluate_claims([_case("e", 0.2, -0.02, 0.05, a2_numerical=0.051)], RESTITUTION, 0.2, 1.0)
    assert split.set_index("claim").loc[CLAIMS["adiabatic_up_to_02"], "verdict"] == (
        "holds within the paper's theory; fails against the Boltzmann solution"
    )
    cases = [_case("b", 0.3, -0.02, 0.1, T_lin_factor=1.10), _case("d", 0.15, -0.02, -0.02, T_lin_factor=1.20)]
    table = evaluate_claims(cases, RESTITUTION, 0.1, 1.0).set_index("claim")
    assert table.loc[CLAIMS["adiabatic_small_delta"], "verdict"].startswith("not tested")
    assert table.loc[CLAIMS["fast_relaxation"], "verdict"].startswith("not tested")
    assert table.loc[CLAIMS["epsilon_at_02"], "verdict"].startswith("not tested")
    assert table.loc[CLAIMS["linear_fails"], "verdict"] == "fails"  # the larger delta has the smaller gap
