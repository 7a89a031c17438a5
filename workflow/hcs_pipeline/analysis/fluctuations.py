"""Part (iv)'s flow share predicted: the hydrodynamic fluctuations of the case's own box in the Boltzmann gas
(theory.dsmc_box) and in linear fluctuating hydrodynamics (theory.hydrodynamics), beside the DEM's.

Each Fourier shell's excess over equipartition per velocity component, x, is the same for any N, so the
three compare directly (results/hcs/fluctuations.csv, per case, shell, component and time window).  The box
DSMC's flow, scaled to the DEM's N, through the DEM's estimator of the flow share
(molecular_chaos.propagate), is the flow share a Boltzmann gas in the DEM's box has: what of the DEM's
flow share is Boltzmann physics (``flow_boltzmann`` in beyond.csv) and what is beyond it (``flow_beyond``).
"""

import numpy as np
import pandas as pd

from theory.fourier_shells import SHELLS, component_excess, modes
from theory.hcs import constant_restitution_variants, hcs_reduced
from theory.hydrodynamics import CoolingGas, box_edge, mode_excess, wavenumbers
from theory.statistics import standard_error

from ..rundata.columns import err
from ..rundata.tables import EXCESS_COLUMNS
from .molecular_chaos import _interval_mean, chaos_cooling_rate, propagate

__all__ = ["box_of", "run_box_dsmc", "box_ensemble", "predicted_excess", "fluctuation_windows", "WINDOWS"]

#: The time windows of fluctuations.csv, as fractions of the run (the first holds the modes' growth).
WINDOWS = ((0.0, 1 / 6), (1 / 6, 1 / 3), (1 / 3, 2 / 3), (2 / 3, 1.0))
#: The parts of each shell's excess (columns x{s}_{part}).
PARTS = ("transverse", "longitudinal")


def box_of(setup):
    """The case's box edge in l0 = v_T(0) tau_c(0) (theory.hydrodynamics.box_edge, the DEM's L)."""
    return box_edge(setup.particles, setup.packing_fraction, setup.dimension, setup.g2)


def run_box_dsmc(setup, t_max, law, seeds, sample_interval, settings, reference):
    """The box DSMC of the case, one row per seed and sample: ``seed``, ``t_over_tauc0``, ``T_over_T0``, the
    excess columns (rundata.tables.EXCESS_COLUMNS), ``flow`` and ``flow_transverse`` scaled to the DEM's N
    (theory.dsmc_box.scaled_flow, summed over the shells) and ``share_flow``: the flow's share of ln T through
    the DEM's estimator, with the cooling rate of molecular chaos along the large-N ``reference`` (its
    T_over_T0, a2, a3 on the same grid).  ``settings``: box_dsmc's particles_per_cell, cells_per_mfp, step.
    The DSMC simulates particles_per_cell per cell (N', usually more than the DEM's N)."""
    from theory import dsmc_box  # here: its numba kernels cost the jobs that only read the fluctuations 0.3 s

    box = box_of(setup)
    cells = dsmc_box.cells_per_edge(box, setup.dimension, settings["cells_per_mfp"])
    simulated = int(settings["particles_per_cell"] * cells**setup.dimension)
    rows = []
    for seed in seeds:
        run = dsmc_box.run(
            box,
            simulated,
            seed,
            law,
            t_max,
            delta=setup.delta,
            dim=setup.dimension,
            cells_per_mfp=settings["cells_per_mfp"],
            step=settings["step"],
            sample_interval=sample_interval,
        )
        flow = dsmc_box.scaled_flow(run.samples, simulated, setup.particles, setup.dimension)
        excess = component_excess(run.samples, simulated, setup.dimension)
        frame = pd.DataFrame(
            {
                "seed": seed,
                "t_over_tauc0": run.samples["t_over_tauc0"],
                "T_over_T0": run.samples["T_over_T0"],
                **{c: excess[c] for c in EXCESS_COLUMNS},
                "flow": sum(flow[f"flow{s}"] for s in SHELLS),
                "flow_transverse": sum(flow[f"flow{s}_transverse"] for s in SHELLS),
            }
        )
        frame["share_flow"] = flow_share(frame, reference, setup, law)
        rows.append(frame)
    out = pd.concat(rows, ignore_index=True)
    out.attrs.update(simulated=simulated, cells=cells, box=box)
    return out


def flow_share(run, reference, setup, law):
    """The share of ln T a flow fraction f(t) (``run["flow"]``) makes, as molecular_chaos.run_diagnostics
    computes the DEM's: propagate of -(1 + beta) f with molecular chaos's zeta, beta along ``reference``."""
    t = run["t_over_tauc0"].to_numpy()
    states = {q: np.interp(t, reference["t_over_tauc0"], reference[q]) for q in ("T_over_T0", "a2", "a3")}
    zeta, beta = chaos_cooling_rate(states["T_over_T0"], states["a2"], states["a3"], setup.dimension, law, setup.delta)
    flow = run["flow"].to_numpy()
    return propagate(t, zeta, beta, -(1 + _interval_mean(beta)) * _interval_mean(flow))


