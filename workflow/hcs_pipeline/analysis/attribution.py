"""Why theory and simulation differ: DEM - paper split into the parts each approximation contributes.

Every quantity X (T/T0, a2) at a time t, from five sources on the same t/tau_c(0) axis:
DEM (LIGGGHTS, seed mean), DSMC of the Boltzmann-Enskog equation with the exact and with the series
restitution law (theory.dsmc), and the moment equations with exact-quadrature moments for the exact
and the series law (theory.hcs 'sonine_exact', 'sonine_series'), besides the paper's ODE ('numerical').

    (i)   epsilon series      sonine_exact - sonine_series     the paper's series for epsilon(g)
    (ii)  delta' expansion    sonine_series - paper            mu2, mu4 truncated at O(delta'^2)
    (iii) Sonine truncation   DSMC_series - sonine_series      a2 only, a3 = 0 (series law)
    (iv)  beyond Boltzmann    DEM - DSMC_exact                 finite collision time, density beyond
                                                               g2, velocity correlations, finite N
    residual = (DEM - paper) - sum = (DSMC_exact - DSMC_series) - (i)

The residual is the epsilon-series part measured in the exact Boltzmann solution minus the same part
in the Sonine theory: it is zero within its error when the parts add.  For T the parts are
fractions of the paper's T/T0 (so "14 % off" and "12 points" read directly); for a2 they are
differences.  Standard errors: DEM and DSMC errors over independent seeds, combined in quadrature
(theory curves have none); the DSMC runs of the two laws share seeds, so the residual's error is
conservative.

Every case has (iv) split into the shares its collisions measure (beyond.py: collision frequency,
impact speeds, loss per contact, uncounted loss, stored energy, flow, finite N, and the remainder), as columns
``T_over_T0_beyond_<share>`` in the same units (points of the paper's T).

A case that is the base of a family (extrapolation.py) has (iv) split further, from the family's fit
y = y0 + b_x x + b_phi phi at the same times: the soft contact's share b_x x and the density's share
b_phi phi at the case's settings, what is left in the hard-sphere dilute limit (y0 - DSMC_exact), and
the base's own departure from the fitted plane; the four add up to (iv).
"""

import numpy as np
import pandas as pd

from ..config.families import FIT_AXES
from ..rundata.columns import column, err
from ..rundata.tables import at
from .beyond import SHARES

__all__ = ["attribution", "attribution_times", "PARTS", "FAMILY_PARTS", "COLLISION_PARTS", "summary_sentence"]

#: Column stem and meaning of each part, in the order (i)-(iv).
PARTS = {
    "eps_series": "the series for epsilon(g)",
    "delta_expansion": "the delta' expansion of the collision moments",
    "sonine_truncation": "the Sonine truncation (a2 only)",
    "beyond_boltzmann": "effects beyond the Boltzmann-Enskog equation (finite collision time, density, "
    "correlations, finite N)",
}
#: The parts of (iv) a family measures: column stem and meaning (from extrapolation.csv).
FAMILY_PARTS = {
    **{axis.part: axis.meaning for axis in FIT_AXES},
    "beyond_limit": "what remains in the hard-sphere, dilute limit",
    "beyond_off_fit": "the base's departure from the family's fit",
}
#: The parts of (iv) the collisions measure (beyond.py), and what (iv) leaves beyond their sum.
COLLISION_PARTS = {**{f"beyond_{s}": text for s, text in SHARES.items()}, "beyond_remainder": "what the shares leave"}
_FIXED_TIMES = (5.0, 10.0, 20.0)


def attribution_times(t_end):
    """5, 10, 20 tau_c(0) (those before the end) and the end of the run."""
    return sorted({t for t in _FIXED_TIMES if t < t_end} | {float(t_end)})


def _family_parts(family, q, times, beyond):
    """The parts of (iv) = ``beyond`` at ``times`` from a family's extrapolation rows: {stem: (value, error)};
    an axis the family does not vary has no share (0 +- 0)."""
    rows = family[family["quantity"] == q].sort_values("t_over_tauc0")

    def on_times(column):
        return at(rows, column, times)

    parts = {}
    for stem, axis in ((a.part, a.fit_variable) for a in FIT_AXES):
        if f"share_{axis}" in rows and rows[f"share_{axis}"].notna().all():
            slope, slope_err = on_times(column("slope", axis)), on_times(err(column("slope", axis)))
            share = on_times(f"share_{axis}")
            parts[stem] = (share, np.abs(share / np.where(slope == 0, 1, slope)) * slope_err)
        else:
            parts[stem] = (np.zeros_like(times), np.zeros_like(times))
    parts["beyond_limit"] = (on_times("limit_minus_boltzmann"), on_times("limit_minus_boltzmann_err"))
    off = beyond - sum(v for v, _ in parts.values())
    parts["beyond_off_fit"] = (off, np.zeros_like(times))  # the fit's residual at the base: no error of its own
    return parts


