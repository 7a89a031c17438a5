"""The seeded shear mode's growth in each instability box, measured and predicted.

A run (engine.shear_wave_run) gives, every sample, T/T0 and the amplitude A/v_T(0) of u_y ~ sin(2 pi x/L).
The mode's amplitude over the thermal speed, r = A / (U sqrt(T/T0)), grows while the box is unstable
(zeta/2 > nu k^2) and falls once it is stable; the seed mean of A follows linear hydrodynamics (the noise
averages out), so the measured growth is

    G(t) = <r(t)> / <r(t_0)>,  t_0 = START,

with its jackknife error over the seeds.  G starts at t_0 because the runs start from local equilibrium: the
shear stress builds up over a few tau_c(0), and meanwhile the mode does not decay while the gas cools (the
transport study's ``start``).  The predictions (theory.hydrodynamics.shear_amplitude), from the same t_0:
with each coefficient set's viscosity and cooling (``own``: the theory's T(t) from T0), and with its viscosity
along the measured T(t) (``along``: the DEM's cooling, the theory's nu only).  The box stops being unstable at
the theory's T* (restabilisation); measured, the mode's peak: the maximum of the seed-mean curve smoothed
over SMOOTH, with its spread over bootstrap resamples of the seeds.
"""

import math

import numpy as np
import pandas as pd

from theory.hydrodynamics import (
    critical_size,
    mode_excess,
    restabilisation,
    restabilisation_time,
    scaled_time,
    shear_amplitude,
)

from ..config.wave_box import box_gas, box_law

__all__ = [
    "START",
    "SMOOTH",
    "theories",
    "mode_wavenumber",
    "box_growth",
    "box_summary",
    "paired_amplitudes",
    "study_tables",
]

#: First time of the growth [tau_c(0)]: the shear stress has built up from the start's local equilibrium.
START = 5.0
#: Window [tau_c(0)] of the running mean through which the peak is found.
SMOOTH = 10.0
#: Bootstrap resamples of the seeds for the peak's spread.
RESAMPLES = 400


def theories(box):
    """The coefficient sets a box is predicted with: the viscoelastic law's Table I and its first-Sonine
    values without the delta' expansion; a constant restitution's first-Sonine eta(alpha) and Haff."""
    return ("table_I", "first_sonine") if "delta" in box_law(box) else ("first_sonine",)


def _gas(box, wave, coefficients):
    # CoolingGas ignores the coefficient set of a constant restitution (first-Sonine eta(alpha), Haff)
    coefficients = "table_I" if "epsilon" in box_law(box) else coefficients
    return box_gas(box, wave.case.packing_fraction, coefficients, g2=wave.case.g2)


def mode_wavenumber(wave):
    """k l0 of the seeded mode, l0 = v_T(0) tau_c(0) (theory.hydrodynamics's length unit)."""
    return wave.k * wave.thermal_speed * wave.case.tauc0


def _ratios(runs, wave):
    """Per seed (columns) and time (rows): r = A / (U sqrt(T/T0)), and T/T0."""
    t = runs[0]["t_over_tauc0"].to_numpy()
    for run in runs[1:]:
        if not np.allclose(run["t_over_tauc0"].to_numpy(), t, rtol=1e-12, atol=0.0):
            raise ValueError("the seeds' runs of one box must share their time grid")
    T = np.column_stack([run["T_over_T0"].to_numpy() for run in runs])
    A = np.column_stack([run["amplitude"].to_numpy() for run in runs])
    return t, A / (wave.amplitude * np.sqrt(T)), T


def _from_start(runs, wave):
    """:func:`_ratios` from START on: t, r, T."""
    t, r, T = _ratios(runs, wave)
    keep = t >= START - 1e-9
    return t[keep], r[keep], T[keep]


