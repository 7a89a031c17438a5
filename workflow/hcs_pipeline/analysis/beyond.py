"""Part (iv), DEM - Boltzmann, split into measured shares, per case and time (results/hcs/beyond.csv).

(iv) = T_DEM / T_B - 1, T_B the exact Boltzmann-Enskog solution (DSMC, exact or constant law, large N).
Its shares, each a relative change of T with the standard error over seeds, propagated through the
cooling (collision_statistics.run_diagnostics):

    collision_rate     the counted collision frequency against Enskog's (g2 of Carnahan-Starling or
                       Henderson), beyond what a Boltzmann gas of the same N shows
    impact_speeds      impacts harder or softer than molecular chaos gives for the sample's T, a2, a3,
                       beyond what a Boltzmann gas of the same N shows
    contact_loss       a contact's loss against an isolated head-on collision at the same speed
                       (oblique contacts of finite duration, three spheres in contact)
    uncounted_loss     the energy balance's loss against the counted collisions' (the closure check)
    stored_energy      the elastic energy in contacts: missing from T (-U / E_kin), and not dissipated
    flow               the kinetic energy of the coarse-grained velocity field beyond equipartition
                       (Fourier shells |n|^2 <= 4): in T, but not dissipated, so the gas cools slower
    finite_n           DSMC of the DEM's N against the large-N DSMC: the N-particle master equation

    remainder          (iv) - sum of the shares = T_rebuilt / T_rebuilt(N) - 1: the DEM seeds' T with
                       the measured defects removed over the DSMC's of the DEM's N with its own
                       diagnosed shares removed (the same estimator on both sides)

The shares are first order in the defects; the remainder holds their second order, the difference
of the DEM's a2 from the Boltzmann one (which changes the cooling rate through the predictor), and
whatever the diagnostics do not see.  Its standard error is that of the two rebuilt T, far below
(iv)'s, because each seed's shares follow that seed's fluctuations.
"""

import numpy as np
import pandas as pd

from theory.statistics import weighted_least_squares

from ..config.settings import setup_of
from ..rundata.columns import DSMC_SHARE_COLUMNS, err
from ..rundata.tables import at
from .fluctuations import box_ensemble
from .molecular_chaos import (
    SNAPSHOT_RATIOS,
    predicted_collision_rate,
    predicted_contact_loss,
    predicted_finite_n,
    predicted_stored_energy,
    predicted_uncounted_loss,
    snapshot_ratios,
)

__all__ = [
    "SHARES",
    "CONTACT_SPLIT",
    "VARIANT_SHARES",
    "beyond_boltzmann",
    "hard_sphere_dilute_limit",
    "softness",
    "LIMIT_AXES",
]

#: Column stem and meaning of each share of (iv).
SHARES = {
    "collision_rate": "collision frequency against Enskog's, beyond a Boltzmann gas of the same N",
    "impact_speeds": "impact speeds against molecular chaos, beyond a Boltzmann gas of the same N",
    "contact_loss": "loss per contact against an isolated head-on collision",
    "uncounted_loss": "energy lost beyond the counted collisions' losses",
    "stored_energy": "elastic energy stored in contacts, not dissipated",
    "flow": "kinetic energy of the flow beyond equipartition, not dissipated",
    "finite_n": "finite N (DSMC at the DEM's N)",
}
_FROM_ENSEMBLE = {
    "collision_rate": "share_rate",
    "impact_speeds": "share_impact",
    "contact_loss": "share_realised",
    "uncounted_loss": "share_uncounted",
    "stored_energy": "share_stored",
    "flow": "share_flow",
}
#: The contact-loss share split (columns.CONTACT_SPLIT_COLUMNS): the contacts without a third sphere, as if
#: every contact were one of them (what isolated collisions predict), and what those with one add.
CONTACT_SPLIT = {"contact_loss_two_body": "share_two_body", "contact_loss_three_body": "share_three_body"}
#: The shares the DSMC of the DEM's N has too: the DEM's are measured against its.
_AGAINST_SIZE = tuple(stem for stem, column in _FROM_ENSEMBLE.items() if column in DSMC_SHARE_COLUMNS)


