"""Theory on the simulation's time grid, and the comparison statistics with a verdict in words."""

import math

import numpy as np
import pandas as pd

from theory.hcs import CONSTANT_VARIANTS, VARIANTS, hcs_variants

from ..rundata.columns import column, dsmc_variant, err, variants_with_errors
from ..rundata.tables import at

__all__ = ["predict", "with_dsmc", "compare", "compare_limit", "LIMIT_WINDOW", "T_Z_LIMIT", "A2_Z_LIMIT"]

#: A theory "agrees" when its T/T0 stays within this many standard errors of the seed average ...
T_Z_LIMIT = 3.0
#: ... and the root-mean-square deviation of a2, in units of its standard error, stays below this.
A2_Z_LIMIT = 2.0
#: The window of the rows that compare a family's DEM extrapolated to the hard-sphere, dilute limit.
LIMIT_WINDOW = "hard-sphere dilute limit"


def predict(delta, t_over_tauc0, a2_0, dim=3):
    """theory.csv: T/T0 and a2 of every theory variant (theory.hcs.VARIANTS) defined in ``dim`` on the grid."""
    return hcs_variants(delta, t_over_tauc0, a2_0, dim)


def with_dsmc(theory, dsmc_runs):
    """theory.csv plus the DSMC references ``{law: DataFrame}`` interpolated onto its grid, as variants
    ``columns.dsmc_variant(law)`` with their standard errors (``T_over_T0_dsmc_<law>_err``, ...)."""
    out = theory.copy()
    s = out["t_over_tauc0"].to_numpy()
    for law, df in dsmc_runs.items():
        for q in ("T_over_T0", "a2", "a3"):
            out[column(q, dsmc_variant(law))] = at(df, q, s)
            out[err(column(q, dsmc_variant(law)))] = at(df, err(q), s)
    return out


def _variants(theory):
    theories = [v for v in (*VARIANTS, *CONSTANT_VARIANTS) if column("a2", v) in theory]
    return theories + variants_with_errors(theory)


def _verdict(t_rel, t_z, a2_z, n_seeds):
    if n_seeds < 2:
        return "no error bars (one seed)"
    t_text = (
        f"T within errors ({100 * t_rel:.2g}%)"
        if t_z <= T_Z_LIMIT
        else f"T off by up to {100 * t_rel:.2g}% ({t_z:.0f} sigma)"
    )
    a2_text = "a2 within errors" if a2_z <= A2_Z_LIMIT else f"a2 off (rms {a2_z:.1f} sigma)"
    head = "agrees" if t_z <= T_Z_LIMIT and a2_z <= A2_Z_LIMIT else "deviates"
    return f"{head}: {t_text}; {a2_text}"


def _statistics(row, variant, sim, theory, sel):
    """``row`` with the deviation statistics and the verdict of ``variant`` at the points ``sel``.

    ``sim``: t_over_tauc0, T_over_T0, a2 and their _err on the grid of ``theory``.  A variant with
    standard errors of its own (DSMC) is compared in the combined error.
    """
    T, a2 = column("T_over_T0", variant), column("a2", variant)
    T_sim, T_th = sim["T_over_T0"].to_numpy()[sel], theory[T].to_numpy()[sel]
    a_sim, a_th = sim["a2"].to_numpy()[sel], theory[a2].to_numpy()[sel]
    T_err, a_err = sim["T_over_T0_err"].to_numpy()[sel], sim["a2_err"].to_numpy()[sel]
    if err(a2) in theory:
        T_err = np.hypot(T_err, theory[err(T)].to_numpy()[sel])
        a_err = np.hypot(a_err, theory[err(a2)].to_numpy()[sel])
    t_rel = float(np.max(np.abs(T_sim / T_th - 1)))
    t_z = float(np.max(np.abs(T_sim - T_th) / T_err))
    a2_z = float(np.sqrt(np.mean(((a_sim - a_th) / a_err) ** 2)))
    return {
        **row,
        "T_max_rel_dev": t_rel,
        "T_max_z": t_z,
        "a2_mean_dev": float(np.mean(a_sim - a_th)),
        "a2_rms_z": a2_z,
        "verdict": _verdict(t_rel, t_z, a2_z, row["n_seeds"]),
    }


def compare(case, ensemble, theory, early_window, late_window_start, homogeneous_until=math.inf):
    """One row per theory variant and window ('early': [0, early_window], 'late': [late_start, end]).

    Samples from ``homogeneous_until`` on (homogeneity.homogeneous_until: the gas has left the homogeneous
    state the theory describes) are left out.
    """
    s = ensemble["t_over_tauc0"].to_numpy()
    end = min(float(s[-1]), homogeneous_until)
    windows = {"early": (0.0, min(early_window, end)), "late": (late_window_start, end)}
    rows = []
    for variant in _variants(theory):
        for window, (lo, hi) in windows.items():
            sel = (s >= lo) & (s <= hi) & (s > 0) & (s < homogeneous_until)  # t = 0 is fixed by construction
            row = {
                "case": case,
                "variant": variant,
                "window": window,
                "t_from": lo,
                "t_to": hi,
                "n_points": int(sel.sum()),
                "n_seeds": int(ensemble["n_seeds"].iloc[0]),
                "homogeneous_until": homogeneous_until,
            }
            if row["n_points"] == 0:
                reason = (
                    "the gas left the homogeneous state" if lo >= homogeneous_until else "run shorter than the window"
                )
                rows.append({**row, "verdict": f"window empty ({reason})"})
                continue
            rows.append(_statistics(row, variant, ensemble, theory, sel))
    return pd.DataFrame(rows)


def compare_limit(case, extrapolation, theory, n_seeds):
    """One row per theory variant for a family's base ``case``: its DEM extrapolated to the hard-sphere,
    dilute limit (the family's rows of extrapolation.csv: the limit with its standard error at the fit
    times) against each theory at those times, as :func:`compare` does a window.  Times at which a member
    had left the homogeneous state are left out."""
    by_quantity = {q: rows.set_index("t_over_tauc0") for q, rows in extrapolation.groupby("quantity")}
    times = by_quantity["T_over_T0"].index.to_numpy()
    sim = pd.DataFrame({"t_over_tauc0": times})
    for q in ("T_over_T0", "a2"):
        sim[q] = by_quantity[q].loc[times, "limit"].to_numpy()
        sim[err(q)] = by_quantity[q].loc[times, "limit_err"].to_numpy()
    on_times = pd.DataFrame({c: at(theory, c, times) for c in theory.columns if c != "t_over_tauc0"})
    sel = by_quantity["T_over_T0"].loc[times, "homogeneous"].to_numpy(dtype=bool)
    rows = []
    for variant in _variants(theory):
        row = {
            "case": case,
            "variant": variant,
            "window": LIMIT_WINDOW,
            "t_from": float(times[0]),
            "t_to": float(times[sel][-1]) if sel.any() else float(times[-1]),
            "n_points": int(sel.sum()),
            "n_seeds": n_seeds,
            "homogeneous_until": math.inf if sel.all() else float(times[~sel][0]),
        }
        if not sel.any():
            rows.append({**row, "verdict": "window empty (the gas left the homogeneous state)"})
            continue
        rows.append(_statistics(row, variant, sim, on_times, sel))
    return pd.DataFrame(rows)