def attribution(case, ensemble, theory, dsmc_exact, dsmc_series, times=None, family=None, beyond=None):
    """One row per time: every source's T/T0 and a2, the parts (i)-(iv) with errors, the residual; with
    ``family`` (the case's rows of extrapolation.csv) also the parts of (iv), :data:`FAMILY_PARTS`; with
    ``beyond`` (the case's rows of beyond.csv) the T parts of (iv) its collisions measure,
    :data:`COLLISION_PARTS`."""
    if times is None:
        times = attribution_times(min(ensemble["t_over_tauc0"].iloc[-1], dsmc_exact["t_over_tauc0"].iloc[-1]))
    times = np.asarray(times, dtype=float)
    out = {"case": case, "t_over_tauc0": times}
    for q in ("T_over_T0", "a2"):
        dem, dem_err = at(ensemble, q, times), at(ensemble, err(q), times)
        de, de_err = at(dsmc_exact, q, times), at(dsmc_exact, err(q), times)
        ds, ds_err = at(dsmc_series, q, times), at(dsmc_series, err(q), times)
        se, ss, paper = (at(theory, column(q, v), times) for v in ("sonine_exact", "sonine_series", "numerical"))
        scale = paper if q == "T_over_T0" else 1.0
        values = {
            "dem": dem,
            "dsmc_exact": de,
            "dsmc_series": ds,
            "sonine_exact": se,
            "sonine_series": ss,
            "paper": paper,
        }
        none = np.zeros_like(dem)
        parts = {
            "eps_series": (se - ss, none),
            "delta_expansion": (ss - paper, none),
            "sonine_truncation": (ds - ss, ds_err),
            "beyond_boltzmann": (dem - de, np.hypot(dem_err, de_err)),
        }
        total = dem - paper
        residual = total - sum(v for v, _ in parts.values())
        for name, v in values.items():
            out[column(q, name)] = v
        for source, error in (("dem", dem_err), ("dsmc_exact", de_err), ("dsmc_series", ds_err)):
            out[err(column(q, source))] = error
        out[column(q, "total")], out[err(column(q, "total"))] = total / scale, dem_err / scale
        for name, (v, error) in parts.items():
            out[column(q, name)], out[err(column(q, name))] = v / scale, error / scale
        out[f"{q}_residual"], out[f"{q}_residual_err"] = residual / scale, np.hypot(de_err, ds_err) / scale
        split = _family_parts(family, q, times, dem - de) if family is not None else {}
        for name in FAMILY_PARTS:
            v, error = split.get(name, (np.full_like(dem, np.nan), np.full_like(dem, np.nan)))
            out[column(q, name)], out[err(column(q, name))] = v / scale, error / scale
    for name in COLLISION_PARTS:
        stem = name.removeprefix("beyond_")
        if beyond is None:
            out[column("T_over_T0", name)] = out[err(column("T_over_T0", name))] = np.full(len(times), np.nan)
            continue
        rows = beyond.sort_values("t_over_tauc0")
        to_points = out["T_over_T0_dsmc_exact"] / out["T_over_T0_paper"]  # beyond.csv: fractions of T_DSMC
        for source, target in ((stem, column("T_over_T0", name)), (err(stem), err(column("T_over_T0", name)))):
            out[target] = at(rows, source, times) * to_points
    return pd.DataFrame(out)


def _pct(x):
    return f"{100 * x:+.2g}"


def summary_sentence(row, delta):
    """One sentence in words from one attribution row (numbers computed, never typed in)."""
    t = row["t_over_tauc0"]
    parts = sorted(PARTS, key=lambda p: -abs(row[column("T_over_T0", p)]))
    text = (
        f"At delta = {delta:.3g} and t = {t:g} tau_c(0) the paper's ODE is {_pct(row['T_over_T0_total'])} % "
        f"(+- {100 * row['T_over_T0_total_err']:.2g}) off the simulated T: "
        + "; ".join(
            f"{_pct(row[f'T_over_T0_{p}'])} points from {PARTS[p]}"
            + (f" (+- {100 * row[f'T_over_T0_{p}_err']:.2g})" if row[err(column("T_over_T0", p))] > 0 else "")
            for p in parts
        )
        + f"; residual {_pct(row['T_over_T0_residual'])} (+- {100 * row['T_over_T0_residual_err']:.2g}). "
    )
    text += (
        f"In a2 the gap is {row['a2_total']:+.3f} (+- {row['a2_total_err']:.3f}), of which "
        + ", ".join(f"{row[f'a2_{p}']:+.3f} from {p.replace('_', ' ')}" for p in PARTS)
        + "."
    )
    if np.isfinite(row["T_over_T0_beyond_limit"]):
        text += (
            f" Of the {_pct(row['T_over_T0_beyond_boltzmann'])} points beyond Boltzmann, the case's family gives "
            + "; ".join(
                f"{_pct(row[f'T_over_T0_{p}'])} (+- {100 * row[f'T_over_T0_{p}_err']:.2g}) to {FAMILY_PARTS[p]}"
                for p in FAMILY_PARTS
            )
            + "."
        )
    contributions = [row[column("T_over_T0", p)] for p in PARTS]
    largest = max(abs(c) for c in contributions)
    if largest > 0 and abs(row["T_over_T0_total"]) < 0.5 * largest and min(contributions) < 0 < max(contributions):
        text += (
            " The agreement in T is a cancellation: parts of opposite sign, each larger than half the "
            "total gap's size, offset each other."
        )
    return text
