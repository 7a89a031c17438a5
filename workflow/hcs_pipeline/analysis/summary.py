"""The first screen's numbers: per case at its last attribution time, DEM and the Boltzmann solution against
the case's theory (the paper's ODE, or Haff's law for a constant-restitution control), the largest part of
DEM - theory, the largest measured share of (iv), DEM against the Boltzmann gas of its N in its own box
(beyond.csv's beyond_predicted: no number from the runs), DEM against the theory variant "Boltzmann in the box +
predicted shares" (beyond.csv's unexplained) with its largest |z| over the case's times, and the shares whose
independent prediction fails (results/hcs/summary.csv).  Fractions of the T.
"""

import numpy as np
import pandas as pd

from ..rundata.columns import column, err
from ..rundata.tables import at
from .attribution import PARTS
from .beyond import PREDICTED, SHARES

__all__ = ["case_summary", "failing_predictions", "SUMMARY_COLUMNS", "FAILS_AT"]

SUMMARY_COLUMNS = (
    "case",
    "gas",
    "t_over_tauc0",
    "theory",
    "dem",
    "dem_err",
    "boltzmann",
    "beyond",
    "beyond_err",
    "largest_part",
    "largest_part_value",
    "parts_cancel",
    "largest_share",
    "largest_share_value",
    "largest_share_err",
    "predicted",
    "predicted_err",
    "unexplained",
    "unexplained_err",
    "unexplained_max_z",
    "failing_predictions",
)

#: A share's prediction fails when the measured share is this many standard errors (its own and the
#: prediction's, where it has one) from it.
FAILS_AT = 2.0


def _largest_part(row):
    """The part of (i)-(iv) with the largest |T share|, and whether the total is a cancellation of parts."""
    values = {p: row[column("T_over_T0", p)] for p in PARTS}
    largest = max(values, key=lambda p: abs(values[p]))
    cancel = abs(row["T_over_T0_total"]) < 0.5 * max(map(abs, values.values())) and min(values.values()) < 0 < max(
        values.values()
    )
    return largest, values[largest], bool(cancel)


def failing_predictions(row):
    """The shares of a beyond.csv row whose independent prediction (beyond.PREDICTED) is more than
    :data:`FAILS_AT` standard errors from the measured share: "<share> <measured - predicted in points>
    (<z> SE)", joined by "; ", or "none" (no prediction in the row: "")."""
    failing, predicted = [], [s for s in PREDICTED if np.isfinite(row.get(PREDICTED[s], np.nan))]
    for share in predicted:
        difference = row[share] - row[PREDICTED[share]]
        z = difference / np.hypot(row[err(share)], row.get(err(PREDICTED[share]), 0.0))
        if abs(z) > FAILS_AT:
            failing.append(f"{share} {100 * difference:+.3f} ({z:+.1f} SE)")
    return "; ".join(failing) or ("none" if predicted else "")


def _control(ensemble, theory, beyond_row):
    """DEM against Haff's law at the beyond row's time, and the Boltzmann solution against it."""
    t = beyond_row["t_over_tauc0"]
    haff = float(at(theory, "T_over_T0_haff", t))
    dem = float(at(ensemble, "T_over_T0", t)) / haff - 1
    return dem, float(at(ensemble, "T_over_T0_err", t)) / haff, (1 + dem) / (1 + beyond_row["beyond"]) - 1


def _unexplained(rows):
    """beyond.csv's ``unexplained`` at the case's last time with its error, and its largest |z| over the times."""
    if "unexplained" not in rows:
        return np.nan, np.nan, np.nan
    z = rows["unexplained"] / rows["unexplained_err"]
    return rows["unexplained"].iloc[-1], rows["unexplained_err"].iloc[-1], float(np.max(np.abs(z)))


def case_summary(names, attribution, beyond, controls):
    """One row per case (:data:`SUMMARY_COLUMNS`): viscoelastic cases from attribution.csv, the controls
    from ``controls`` = {case: (ensemble, theory)}; every case's (iv) and largest share from beyond.csv."""
    rows = []
    for case in names:
        rows_of_case = beyond[beyond["case"] == case]
        b = rows_of_case.iloc[-1]
        a = attribution[attribution["case"] == case]
        if len(a):
            r = a.iloc[-1]
            dem, dem_err = r["T_over_T0_total"], r["T_over_T0_total_err"]
            boltzmann = r["T_over_T0_dsmc_exact"] / r["T_over_T0_paper"] - 1
            gas, theory, part = "viscoelastic", "paper's ODE", _largest_part(r)
        else:
            dem, dem_err, boltzmann = _control(*controls[case], b)
            gas, theory, part = "constant", "Haff's law", ("beyond_boltzmann", np.nan, False)
        share = max([*SHARES, "remainder"], key=lambda s: abs(b[s]))
        rows.append(
            dict(
                zip(
                    SUMMARY_COLUMNS,
                    (case, gas, b["t_over_tauc0"], theory, dem, dem_err, boltzmann, b["beyond"], b["beyond_err"])
                    + part
                    + (share, b[share], b[err(share)])
                    + (b.get("beyond_predicted", np.nan), b.get("beyond_predicted_err", np.nan))
                    + _unexplained(rows_of_case)
                    + (failing_predictions(b),),
                    strict=True,
                )
            )
        )
    return pd.DataFrame(rows, columns=list(SUMMARY_COLUMNS))