def beyond_boltzmann(case, ensemble, dsmc, dsmc_size, times, box=None, setup=None, pairs=None, runs=None):
    """One row per time: (iv) and its shares (:data:`SHARES`) with standard errors, the remainder, and
    the diagnostics' ratios over the interval up to it (collision rate over Enskog's, impact moments
    over molecular chaos, loss per contact over a head-on collision's).

    ``ensemble``: the case's ensemble.csv; ``dsmc``: the large-N DSMC; ``dsmc_size``: DSMC at the DEM's N
    with its diagnosed shares and rebuilt T (dsmc_reference.run_dsmc, ``diagnosed``); ``box``: the box DSMC's
    per-seed table (fluctuations.run_box_dsmc), which adds ``flow_boltzmann`` (the flow share the Boltzmann
    gas has in the DEM's box, at the DEM's N), ``flow_beyond`` (the DEM's flow share minus it) and
    ``beyond_box`` (T_DEM over the Boltzmann gas in the box, whose T carries its flow share, - 1) and
    ``beyond_predicted`` (T_DEM over the Boltzmann gas of the DEM's N in the DEM's box, the DSMC at the DEM's
    N times the box's flow share, - 1: what the predicted shares leave to the collision-side ones).
    The contact-loss share is split (:data:`CONTACT_SPLIT`) into ``contact_loss_two_body`` and
    ``contact_loss_three_body``, with their errors; they add up to it.
    ``setup`` (the case's CaseSetup) adds ``contact_loss_predicted``, the contact-loss share isolated
    frictionless collisions of finite duration give (molecular_chaos.predicted_contact_loss), and
    ``contact_loss_beyond``, the measured share minus it; ``stored_energy_predicted``, the stored-energy share
    head-on contacts at molecular chaos's rate and impacts give (molecular_chaos.predicted_stored_energy), and
    ``stored_energy_beyond``; ``collision_rate_predicted``, the collision-rate share the approaching pairs'
    contact value gives (molecular_chaos.predicted_collision_rate: the DEM's structure, not its counted
    collisions), with its error, and ``collision_rate_beyond``, the measured share minus it (the velocity
    correlation of the pairs about to collide), with ``contact_value_in`` and ``contact_value_out``, the
    approaching and the receding pairs' g(sigma+) over Enskog's g2 - 1 over the interval up to each time, and
    the rate and impact ratios the approaching pairs at contact imply (molecular_chaos.snapshot_ratios:
    ``rate_ratio_snapshot``, ``g{k}_ratio_snapshot``, beside the counted ``rate_ratio``, ``g{k}_ratio``); the
    collision-rate prediction and the snapshot ratios need ``runs`` too (each seed's timeseries: their errors
    are the seeds' jackknife);
    and ``finite_n_predicted``, the finite-N share that
    zero total momentum gives (molecular_chaos.predicted_finite_n, along the large-N DSMC), and
    ``finite_n_beyond``, the measured share minus it (its error is the measured share's).
    ``pairs`` (with ``setup``: the case's isolated collisions, engine.isolated_collisions) adds
    ``uncounted_loss_predicted``, the uncounted-loss share the engine's excess loss in isolated collisions gives
    (molecular_chaos.predicted_uncounted_loss), and ``uncounted_loss_beyond``, the measured share minus it, both
    with errors.
    """
    times = np.asarray(times, dtype=float)
    dem, dem_err = at(ensemble, "T_over_T0", times), at(ensemble, "T_over_T0_err", times)
    boltz, boltz_err = at(dsmc, "T_over_T0", times), at(dsmc, "T_over_T0_err", times)
    sized, sized_err = at(dsmc_size, "T_over_T0", times), at(dsmc_size, "T_over_T0_err", times)
    out = {"case": case, "t_over_tauc0": times}
    out["beyond"] = dem / boltz - 1
    out["beyond_err"] = dem / boltz * np.hypot(dem_err / dem, boltz_err / boltz)
    for stem, column in _FROM_ENSEMBLE.items():
        out[stem], out[err(stem)] = at(ensemble, column, times), at(ensemble, err(column), times)
        if stem in _AGAINST_SIZE:
            out[stem] = out[stem] - at(dsmc_size, column, times)
            out[err(stem)] = np.hypot(out[err(stem)], at(dsmc_size, err(column), times))
    for stem, column in CONTACT_SPLIT.items():
        out[stem], out[err(stem)] = at(ensemble, column, times), at(ensemble, err(column), times)
    out["finite_n"] = sized / boltz - 1
    out["finite_n_err"] = sized / boltz * np.hypot(sized_err / sized, boltz_err / boltz)
    rebuilt, rebuilt_err = at(ensemble, "T_rebuilt_over_T0", times), at(ensemble, "T_rebuilt_over_T0_err", times)
    baseline = at(dsmc_size, "T_rebuilt_over_T0", times)
    baseline_err = at(dsmc_size, "T_rebuilt_over_T0_err", times)
    out["remainder"] = rebuilt / baseline - 1
    out["remainder_err"] = rebuilt / baseline * np.hypot(rebuilt_err / rebuilt, baseline_err / baseline)
    out["sum_of_shares"] = sum(out[s] for s in SHARES)
    for ratio in ("rate_ratio", "g1_ratio", "g2_ratio", "g3_ratio", "realised_ratio"):
        out[ratio] = _window_mean(ensemble, ratio, times)
    if setup is not None:
        out["contact_loss_predicted"] = at(ensemble.assign(p=predicted_contact_loss(ensemble, setup)), "p", times)
        out["contact_loss_beyond"] = out["contact_loss"] - out["contact_loss_predicted"]
        stored = ensemble.assign(p=predicted_stored_energy(ensemble, setup)[1])
        out["stored_energy_predicted"] = at(stored, "p", times)
        out["stored_energy_beyond"] = out["stored_energy"] - out["stored_energy_predicted"]
        out["contact_value_in"] = _window_mean(ensemble, "contact_in", times) / setup.g2 - 1
        out["contact_value_out"] = _window_mean(ensemble, "contact_out", times) / setup.g2 - 1
        out["finite_n_predicted"] = at(dsmc.assign(p=predicted_finite_n(dsmc, setup)), "p", times)
        out["finite_n_beyond"] = out["finite_n"] - out["finite_n_predicted"]
    if setup is not None and runs is not None:
        # predicted from the snapshots: its error from the seeds' scatter, as the measured share's
        def rate(frame):
            return at(frame.assign(p=predicted_collision_rate(frame, setup)), "p", times)

        value, error = _jackknife(runs, rate)
        out["collision_rate_predicted"], out["collision_rate_predicted_err"] = value, error
        out["collision_rate_beyond"] = out["collision_rate"] - value
        out["collision_rate_beyond_err"] = np.hypot(out["collision_rate_err"], error)
        values, errors = _jackknife(runs, lambda frame: np.stack(list(snapshot_ratios(frame, setup, times).values())))
        out.update({name: v for name, v in zip(SNAPSHOT_RATIOS, values, strict=True)})
        out.update({err(name): e for name, e in zip(SNAPSHOT_RATIOS, errors, strict=True)})
    if setup is not None and pairs is not None:
        share, share_err = predicted_uncounted_loss(ensemble, setup, pairs)
        predicted = ensemble.assign(p=share, p_err=share_err)
        out["uncounted_loss_predicted"], out["uncounted_loss_predicted_err"] = (
            at(predicted, "p", times),
            at(predicted, "p_err", times),
        )
        out["uncounted_loss_beyond"] = out["uncounted_loss"] - out["uncounted_loss_predicted"]
        out["uncounted_loss_beyond_err"] = np.hypot(out["uncounted_loss_err"], out["uncounted_loss_predicted_err"])
    if box is not None:
        boxed = box_ensemble(box)
        share, share_err = at(boxed, "share_flow", times), at(boxed, err("share_flow"), times)
        out["flow_boltzmann"], out["flow_boltzmann_err"] = share, share_err
        out["flow_beyond"] = out["flow"] - share
        out["flow_beyond_err"] = np.hypot(out["flow_err"], share_err)
        out["beyond_box"] = (1 + out["beyond"]) * np.exp(-share) - 1
        out["beyond_box_err"] = (1 + out["beyond_box"]) * np.hypot(out["beyond_err"] / (1 + out["beyond"]), share_err)
        # the Boltzmann gas of the DEM's N in the DEM's box, predicted with no number from the DEM runs
        out["beyond_predicted"] = dem / (sized * np.exp(share)) - 1
        out["beyond_predicted_err"] = (1 + out["beyond_predicted"]) * np.sqrt(
            (dem_err / dem) ** 2 + (sized_err / sized) ** 2 + share_err**2
        )
        if setup is not None:
            out.update(_unexplained(out, dem, dem_err, sized, sized_err))
    return pd.DataFrame(out)


