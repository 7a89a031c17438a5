"""Part (iv) split into shares (hcs_pipeline.beyond): the bookkeeping of the split."""

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.beyond import SHARES, beyond_boltzmann

TIMES = np.array([0.0, 5.0, 10.0, 20.0])
DEM_SHARES = {
    "share_rate": 0.004,
    "share_impact": -0.002,
    "share_realised": 0.003,
    "share_uncounted": -0.001,
    "share_stored": 0.0005,
}
SIZE_SHARES = {"share_rate": -0.001, "share_impact": -0.0015}


def _frame(T, columns, err=1e-3):
    out = {"t_over_tauc0": TIMES, "T_over_T0": np.full(len(TIMES), T), "T_over_T0_err": err}
    for column, value in columns.items():
        out[column], out[f"{column}_err"] = np.full(len(TIMES), value), err
    return pd.DataFrame(out)


def _dem(T, flow):
    shares = {**DEM_SHARES, "share_flow": flow}
    ratios = {c: 1.0 for c in ("rate_ratio", "g1_ratio", "g2_ratio", "g3_ratio", "realised_ratio")}
    return _frame(T, {**shares, **ratios, "T_rebuilt_over_T0": T * np.exp(-sum(shares.values()))})


def _size(T):
    return _frame(T, {**SIZE_SHARES, "T_rebuilt_over_T0": T * np.exp(-sum(SIZE_SHARES.values()))})


def test_the_shares_and_remainder_add_up_to_part_iv():
    boltzmann, sized = 0.5, 0.5 * (1 - 0.0025)
    dem = 0.5 * 1.012
    row = beyond_boltzmann("c", _dem(dem, 0.006), _frame(boltzmann, {}), _size(sized), [10.0]).iloc[0]
    assert row["beyond"] == pytest.approx(0.012)
    # the diagnosed shares are measured against the DSMC of the same N, which has them too
    assert row["collision_rate"] == pytest.approx(0.004 - -0.001)
    assert row["impact_speeds"] == pytest.approx(-0.002 - -0.0015)
    assert row["finite_n"] == pytest.approx(-0.0025)
    assert row["sum_of_shares"] == pytest.approx(sum(row[s] for s in SHARES))
    assert row["sum_of_shares"] + row["remainder"] == pytest.approx(row["beyond"], abs=2e-4)  # first order
    assert row["collision_rate_err"] == pytest.approx(np.hypot(1e-3, 1e-3))


def test_a_dem_gas_without_defects_has_no_remainder():
    """A DEM gas that is the Boltzmann gas of its N, plus what its diagnostics measured, has remainder 0."""
    sized = 0.49
    flow = 0.01
    shares = sum(DEM_SHARES.values()) + flow
    dem = sized * np.exp(shares - sum(SIZE_SHARES.values()))
    row = beyond_boltzmann("c", _dem(dem, flow), _frame(0.5, {}), _size(sized), [20.0]).iloc[0]
    assert row["remainder"] == pytest.approx(0.0, abs=1e-12)