def _jackknife(statistic, *per_seed):
    """The jackknife error over the seeds (the columns of each array of ``per_seed``) of ``statistic``."""
    n = per_seed[0].shape[1]
    leave_out = np.array([statistic(*(np.delete(a, j, axis=1) for a in per_seed)) for j in range(n)])
    return np.sqrt((n - 1) / n * ((leave_out - leave_out.mean(axis=0)) ** 2).sum(axis=0))


def _growth(r, i0):
    """G = <r(t)> / <r(t0)> over the seeds (columns) of r."""
    return r.mean(axis=1) / r[i0].mean()


def box_growth(runs, wave, box):
    """The box's table per sample from START on: t, tau (scaled time, collisions per particle over those at T0),
    T/T0 (seed mean), G and its error, and each theory's G, own cooling and along the measured T."""
    t, r, T = _from_start(runs, wave)
    theta = T.mean(axis=1)
    out = {"t_over_tauc0": t, "tau": scaled_time(t, theta), "T_over_T0": theta}
    out["growth"], out["growth_err"] = _growth(r, 0), _jackknife(lambda r_: _growth(r_, 0), r)
    k = mode_wavenumber(wave)
    for name in theories(box):
        gas = _gas(box, wave, name)
        out[f"growth_{name}"] = np.exp(shear_amplitude(gas, k, t))
        out[f"growth_{name}_along"] = np.exp(shear_amplitude(gas, k, t, theta))
    return pd.DataFrame(out).assign(box=box["name"])