#: The collision-side shares whose prediction takes no number from the DEM runs (beyond the T(t) along which
#: it is integrated): the theory variant "Boltzmann in the box + predicted shares" adds them to the box's gas.
#: The collision rate's prediction is left out, because it reads the DEM's contact value, and so are the
#: impact speeds', which have none (molecular chaos's, as the Boltzmann gas's).
VARIANT_SHARES = ("contact_loss", "stored_energy", "uncounted_loss")


def _unexplained(out, dem, dem_err, sized, sized_err):
    """The theory variant "Boltzmann in the box + predicted shares": T_P = T of the Boltzmann gas of the DEM's N
    in the DEM's box (its flow share) times exp of the :data:`VARIANT_SHARES`' predictions (one missing counts
    as 0); ``unexplained`` = T_DEM / T_P - 1 with its standard error (the
    DEM's, the two DSMC's and the predictions'), and ``unexplained_structure``, the same with the collision-rate
    share the DEM's contact value predicts added (molecular_chaos.predicted_collision_rate)."""
    share = out["flow_boltzmann"] + sum(np.nan_to_num(out[PREDICTED[s]]) for s in VARIANT_SHARES)
    variance = (dem_err / dem) ** 2 + (sized_err / sized) ** 2 + out["flow_boltzmann_err"] ** 2
    variance = variance + sum(np.nan_to_num(out.get(err(PREDICTED[s]), 0.0)) ** 2 for s in VARIANT_SHARES)
    unexplained = dem / (sized * np.exp(share)) - 1
    result = {"unexplained": unexplained, "unexplained_err": (1 + unexplained) * np.sqrt(variance)}
    rate = out.get("collision_rate_predicted")
    if rate is not None:
        structure = (1 + unexplained) * np.exp(-rate) - 1
        result["unexplained_structure"] = structure
        result["unexplained_structure_err"] = (1 + structure) * np.sqrt(
            variance + out["collision_rate_predicted_err"] ** 2
        )
    return result


