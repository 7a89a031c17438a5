"""The split of DEM - paper into its parts, on constructed inputs where each part is known."""

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.attribution import FAMILY_PARTS, PARTS, attribution, attribution_times, summary_sentence
from hcs_pipeline.analysis.compare import compare, with_dsmc

S = np.linspace(0.0, 30.0, 121)


def _curve(T_factor, a2, err=0.0, n_seeds=None):
    df = pd.DataFrame(
        {
            "t_over_tauc0": S,
            "T_over_T0": T_factor / (1 + S / 10) ** 2,
            "a2": a2 + 0 * S,
            "a3": 0 * S,
            "T_over_T0_err": err + 0 * S,
            "a2_err": err + 0 * S,
            "a3_err": err + 0 * S,
        }
    )
    if n_seeds:
        df["n_seeds"] = n_seeds
    return df


def _theory(paper, series, exact):
    out = {"t_over_tauc0": S}
    for name, (f, a2) in {"numerical": paper, "sonine_series": series, "sonine_exact": exact}.items():
        curve = _curve(f, a2)
        out[f"T_over_T0_{name}"], out[f"a2_{name}"] = curve["T_over_T0"], curve["a2"]
    return pd.DataFrame(out)


def test_parts_are_the_differences_they_name_and_add_up():
    theory = _theory(paper=(1.00, 0.10), series=(0.90, 0.00), exact=(0.88, -0.01))
    dsmc_series, dsmc_exact = _curve(0.91, 0.005, 0.001), _curve(0.89, -0.005, 0.001)
    dem = _curve(0.87, -0.006, 0.002, n_seeds=4)
    table = attribution("c", dem, theory, dsmc_exact, dsmc_series)
    row = table[table.t_over_tauc0 == 20].iloc[0]
    paper_T = 1.0 / (1 + 2) ** 2
    # T parts are fractions of the paper's T
    assert row["T_over_T0_eps_series"] == pytest.approx(0.88 - 0.90)
    assert row["T_over_T0_delta_expansion"] == pytest.approx(0.90 - 1.00)
    assert row["T_over_T0_sonine_truncation"] == pytest.approx(0.91 - 0.90)
    assert row["T_over_T0_beyond_boltzmann"] == pytest.approx(0.87 - 0.89)
    assert row["T_over_T0_total"] == pytest.approx(0.87 - 1.00)
    # residual = (DSMC_exact - DSMC_series) - (sonine_exact - sonine_series): 0 here by construction
    assert row["T_over_T0_residual"] == pytest.approx((0.89 - 0.91) - (0.88 - 0.90), abs=1e-12)
    assert row["a2_residual"] == pytest.approx((-0.005 - 0.005) - (-0.01 - 0.0))
    total = row["a2_total"]
    assert total == pytest.approx(sum(row[f"a2_{p}"] for p in PARTS) + row["a2_residual"])
    # errors: DEM and DSMC in quadrature, relative to the paper's T for T
    assert row["T_over_T0_beyond_boltzmann_err"] == pytest.approx(np.hypot(0.002, 0.001) / paper_T)
    assert row["T_over_T0_eps_series_err"] == 0
    assert list(table["t_over_tauc0"]) == [5.0, 10.0, 20.0, 30.0]


def test_times_and_sentence_flag_a_cancellation():
    assert attribution_times(60) == [5.0, 10.0, 20.0, 60.0]
    assert attribution_times(8) == [5.0, 8.0]
    # two large parts of opposite sign, a small total: the sentence must say it is a cancellation
    theory = _theory(paper=(1.00, 0.0), series=(1.00, 0.0), exact=(0.95, 0.0))
    dem = _curve(1.0, 0.0, 0.001, n_seeds=4)
    row = attribution("c", dem, theory, _curve(1.0, 0.0, 0.001), _curve(1.05, 0.0, 0.001)).iloc[-1]
    text = summary_sentence(row, 0.1)
    assert "cancellation" in text and "-5 points from the series for epsilon(g)" in text
    calm = attribution(
        "c", dem, _theory((1.0, 0.0), (1.0, 0.0), (1.0, 0.0)), _curve(1.0, 0.0, 0.001), _curve(1.0, 0.0, 0.001)
    ).iloc[-1]
    assert "cancellation" not in summary_sentence(calm, 0.1)


def test_dsmc_rows_in_the_comparison_use_the_combined_error():
    theory = _theory((1.0, 0.0), (1.0, 0.0), (1.0, 0.0))
    dem = _curve(1.0, 0.0, 0.001, n_seeds=4)
    dem["T_over_T0"] *= 1.003
    reference = with_dsmc(theory, {"exact": _curve(1.0, 0.0, 0.001)})
    rows = compare("c", dem, reference, 5, 20)
    late = rows[(rows.variant == "dsmc_exact") & (rows.window == "late")].iloc[0]
    numerical = rows[(rows.variant == "numerical") & (rows.window == "late")].iloc[0]
    assert late["T_max_z"] == pytest.approx(numerical["T_max_z"] / np.sqrt(2), rel=1e-9)


def _family(times, quantity_rows):
    """extrapolation.csv rows of a family varying the stiffness only: {quantity: (limit - DSMC, share, slope)}."""
    rows = []
    for q, (limit_minus, share, slope) in quantity_rows.items():
        for t in times:
            rows.append(
                {
                    "t_over_tauc0": t,
                    "quantity": q,
                    "limit_minus_boltzmann": limit_minus,
                    "limit_minus_boltzmann_err": 0.001,
                    "share_collision_to_free_time": share,
                    "slope_collision_to_free_time": slope,
                    "slope_collision_to_free_time_err": abs(slope) / 4,
                }  # fmt: skip
            )
    return pd.DataFrame(rows)


def test_a_family_splits_the_part_beyond_boltzmann():
    theory = _theory(paper=(1.00, 0.10), series=(0.90, 0.00), exact=(0.88, -0.01))
    dsmc_series, dsmc_exact = _curve(0.91, 0.005, 0.001), _curve(0.89, -0.005, 0.001)
    dem = _curve(0.87, -0.006, 0.002, n_seeds=4)
    times = [5.0, 10.0, 20.0, 30.0]
    family = _family(times, {"T_over_T0": (0.004, -0.006, -0.6), "a2": (0.002, -0.001, -0.1)})
    table = attribution("c", dem, theory, dsmc_exact, dsmc_series, family=family)
    row = table[table.t_over_tauc0 == 20].iloc[0]
    paper_T = 1.0 / (1 + 2) ** 2
    assert row["T_over_T0_beyond_stiffness"] == pytest.approx(-0.006 / paper_T)
    assert row["T_over_T0_beyond_stiffness_err"] == pytest.approx(0.006 / 4 / paper_T)
    assert row["T_over_T0_beyond_density"] == 0  # the family does not vary the density
    assert row["T_over_T0_beyond_limit"] == pytest.approx(0.004 / paper_T)
    parts = sum(row[f"a2_{p}"] for p in FAMILY_PARTS)
    assert parts == pytest.approx(row["a2_beyond_boltzmann"]) and row["a2_beyond_off_fit"] == pytest.approx(-0.002)
    assert "the case's family gives" in summary_sentence(row, 0.1)
    plain = attribution("c", dem, theory, dsmc_exact, dsmc_series).iloc[0]
    assert np.isnan(plain["T_over_T0_beyond_limit"]) and "family" not in summary_sentence(plain, 0.1)
