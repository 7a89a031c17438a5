"""DEM extrapolated to the hard-sphere, dilute limit the kinetic theory describes.

A family is one case run at several stiffnesses (Young's moduli), packing fractions and numbers of
particles at the same delta, from the same seeds (:func:`expand_families`).  At the same delta and in
units of tau_c(0), the theory (Enskog: the density enters only through g2 in tau_c) predicts the same
T/T0 and a2 for every member, so what differs between members is the soft contact, the density beyond
Enskog and the finite system.  Each enters to first order linearly: the soft contact through the
fraction of time a particle spends in contact, x = tau_col/tau_free at t = 0 (at the same delta its
ratio at time t to its value at 0 is the same for all members), the correlations beyond Enskog through
phi, and the finite system (fixed total momentum and energy, no waves longer than the box) through 1/N.
So, at fixed times,

    y(x, phi, 1/N) = y0 + b_x x + b_phi phi + b_N / N,

and y0 is the DEM value of the hard-sphere, dilute limit of a large system.  The seeds are common random
numbers (stiffness members start from the same states; members of another phi or N from other states of
the same seed), so the fit is made seed by seed and y0's standard error is that of the per-seed
intercepts; the fit's quality is chi^2 per degree of freedom of the fit to the member means with their
standard errors.  An axis the family does not vary is left out of the fit.

A family can also have one member at another n_dt (time steps per collision).  It is not a fit axis:
from the same initial states as the base, its paired difference from the base shows whether the time
step is converged (``timestep_effect``), so that the extrapolation needs no time-step axis.
"""

import math

import numpy as np
import pandas as pd

from theory.statistics import standard_error

from ..rundata.columns import column, err
from ..rundata.tables import at

__all__ = ["values_at", "fit_family", "timestep_effect", "extrapolate", "member_table"]

QUANTITIES = ("T_over_T0", "a2")


def values_at(runs, times):
    """{quantity: array (seeds, times)} of per-seed time series (DataFrames with t_over_tauc0), interpolated
    linearly to ``times`` (within the sampled range)."""
    out = {}
    for q in QUANTITIES:
        out[q] = np.array([at(r, q, times) for r in runs])
    return out


def fit_family(x, per_seed):
    """Fit y = y0 + sum_j b_j x_j.  ``x``: (members, axes) settings; ``per_seed``: (seeds, members) values.

    Returns y0 and the slopes with standard errors from the per-seed fits, the member means and their
    standard errors, the fitted means, chi^2/dof of the fit to the means, and the dof."""
    x = np.asarray(x, float)
    design = np.column_stack([np.ones(len(x)), x])
    coef = np.linalg.lstsq(design, np.asarray(per_seed, float).T, rcond=None)[0]  # (1 + axes, seeds)
    params = coef.mean(axis=1)
    params_err = standard_error(coef, axis=1)
    mean = per_seed.mean(axis=0)
    mean_err = standard_error(per_seed, axis=0)
    fitted = design @ params
    dof = len(x) - design.shape[1]
    chi2 = np.sum(((mean - fitted) / mean_err) ** 2) / dof if dof > 0 else np.nan
    return {
        "params": params,
        "params_err": params_err,
        "mean": mean,
        "mean_err": mean_err,
        "fitted": fitted,
        "chi2_dof": chi2,
        "dof": dof,
    }


def timestep_effect(base_runs, member_runs, times):
    """{quantity: (mean, standard error) arrays over ``times``} of member - base, seed by seed: the two
    start from the same states, so the difference is the time step's effect with the seed noise paired out."""
    base, member = values_at(base_runs, times), values_at(member_runs, times)
    out = {}
    for q in QUANTITIES:
        diff = member[q] - base[q]
        out[q] = (diff.mean(axis=0), standard_error(diff, axis=0))
    return out


def extrapolate(family, members, axes, runs, times, boltzmann, homogeneous_until=math.inf, timestep=None):
    """Rows of extrapolation.csv for one family.

    ``members``: member names (the base first); ``axes``: {axis name: [value per member]} for the axes the
    family varies ("collision_to_free_time", "packing_fraction"); ``runs``: {member: [per-seed time series]};
    ``boltzmann``: the DSMC ensemble (t_over_tauc0 and the quantities with _err) of the base member.
    Each row: time, quantity, the base member's DEM value, the hard-sphere dilute value with its error,
    each axis's slope and its share (slope times the base member's setting) of the base's difference from
    the limit, the Boltzmann value and the limit's difference from it, chi^2/dof and dof.
    ``timestep``: (n_dt, per-seed time series) of the member at another n_dt, if the family has one:
    then each row also has its n_dt and :func:`timestep_effect`.
    """
    names = list(axes)
    x = np.column_stack([axes[name] for name in names])
    values = {m: values_at(runs[m], times) for m in members}
    effect = timestep_effect(runs[members[0]], timestep[1], times) if timestep else None
    rows = []
    for q in QUANTITIES:
        for k, t in enumerate(times):
            per_seed = np.column_stack([values[m][q][:, k] for m in members])
            fit = fit_family(x, per_seed)
            dsmc, dsmc_err = at(boltzmann, q, t), at(boltzmann, err(q), t)
            row = {
                "family": family,
                "t_over_tauc0": t,
                "quantity": q,
                "members": len(members),
                "base": fit["mean"][0],
                "base_err": fit["mean_err"][0],
                "limit": fit["params"][0],
                "limit_err": fit["params_err"][0],
            }
            for j, name in enumerate(names):
                row[column("slope", name)] = fit["params"][j + 1]
                row[err(column("slope", name))] = fit["params_err"][j + 1]
                row[f"share_{name}"] = fit["params"][j + 1] * x[0, j]
            row.update(
                boltzmann=dsmc,
                boltzmann_err=dsmc_err,
                limit_minus_boltzmann=fit["params"][0] - dsmc,
                limit_minus_boltzmann_err=float(np.hypot(fit["params_err"][0], dsmc_err)),
                chi2_dof=fit["chi2_dof"],
                dof=fit["dof"],
                homogeneous=bool(t < homogeneous_until),
            )
            if effect:
                row.update(
                    timestep_member_n_dt=timestep[0],
                    timestep_effect=effect[q][0][k],
                    timestep_effect_err=effect[q][1][k],
                )
            rows.append(row)
    return pd.DataFrame(rows)


def member_table(members, settings, runs, times):
    """One row per member, time and quantity: the seed mean and its standard error, and the member's
    settings (``settings``: {column: [value per member]})."""
    rows = []
    for i, m in enumerate(members):
        for q, v in values_at(runs[m], times).items():
            for k, t in enumerate(times):
                err = standard_error(v[:, k])
                rows.append({"member": m, "t_over_tauc0": t, "quantity": q, "mean": v[:, k].mean(), "err": err,
                             **{name: values[i] for name, values in settings.items()}})  # fmt: skip
    return pd.DataFrame(rows)