def _jackknife(runs, statistic):
    """``statistic`` of the seeds' mean timeseries (``runs``: one frame per seed, on one grid), and its
    jackknife standard error over the seeds (each left out in turn)."""
    n = len(runs)
    total = sum(run.reset_index(drop=True) for run in runs)
    value = statistic(total / n)
    left_out = np.array([statistic((total - run.reset_index(drop=True)) / (n - 1)) for run in runs])
    return value, np.sqrt((n - 1) / n * np.sum((left_out - left_out.mean(axis=0)) ** 2, axis=0))


def _window_mean(ensemble, column, times):
    """The mean of a per-sample ratio over the interval from the time before (0 for the first) to each time."""
    t = ensemble["t_over_tauc0"].to_numpy()
    values = ensemble[column].to_numpy()
    edges = np.concatenate([[0.0], times])
    return np.array([np.nanmean(values[(t > lo) & (t <= hi)]) for lo, hi in zip(edges[:-1], edges[1:], strict=True)])


#: The axes of the limit: the packing fraction (what the density does: the collision frequency beyond
#: Enskog, the flow) and the contact's softness (what a contact of finite duration does to each
#: collision, independent of how often collisions happen).
LIMIT_AXES = ("packing_fraction", "softness")


def softness(setup):
    """A contact's duration at the thermal speed over the time to fly one diameter at it, t_col v_T / sigma:
    the size of what a soft contact does to one collision (the turning of an oblique pair's normal during
    the contact, the stored energy per contact); 0 for hard spheres.  Scales as Y^(-2/5), not with phi."""
    v_T = (2 * setup.T0 / setup.material.mass) ** 0.5
    return setup.collision_to_free_time * setup.tauc0 * v_T / setup.material.diameter


