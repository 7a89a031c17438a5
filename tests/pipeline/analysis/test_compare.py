"""Theory on the simulation grid, comparison statistics and verdicts."""

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.compare import LIMIT_WINDOW, compare, compare_limit, predict
from theory.hcs import VARIANTS


def _ensemble(theory, variant, T_shift=0.0, a2_shift=0.0, n_seeds=4):
    return pd.DataFrame(
        {
            "t_over_tauc0": theory["t_over_tauc0"],
            "T_over_T0": theory[f"T_over_T0_{variant}"] * (1 + T_shift),
            "T_over_T0_err": 1e-3,
            "a2": theory[f"a2_{variant}"] + a2_shift,
            "a2_err": 0.005,
            "n_seeds": n_seeds,
        }
    )


def test_predict_columns_and_initial_values():
    theory = predict(0.1, np.linspace(0, 30, 61), a2_0=0.02)
    for v in ("numerical", "adiabatic", "linear"):
        assert theory[f"T_over_T0_{v}"].iloc[0] == pytest.approx(1.0)
    assert theory["a2_numerical"].iloc[0] == pytest.approx(0.02)


def test_theory_compared_with_itself_agrees_and_shift_deviates():
    theory = predict(0.1, np.linspace(0, 30, 61), a2_0=0.0)
    same = compare("c", _ensemble(theory, "numerical"), theory, 5, 20)
    row = same[(same.variant == "numerical") & (same.window == "late")].iloc[0]
    assert row["T_max_rel_dev"] == pytest.approx(0) and row["verdict"].startswith("agrees")
    shifted = compare("c", _ensemble(theory, "numerical", T_shift=0.02, a2_shift=0.02), theory, 5, 20)
    row = shifted[(shifted.variant == "numerical") & (shifted.window == "late")].iloc[0]
    assert row["T_max_rel_dev"] == pytest.approx(0.02, rel=1e-9)
    assert row["a2_rms_z"] == pytest.approx(4.0, rel=1e-9)
    assert row["verdict"].startswith("deviates") and "a2 off" in row["verdict"]
    assert set(shifted.window) == {"early", "late"} and len(shifted) == 2 * len(VARIANTS)


def test_windows_and_single_seed():
    theory = predict(0.1, np.linspace(0, 10, 41), a2_0=0.0)
    df = compare("c", _ensemble(theory, "adiabatic", n_seeds=1), theory, 5, 20)
    late = df[df.window == "late"]
    assert (late["verdict"].str.contains("window empty")).all()
    early = df[df.window == "early"]
    assert (early["n_points"] == 20).all()  # 0 < t <= 5 on a grid of 0.25
    assert (early["verdict"] == "no error bars (one seed)").all()


def test_the_extrapolated_limit_is_compared_at_the_fit_times_where_the_gas_was_homogeneous():
    grid = np.linspace(0, 30, 61)
    theory = pd.DataFrame({"t_over_tauc0": grid, "T_over_T0_haff": 1 / (1 + 0.1 * grid), "a2_haff": 0 * grid})
    times = [5.0, 10.0, 20.0, 30.0]
    rows = [
        {"quantity": q, "t_over_tauc0": t, "limit": value, "limit_err": err, "homogeneous": t < 25}
        for t in times
        for q, value, err in (("T_over_T0", 1.02 / (1 + 0.1 * t), 0.002), ("a2", 0.01, 0.005))
    ]
    row = compare_limit("c", pd.DataFrame(rows), theory, 4).iloc[0]
    assert row["window"] == LIMIT_WINDOW and row["n_points"] == 3 and row["t_to"] == 20.0
    assert row["homogeneous_until"] == 30.0  # the first fit time with a member out of the homogeneous state
    assert row["T_max_rel_dev"] == pytest.approx(0.02)
    assert row["T_max_z"] == pytest.approx(0.02 / (1 + 0.1 * 5) / 0.002)  # largest at the earliest time
    assert row["a2_rms_z"] == pytest.approx(2.0) and row["verdict"].startswith("deviates")
