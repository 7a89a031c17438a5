"""A run's moments turned into T(t), a2(t), a3(t), its contacts, flow and collision diagnostics
(timeseries.csv), and the seeds of a case averaged with their standard errors (ensemble.csv).

a2 and a3 are the Sonine projections of ``theory.sonine.sonine_coefficient``."""

import numpy as np
import pandas as pd

from theory.fourier_shells import component_excess, excess_fraction, shell_columns
from theory.sonine import sonine_coefficient
from theory.statistics import standard_error

from ..config.contact import elastic_energy
from ..rundata.columns import CONTACT_VALUE_COLUMNS, DIAGNOSTIC_COLUMNS, err
from ..rundata.homogeneity import signals
from ..rundata.moments import MOMENT_COLUMNS, SUM_COLUMNS
from ..rundata.pair_distances import BINS, KINDS, SPEED_POWERS, contact_values
from ..rundata.rebuilt_collisions import SUM_COLUMNS as COLLISION_SUMS
from ..rundata.rebuilt_collisions import sample_sums
from ..rundata.tables import EXCESS_COLUMNS, QUANTITIES, SIGNALS
from .molecular_chaos import run_diagnostics


def timeseries(moments, initial, setup, collisions=None, law=None, pairs=None):
    """Per-run table: t, t_over_tauc0, T_over_T0, a2, a3, contact_fraction, contact_energy_fraction
    (elastic energy in contacts / kinetic energy), T_total_over_T0 (T of the kinetic plus elastic
    energy), shear_signal, density_signal (homogeneity.signals), flow and flow_transverse (the share
    of the kinetic energy in collective motion beyond equipartition, fourier_shells, summed over the
    shells), and from the run's ``collisions`` (collisions.csv) the per-sample sums
    (collisions.SUM_COLUMNS) and the comparison with molecular chaos under the restitution ``law``
    (collision_statistics.DIAGNOSTIC_COLUMNS); without ``collisions`` those columns are NaN.  From the run's
    ``pairs`` (pair_distances.csv), the
    contact values of each sample's end (columns.CONTACT_VALUE_COLUMNS; NaN at t = 0, and without ``pairs``).

    ``moments``: DataFrame of :func:`read_moments` (verified); ``initial``: dict of the t = 0 sums.
    """
    no_contacts = {"n_contact": 0, "contact_pairs": 0, "overlap_moment": 0}  # initial states do not overlap
    first = {**{k: initial[k] for k in MOMENT_COLUMNS if k in initial}, "sample": 0, "step": 0, **no_contacts}
    df = pd.concat([pd.DataFrame([first]), moments], ignore_index=True)
    values = df[list(SUM_COLUMNS)].to_numpy(dtype=float)
    N, m, dim = setup.particles, setup.material.mass, setup.dimension
    mean_v2 = values[:, 3] / N
    v_T2 = 2 / dim * mean_v2  # v_T^2 = 2T/m with T = m <v^2> / d
    contact_energy = elastic_energy(setup.material, df["overlap_moment"].to_numpy()) / (m * values[:, 3] / 2)
    shells = {c: df[c].to_numpy() for c in shell_columns()}
    flow = excess_fraction(shells, values[:, 3], N, dim)
    excess = component_excess({**shells, "sum_v2": values[:, 3], "t_over_tauc0": df["sample"].to_numpy()}, N, dim)
    x_moments = np.stack(
        [np.ones(len(df)), mean_v2 / v_T2, values[:, 4] / N / v_T2**2, values[:, 5] / N / v_T2**3], axis=1
    )
    ts = pd.DataFrame(
        {
            "t": df["sample"].to_numpy() * setup.sample_time,
            "t_over_tauc0": df["sample"].to_numpy() * setup.sample_time / setup.tauc0,
            "T_over_T0": m * mean_v2 / dim / setup.T0,
            "a2": sonine_coefficient(2, x_moments, dim),
            "a3": sonine_coefficient(3, x_moments, dim),
            "contact_fraction": df["n_contact"].to_numpy() / N,
            "contact_energy_fraction": contact_energy,
            "T_total_over_T0": m * mean_v2 / dim / setup.T0 * (1 + contact_energy),
            **dict(
                zip(
                    ("shear_signal", "density_signal"),
                    signals(df["shear_modes"].to_numpy(), df["density_modes"].to_numpy(), values[:, 3], N, dim),
                    strict=True,
                )
            ),
            "flow": sum(v for k, v in flow.items() if not k.endswith("_transverse")),
            "flow_transverse": sum(v for k, v in flow.items() if k.endswith("_transverse")),
            **{c: excess[c].to_numpy() for c in EXCESS_COLUMNS},
        }
    )
    if collisions is None:
        nan = np.full(len(ts), np.nan)
        ts = ts.assign(**{c: nan for c in (*COLLISION_SUMS, *DIAGNOSTIC_COLUMNS)})
    else:
        ts = pd.concat([ts, sample_sums(collisions, setup)], axis=1)
        ts = pd.concat([ts, run_diagnostics(ts, N, dim, law, setup.delta)], axis=1)
    return ts.assign(**_contact_values(pairs, setup, len(ts)))


def _contact_values(pairs, setup, rows):
    """{column: per-sample values} of CONTACT_VALUE_COLUMNS from pair_distances.csv (verified by
    pair_distances.read_pair_distances: its samples 1 .. rows - 1 in order), NaN at t = 0."""
    out = {c: np.full(rows, np.nan) for c in CONTACT_VALUE_COLUMNS}
    if pairs is None:
        return out
    geometry = (setup.particles, setup.box, setup.material.diameter, setup.dimension)
    v_T0 = np.sqrt(2 * setup.T0 / setup.material.mass)
    units = {"approaching": 1.0, "receding": 1.0, **{f"speed{k}_": v_T0**k for k in SPEED_POWERS}}
    for name, kind in zip(CONTACT_VALUE_COLUMNS, KINDS, strict=True):
        sums = pairs[[f"{kind}{b}" for b in range(BINS)]].to_numpy()
        out[name][1:] = contact_values(sums / units[kind], *geometry)
    return out


def ensemble(runs):
    """Average per-seed timeseries (same time grid) with standard errors of the mean.

    Columns: t, t_over_tauc0, then X and X_err for T_over_T0, a2, a3, contact_fraction,
    contact_energy_fraction, T_total_over_T0; the largest
    shear_signal and density_signal over the seeds (X_max); n_seeds.  With one seed the errors are NaN.
    """
    grid = runs[0]["t_over_tauc0"].to_numpy()
    for r in runs[1:]:
        if len(r) != len(grid) or not np.allclose(r["t_over_tauc0"], grid):
            raise ValueError("seeds of one case must share the time grid")
    out = {"t": runs[0]["t"].to_numpy(), "t_over_tauc0": grid}
    for col in QUANTITIES:
        stack = np.stack([r[col].to_numpy() for r in runs])
        out[col] = stack.mean(axis=0)
        out[err(col)] = standard_error(stack, axis=0)
    for col in SIGNALS:
        out[f"{col}_max"] = np.max([r[col].to_numpy() for r in runs], axis=0)
    out["n_seeds"] = len(runs)
    return pd.DataFrame(out)