def hard_sphere_dilute_limit(table, axes, column):
    """Weighted least-squares fit of ``column`` (errors: ``<column>_err``) over cases at one time, linear in
    each axis of ``axes`` ({name: values per row}; only the axes with at least two values are fitted):
    {"limit": intercept, "limit_err", and "<axis>", "<axis>_err" for each fitted axis's slope}.  The
    intercept is the value at phi -> 0 and softness -> 0: the hard-sphere, dilute limit."""
    y = table[column].to_numpy(dtype=float)
    fitted = {name: np.asarray(v, dtype=float) for name, v in axes.items() if len(set(v)) > 1}
    coef, cov, _ = weighted_least_squares(
        np.column_stack([np.ones_like(y), *fitted.values()]), y, table[err(column)].to_numpy(dtype=float)
    )
    out = {"limit": float(coef[0]), "limit_err": float(np.sqrt(cov[0, 0]))}
    for k, name in enumerate(fitted, start=1):
        out[name], out[err(name)] = float(coef[k]), float(np.sqrt(cov[k, k]))
    return out


#: The keys of a case that its limit fit varies; cases equal in every other key are fitted together.
_VARIED_BY_THE_LIMIT = ("name", "packing_fraction", "youngs_modulus")
#: The columns of results/hcs/beyond_limits.csv: per group of cases and quantity, the intercept and the slopes.
LIMIT_COLUMNS = ("cases", "quantity", "limit", "limit_err", *(c for a in LIMIT_AXES for c in (a, err(a))))


def _beyond_predictions(table):
    """The columns ``<share>_beyond`` of the shares whose prediction has an error of its own, so that the
    measured share minus it has one (:data:`PREDICTED`): what the prediction leaves, fitted like the shares."""
    return [f"{share}_beyond" for share in PREDICTED if err(f"{share}_beyond") in table]


def beyond_limits(beyond, settings_by_case):
    """The hard-sphere, dilute limit of (iv), each share, the remainder and what a prediction with an error of its
    own leaves of its share (``uncounted_loss_beyond``) at each case's last time
    (results/hcs/beyond_limits.csv, :data:`LIMIT_COLUMNS`): fitted over each group of cases that differ only
    in packing fraction and stiffness (``settings_by_case``: {case: config.settings.case_settings}), where a
    group varies at least one axis and leaves a degree of freedom for the scatter.  A slope the group does
    not vary is NaN."""
    last = beyond.groupby("case", sort=False).tail(1).set_index("case")
    setups = {name: setup_of(settings) for name, settings in settings_by_case.items()}
    groups = {}
    for name, settings in settings_by_case.items():
        rest = {k: v for k, v in settings["case"].items() if k not in _VARIED_BY_THE_LIMIT}
        groups.setdefault(repr(sorted(rest.items())), []).append(name)
    rows = []
    for cases in groups.values():
        axes = {
            a: [setups[c].packing_fraction if a == "packing_fraction" else softness(setups[c]) for c in cases]
            for a in LIMIT_AXES
        }
        fitted = [a for a in LIMIT_AXES if len(set(axes[a])) > 1]
        if not fitted or len(cases) <= len(fitted) + 1 or not set(cases) <= set(last.index):
            continue  # nothing varied, or no degree of freedom left to estimate the scatter
        for quantity in ("beyond", *SHARES, "remainder", *_beyond_predictions(last)):
            fit = hard_sphere_dilute_limit(last.loc[cases], axes, quantity)
            slopes = {c: fit.get(c, np.nan) for a in LIMIT_AXES for c in (a, err(a))}
            rows.append(
                {
                    "cases": ", ".join(cases),
                    "quantity": quantity,
                    "limit": fit["limit"],
                    "limit_err": fit["limit_err"],
                    **slopes,
                }
            )
    return pd.DataFrame(rows, columns=list(LIMIT_COLUMNS))