def _smoothed_peak(t, r, i0):
    g = _growth(r, i0)
    width = max(1, int(round(SMOOTH / np.median(np.diff(t)))))
    smooth = np.convolve(g, np.ones(width) / width, mode="valid")
    return t[width // 2 : width // 2 + smooth.size][np.argmax(smooth)]


def _peak(runs, wave, seed=0):
    """The measured peak time and its 16 and 84 % points over bootstrap resamples of the seeds."""
    t, r, _ = _from_start(runs, wave)
    rng = np.random.default_rng(seed)
    n = r.shape[1]
    spread = [_smoothed_peak(t, r[:, rng.integers(0, n, n)], 0) for _ in range(RESAMPLES)]
    return _smoothed_peak(t, r, 0), *np.percentile(spread, [16, 84])


def _z(difference, error):
    """The difference in units of its error; NaN without one (runs that agree seed for seed)."""
    return difference / error if error > 0 else float("nan")


def _unseeded_peak(gas, box, t_max):
    """When the same box, not seeded, holds most energy in its longest shear mode beyond equipartition
    (theory.hydrodynamics.mode_excess: fluctuation-dissipation noise at the local T) within 4 t_max [tau_c(0)]:
    noise keeps feeding the mode after T*, so its energy peaks long after t*, if at all (then 4 t_max)."""
    t = np.linspace(0.0, 4 * t_max, 801)
    excess = mode_excess(gas, 2 * math.pi / box, t, longitudinal=False)["transverse"].to_numpy()
    return float(t[np.argmax(excess)])


def _viscosity_factor(runs, wave, growth, name):
    """The factor on the theory's viscosity that makes its growth along the measured T fit the DEM's: ln G =
    -ln(T/T(t0))/2 - f V(t), V = k^2 int nu dt (from ``growth_<name>_along``), f by least squares through the
    origin over the samples, and its jackknife error over the seeds.  1: the theory's nu; above 1: the DEM's
    mode is damped more."""
    _, r, T = _from_start(runs, wave)
    theta = growth["T_over_T0"].to_numpy()
    viscous = -0.5 * np.log(theta / theta[0]) - np.log(growth[f"growth_{name}_along"].to_numpy())

    def fit(r_, T_):
        mean_T = T_.mean(axis=1)
        y = -0.5 * np.log(mean_T / mean_T[0]) - np.log(_growth(r_, 0))
        return float(y @ viscous / (viscous @ viscous))

    return fit(r, T), float(_jackknife(fit, r, T))


def box_summary(runs, wave, box, growth):
    """One row per box: its N, L/L_c(0) of each theory, the predicted T* and t*, the measured peak (time,
    16-84 % band, T/T0 there, G there), at the last sample G against each theory (z: in G's error), and the
    factor on each theory's viscosity that fits the DEM's growth along its measured cooling."""
    L = 2 * math.pi / mode_wavenumber(wave)  # the box edge in l0
    row = {
        "box": box["name"],
        "law": "constant" if "epsilon" in box_law(box) else "viscoelastic",
        **box_law(box),
        "seeds": len(runs),
        "particles": wave.case.particles,
        "amplitude": wave.amplitude,
        "k_lambda": wave.k_lambda,
        "t_max": float(growth["t_over_tauc0"].iloc[-1]),
    }
    peak, low, high = _peak(runs, wave)
    at_peak = growth.iloc[int(np.argmin(np.abs(growth["t_over_tauc0"] - peak)))]
    last = growth.iloc[-1]
    row.update(
        peak_t=peak,
        peak_t_low=low,
        peak_t_high=high,
        peak_T=at_peak["T_over_T0"],
        peak_growth=at_peak["growth"],
        peak_growth_err=at_peak["growth_err"],
        final_growth=last["growth"],
        final_growth_err=last["growth_err"],
    )
    for name in theories(box):
        gas = _gas(box, wave, name)
        row[f"size_{name}"] = L / critical_size(gas)
        row[f"T_star_{name}"] = restabilisation(gas, L) if row["law"] == "viscoelastic" else float("nan")
        row[f"t_star_{name}"] = restabilisation_time(gas, L) if row["law"] == "viscoelastic" else float("inf")
        row[f"unseeded_peak_t_{name}"] = _unseeded_peak(gas, L, row["t_max"])
        row[f"viscosity_factor_{name}"], row[f"viscosity_factor_{name}_err"] = _viscosity_factor(
            runs, wave, growth, name
        )
        for variant in ("", "_along"):
            column = f"growth_{name}{variant}"
            row[f"final_{column}"] = last[column]
            row[f"final_z_{name}{variant}"] = _z(last["growth"] - last[column], last["growth_err"])
    return row


def paired_amplitudes(runs_a, runs_b, wave_a, wave_b):
    """Two boxes alike but for U, seed by seed (a seed starts from the same positions and thermal velocities
    in both): the difference of their G at the last sample and its paired jackknife error."""
    _, ra, _ = _from_start(runs_a, wave_a)
    _, rb, _ = _from_start(runs_b, wave_b)
    diff = lambda a, b: _growth(a, 0)[-1] - _growth(b, 0)[-1]  # noqa: E731
    return diff(ra, rb), float(_jackknife(diff, ra, rb))


def _twin(box, boxes):
    """The box alike but for its name and a larger amplitude, if the study has one."""
    plain = lambda b: {**b, "name": None, "amplitude": None}  # noqa: E731
    return next(
        (
            name
            for name, (other, wave) in boxes.items()
            if plain(other) == plain(box) and wave.amplitude > boxes[box["name"]][1].amplitude
        ),
        None,
    )


def study_tables(boxes, runs):
    """The study's growth table (every box's :func:`box_growth`) and summary (one :func:`box_summary` row per
    box; a box at a smaller U than its twin also gets their ``paired_difference`` of G at the last sample).
    ``boxes``: {name: (box, wave)}; ``runs``: {name: the seeds' tables}."""
    growth = {name: box_growth(runs[name], wave, box) for name, (box, wave) in boxes.items()}
    rows = []
    for name, (box, wave) in boxes.items():
        row = box_summary(runs[name], wave, box, growth[name])
        twin = _twin(box, boxes)
        if twin:
            row["paired_with"] = twin
            row["paired_difference"], row["paired_difference_err"] = paired_amplitudes(
                runs[name], runs[twin], wave, boxes[twin][1]
            )
        rows.append(row)
    return pd.concat(growth.values(), ignore_index=True), pd.DataFrame(rows)
