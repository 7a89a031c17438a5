"""The first screen's numbers (analysis.summary) and the hard-sphere, dilute limit of part (iv)
(analysis.beyond.beyond_limits), computed in the analysis from synthetic tables with known answers."""

import math

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.beyond import SHARES, beyond_limits
from hcs_pipeline.analysis.summary import SUMMARY_COLUMNS, case_summary, failing_predictions
from hcs_pipeline.config.settings import case_settings, setup_of
from hcs_pipeline.config.validation import validate_config
from hcs_pipeline.rundata.columns import column, err

from factories import valid_config


def _beyond(case, beyond, shares, t=20.0):
    row = {"case": case, "t_over_tauc0": t, "beyond": beyond, "beyond_err": 0.001, "remainder": 0.0001}
    row["remainder_err"] = 0.001
    for name in SHARES:
        row[name], row[err(name)] = shares.get(name, 0.0), 0.001
    return row


def test_a_viscoelastic_case_is_summarised_from_its_attribution_and_a_control_against_haff():
    parts = {"eps_series": 0.001, "delta_expansion": -0.03, "sonine_truncation": 0.002, "beyond_boltzmann": 0.02}
    attribution = pd.DataFrame(
        [
            {
                "case": "visco",
                "t_over_tauc0": 20.0,
                "T_over_T0_total": sum(parts.values()),
                "T_over_T0_total_err": 0.004,
                "T_over_T0_dsmc_exact": 0.5,
                "T_over_T0_paper": 0.49,
                **{column("T_over_T0", p): v for p, v in parts.items()},
            }
        ]
    )
    beyond = pd.DataFrame(
        [_beyond("visco", 0.02, {"flow": 0.015}), _beyond("control", 0.01, {"collision_rate": -0.004})]
    )
    t = np.array([0.0, 10.0, 20.0])
    ensemble = pd.DataFrame({"t_over_tauc0": t, "T_over_T0": [1.0, 0.3, 0.22], "T_over_T0_err": [0, 0.002, 0.002]})
    theory = pd.DataFrame({"t_over_tauc0": t, "T_over_T0_haff": [1.0, 0.3, 0.2]})
    summary = case_summary(["visco", "control"], attribution, beyond, {"control": (ensemble, theory)})
    assert tuple(summary.columns) == SUMMARY_COLUMNS
    visco, control = summary.iloc[0], summary.iloc[1]
    assert visco["largest_part"] == "delta_expansion" and visco["largest_part_value"] == -0.03
    assert visco["parts_cancel"]  # -0.007 in all, from parts of -0.03 and +0.02
    assert visco["boltzmann"] == pytest.approx(0.5 / 0.49 - 1)
    assert visco["largest_share"] == "flow" and visco["largest_share_value"] == 0.015
    assert control["dem"] == pytest.approx(0.1) and control["dem_err"] == pytest.approx(0.01)
    assert control["boltzmann"] == pytest.approx(1.1 / 1.01 - 1)  # DEM over (iv)
    assert control["largest_share"] == "collision_rate" and math.isnan(control["largest_part_value"])
    assert visco["failing_predictions"] == control["failing_predictions"] == ""  # no prediction in the rows


def test_the_theory_variant_is_summarised_at_the_last_time_with_its_largest_z_over_every_time():
    times = ((5, 0.005), (20, -0.001))
    rows = [_beyond("c", 0.01, {}, t=t) | {"unexplained": u, "unexplained_err": 0.002} for t, u in times]
    parts = {p: 0.0 for p in ("eps_series", "delta_expansion", "sonine_truncation", "beyond_boltzmann")}
    attribution = pd.DataFrame(
        [{"case": "c", "t_over_tauc0": 20.0, "T_over_T0_total": 0.0, "T_over_T0_total_err": 0.001}]
    ).assign(T_over_T0_dsmc_exact=0.5, T_over_T0_paper=0.5, **{column("T_over_T0", p): v for p, v in parts.items()})
    r = case_summary(["c"], attribution, pd.DataFrame(rows), {}).iloc[0]
    assert (r["unexplained"], r["unexplained_err"]) == (-0.001, 0.002)
    assert r["unexplained_max_z"] == pytest.approx(2.5)  # at t = 5, not the last time's 0.5


def test_a_prediction_fails_beyond_two_standard_errors_of_the_measured_share_and_its_own():
    row = pd.Series(_beyond("c", 0.01, {"uncounted_loss": -0.0028, "stored_energy": 0.0007, "contact_loss": 0.004}))
    row["uncounted_loss_predicted"], row["uncounted_loss_predicted_err"] = -0.0022, 0.0001
    row["stored_energy_predicted"] = 0.0006  # 0.1 SE
    row["contact_loss_predicted"] = np.nan  # no prediction (a control): not judged
    assert failing_predictions(row) == "none"  # the uncounted loss -0.6 SE
    row["uncounted_loss_err"] = 0.0002  # now -2.7 SE
    z = -0.0006 / math.hypot(0.0002, 0.0001)
    assert failing_predictions(row) == f"uncounted_loss -0.060 ({z:+.1f} SE)"
    row["stored_energy_predicted"] = 0.0037  # 3 SE the other way
    assert failing_predictions(row) == f"uncounted_loss -0.060 ({z:+.1f} SE); stored_energy -0.300 (-3.0 SE)"


def test_the_limit_is_fitted_over_the_cases_that_differ_only_in_density_and_stiffness():
    config = valid_config()
    base = config["cases"][0]
    config["cases"] = [
        {**base, "name": "p1", "packing_fraction": 0.0125},
        {**base, "name": "p2", "packing_fraction": 0.025},
        {**base, "name": "p3", "packing_fraction": 0.05},
        {**base, "name": "other", "delta": 0.2},  # another gas: alone, not fitted
    ]
    validate_config(config)
    settings = {c["name"]: case_settings(config, c) for c in config["cases"]}
    phi = {name: setup_of(s).packing_fraction for name, s in settings.items()}
    # (iv) = 0.01 + 0.8 phi exactly, the flow share 0.3 phi: the limit is 0.01 and 0
    rows = [_beyond(n, 0.01 + 0.8 * phi[n], {"flow": 0.3 * phi[n]}) for n in ("p1", "p2", "p3")]
    limits = beyond_limits(pd.DataFrame([*rows, _beyond("other", 0.5, {})]), settings)
    assert set(limits["cases"]) == {"p1, p2, p3"}
    by_quantity = limits.set_index("quantity")
    assert by_quantity.loc["beyond", "limit"] == pytest.approx(0.01)
    assert by_quantity.loc["beyond", "packing_fraction"] == pytest.approx(0.8)
    assert by_quantity.loc["flow", "limit"] == pytest.approx(0.0, abs=1e-12)
    assert by_quantity["softness"].isna().all()  # one stiffness: its slope is not fitted
    assert set(by_quantity.index) == {"beyond", *SHARES, "remainder"}
    # what the uncounted loss's prediction leaves (its own error): fitted too, where beyond.csv has it
    rest = pd.DataFrame([*rows, _beyond("other", 0.5, {})])
    rest["uncounted_loss_beyond"], rest["uncounted_loss_beyond_err"] = -0.001 * np.array([1, 2, 4, 9]), 1e-4
    by_quantity = beyond_limits(rest, settings).set_index("quantity")
    assert by_quantity.loc["uncounted_loss_beyond", "limit"] == pytest.approx(0.0, abs=1e-12)
    assert by_quantity.loc["uncounted_loss_beyond", "packing_fraction"] == pytest.approx(-0.08)
