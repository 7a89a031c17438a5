"""From the sums LIGGGHTS reduces to T(t), a2(t), a3(t); and averages over independent seeds.

a2 and a3 are the Sonine projections of ``theory.sonine.sonine_coefficient``.
"""
import math

import numpy as np
import pandas as pd

from theory.sonine import sonine_coefficient

__all__ = ["MomentError", "read_moments", "timeseries", "ensemble",
           "MOMENTUM_TOLERANCE"]

#: Largest allowed |total momentum| / (N m v_T(0)): the periodic gas conserves momentum exactly.
MOMENTUM_TOLERANCE = 1e-8
_COLUMNS = ["step", "sum_vx", "sum_vy", "sum_vz", "sum_v2", "sum_v4", "sum_v6", "n_contact"]


class MomentError(RuntimeError):
    """Moments that cannot come from a valid run (non-finite values, momentum drift)."""


def read_moments(path):
    """moments.txt of in.hcs (a title line, then one row per sample)."""
    df = pd.read_csv(path, sep=r"\s+", skiprows=1, names=_COLUMNS)
    if df.empty:
        raise MomentError(f"{path}: no samples")
    return df


def timeseries(moments, initial, setup):
    """Per-run table: t, t_over_tauc0, T_over_T0, a2, a3, contact_fraction.

    ``moments``: DataFrame of :func:`read_moments`; ``initial``: dict of the t = 0 sums (same keys).
    Raises MomentError on non-finite sums or momentum drift.
    """
    first = pd.DataFrame([{**{k: initial[k] for k in _COLUMNS[1:7]}, "step": 0, "n_contact": 0}])
    df = pd.concat([first, moments], ignore_index=True)
    values = df[_COLUMNS[1:7]].to_numpy(dtype=float)
    if not np.all(np.isfinite(values)):
        bad = df.loc[~np.isfinite(values).all(axis=1), "step"].iloc[0]
        raise MomentError(f"non-finite moments at step {bad}")
    N, m = setup.particles, setup.material.mass
    v_T0 = math.sqrt(2 * setup.T0 / m)
    drift = np.linalg.norm(values[:, :3], axis=1) / (N * v_T0)
    if np.max(drift) > MOMENTUM_TOLERANCE:
        i = int(np.argmax(drift))
        raise MomentError(f"momentum drift {drift[i]:.3g} (> {MOMENTUM_TOLERANCE}) at step {int(df['step'][i])}")
    mean_v2 = values[:, 3] / N
    v_T2 = 2 / 3 * mean_v2  # v_T^2 = 2T/m with T = m <v^2> / 3
    x_moments = np.stack([np.ones(len(df)), mean_v2 / v_T2, values[:, 4] / N / v_T2 ** 2,
                          values[:, 5] / N / v_T2 ** 3], axis=1)
    return pd.DataFrame({
        "t": df["step"].to_numpy() * setup.dt,
        "t_over_tauc0": df["step"].to_numpy() * setup.dt / setup.tauc0,
        "T_over_T0": m * mean_v2 / 3 / setup.T0,
        "a2": sonine_coefficient(2, x_moments),
        "a3": sonine_coefficient(3, x_moments),
        "contact_fraction": df["n_contact"].to_numpy() / N,
    })


def ensemble(runs):
    """Average per-seed timeseries (same time grid) with standard errors of the mean.

    Columns: t, t_over_tauc0, then X and X_err for T_over_T0, a2, a3, contact_fraction; n_seeds.
    With one seed the errors are NaN.
    """
    grid = runs[0]["t_over_tauc0"].to_numpy()
    for r in runs[1:]:
        if len(r) != len(grid) or not np.allclose(r["t_over_tauc0"], grid):
            raise ValueError("seeds of one case must share the time grid")
    out = {"t": runs[0]["t"].to_numpy(), "t_over_tauc0": grid}
    for col in ("T_over_T0", "a2", "a3", "contact_fraction"):
        stack = np.stack([r[col].to_numpy() for r in runs])
        out[col] = stack.mean(axis=0)
        out[f"{col}_err"] = (stack.std(axis=0, ddof=1) / math.sqrt(len(runs)) if len(runs) > 1
                             else np.full(len(grid), np.nan))
    out["n_seeds"] = len(runs)
    return pd.DataFrame(out)