def box_ensemble(box_runs):
    """Seed mean and standard error of every column of :func:`run_box_dsmc`'s table, per time."""
    columns = [c for c in box_runs.columns if c not in ("seed", "t_over_tauc0")]
    stacks = {c: np.stack([g[c].to_numpy() for _, g in box_runs.groupby("seed")]) for c in columns}
    out = {"t_over_tauc0": box_runs.loc[box_runs["seed"] == box_runs["seed"].iloc[0], "t_over_tauc0"].to_numpy()}
    for c, stack in stacks.items():
        out[c], out[err(c)] = stack.mean(axis=0), standard_error(stack, axis=0)
    return pd.DataFrame(out)


def predicted_excess(setup, t, coefficients="table_I", noise=1.0):
    """Linear fluctuating hydrodynamics' excess columns at the times t, along the theory's T(t) (the
    first-Sonine moment equations of the exact law, sonine_exact; Haff's law for a control), from
    equipartition: no number from the DEM runs.  A control has no longitudinal prediction (NaN).
    ``noise``: the noise over its fluctuation-dissipation value (the excess is linear in it)."""
    t = np.asarray(t, dtype=float)
    if setup.restitution.constant:
        gas = CoolingGas(setup.dimension, setup.packing_fraction, epsilon=setup.restitution.epsilon, g2=setup.g2)
        theta = constant_restitution_variants(gas.epsilon, t, dim=setup.dimension)["T_over_T0_haff"].to_numpy()
    else:
        gas = CoolingGas(
            setup.dimension, setup.packing_fraction, delta=setup.delta, coefficients=coefficients, g2=setup.g2
        )
        theta = hcs_reduced(setup.delta, t, "sonine_exact", dim=setup.dimension)["T_over_T0"].to_numpy()
    out = {"t_over_tauc0": t}
    for s, k in wavenumbers(box_of(setup)).items():
        if not modes(setup.dimension)[s]:  # |n|^2 = 3 has no modes in 2D
            out[f"x{s}_transverse"] = out[f"x{s}_longitudinal"] = np.full(t.size, np.nan)
            continue
        x = mode_excess(gas, k, t, theta, noise=noise, longitudinal=not setup.restitution.constant)
        out[f"x{s}_transverse"], out[f"x{s}_longitudinal"] = x["transverse"].to_numpy(), x["longitudinal"].to_numpy()
    return pd.DataFrame(out)


def _window_means(frame, column, t_max):
    t = frame["t_over_tauc0"].to_numpy()
    values = frame[column].to_numpy()
    return [float(np.mean(values[(t > lo * t_max) & (t <= hi * t_max)])) for lo, hi in WINDOWS]


def fluctuation_windows(case, dem_runs, box_runs, predictions, t_max, silent=None):
    """Per shell, part and window: the DEM's excess (mean of its seeds' window means, standard error over
    them), the box DSMC's, the predictions' ({coefficients: predicted_excess table}), DEM - DSMC and its z;
    with ``silent`` (Table I's prediction without noise) also the noise, over its fluctuation-dissipation
    value, with which Table I's hydrodynamics gives the DEM's and the DSMC's excess (``noise_dem``,
    ``noise_dsmc``; the excess is linear in the noise)."""
    dsmc_seeds = [g for _, g in box_runs.groupby("seed")]
    rows = []
    for s in SHELLS:
        for part in PARTS:
            column = f"x{s}_{part}"
            dem = np.array([_window_means(r, column, t_max) for r in dem_runs])
            box = np.array([_window_means(r, column, t_max) for r in dsmc_seeds])
            if np.all(np.isnan(dem)):
                continue
            theory = {name: _window_means(p, column, t_max) for name, p in predictions.items()}
            quiet = _window_means(silent, column, t_max) if silent is not None else None
            for w, (lo, hi) in enumerate(WINDOWS):
                row = {"case": case, "shell": s, "part": part, "t_start": lo * t_max, "t_end": hi * t_max}
                row |= {"dem": dem[:, w].mean(), "dem_err": standard_error(dem[:, w]), "dem_seeds": len(dem)}
                row |= {"dsmc": box[:, w].mean(), "dsmc_err": standard_error(box[:, w]), "dsmc_seeds": len(box)}
                row |= {f"theory_{name}": values[w] for name, values in theory.items()}
                row["dem_minus_dsmc"] = row["dem"] - row["dsmc"]
                row["dem_minus_dsmc_err"] = float(np.hypot(row["dem_err"], row["dsmc_err"]))
                row["dem_minus_dsmc_z"] = row["dem_minus_dsmc"] / row["dem_minus_dsmc_err"]
                if quiet is not None:
                    noisy = theory["table_I"][w] - quiet[w]  # the excess the FDT noise makes
                    for source in ("dem", "dsmc"):
                        row[f"noise_{source}"] = (row[source] - quiet[w]) / noisy
                        row[f"noise_{source}_err"] = row[f"{source}_err"] / abs(noisy)
                rows.append(row)
    return pd.DataFrame(rows)