#: The columns of results/hcs/beyond_timestep.csv: per group of cases that differ only in the time step, and
#: quantity, its value extrapolated to dt -> 0 and its slope in dt (both linear in 1 / n_dt), and its independent
#: prediction at dt -> 0 where beyond.csv has one.
TIMESTEP_COLUMNS = (
    "cases",
    "steps_per_collision",
    "quantity",
    "at_zero_step",
    "at_zero_step_err",
    "slope",
    "slope_err",
    "predicted",
)


#: The shares beyond.csv predicts independently of the DEM runs, and the column of each prediction.
PREDICTED = {
    "collision_rate": "collision_rate_predicted",
    "contact_loss": "contact_loss_predicted",
    "uncounted_loss": "uncounted_loss_predicted",
    "stored_energy": "stored_energy_predicted",
    "finite_n": "finite_n_predicted",
}


def _predicted(rows, quantity, inverse):
    """The share's independent prediction at dt -> 0, where beyond.csv has one: the intercept of its line in
    1 / n_dt (``inverse``) over the cases (the contact loss's and finite N's are the same at every step, the
    uncounted loss's follows the time step)."""
    values = rows[PREDICTED[quantity]].to_numpy(float) if PREDICTED.get(quantity) in rows else np.array([np.nan])
    return float(np.polyfit(inverse, values, 1)[1]) if np.isfinite(values).all() else float("nan")


def timestep_series(beyond, settings_by_case):
    """(iv), each share and the remainder at each case's last time, against the time step, over each group of
    cases that differ only in ``steps_per_collision`` (at least three values): a weighted line in
    dt / t_col = 1 / n_dt, its intercept (dt -> 0) and slope (results/hcs/beyond_timestep.csv,
    :data:`TIMESTEP_COLUMNS`).  A slope in (iv) says the time step's bias is in the dynamics (the DEM's T
    carries it); a slope only in the uncounted share says it is in the bookkeeping.  The cases share their
    seeds (the same initial states), so their errors are correlated and the slopes' errors, computed as if
    independent, are upper bounds."""
    last = beyond.groupby("case", sort=False).tail(1).set_index("case")
    steps = {name: setup_of(settings).steps_per_collision for name, settings in settings_by_case.items()}
    groups = {}
    for name, settings in settings_by_case.items():
        rest = {k: v for k, v in settings["case"].items() if k not in ("name", "steps_per_collision")}
        groups.setdefault(repr(sorted(rest.items())), []).append(name)
    rows = []
    for cases in groups.values():
        if len({steps[c] for c in cases}) < 3 or not set(cases) <= set(last.index):
            continue
        inverse = np.array([1 / steps[c] for c in cases])
        for quantity in ("beyond", *SHARES, "remainder"):
            y, sigma = last.loc[cases, quantity].to_numpy(float), last.loc[cases, err(quantity)].to_numpy(float)
            coef, cov, _ = weighted_least_squares(np.column_stack([np.ones_like(inverse), inverse]), y, sigma)
            rows.append(
                {
                    "cases": ", ".join(cases),
                    "steps_per_collision": ", ".join(f"{steps[c]:g}" for c in cases),
                    "quantity": quantity,
                    "at_zero_step": float(coef[0]),
                    "at_zero_step_err": float(np.sqrt(cov[0, 0])),
                    "slope": float(coef[1]),
                    "slope_err": float(np.sqrt(cov[1, 1])),
                    "predicted": _predicted(last.loc[cases], quantity, inverse),
                }
            )
    return pd.DataFrame(rows, columns=list(TIMESTEP_COLUMNS))
