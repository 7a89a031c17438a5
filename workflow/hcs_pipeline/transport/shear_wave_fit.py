"""The DEM gas's viscosity from its shear wave's decay (see engine.shear_wave_run)."""

import math

import numpy as np

from theory.collision import delta_prime
from theory.transport import eta0

from ..config.wave_box import ShearWave


def _viscous_time(t_over_tauc0, T_over_T0, wave: ShearWave):
    """s(t) = int_0^t E(phi) eta0(T) k^2 / (m n) dt' along the measured T(t) (trapezoid rule)."""
    setup = wave.case
    rate = wave.enskog_factor(T_over_T0) * eta0(T_over_T0 * setup.T0, setup.material)
    rate *= wave.k**2 / (setup.material.mass * setup.n)
    dt = np.diff(t_over_tauc0) * setup.tauc0
    return np.concatenate([[0.0], np.cumsum(dt * (rate[1:] + rate[:-1]) / 2)])


def _slope(runs, wave, window):
    t = runs[0]["t_over_tauc0"].to_numpy()
    T = np.mean([r["T_over_T0"].to_numpy() for r in runs], axis=0)
    A = np.mean([r["amplitude"].to_numpy() for r in runs], axis=0)
    s = _viscous_time(t, T, wave)
    inside = (t >= window[0]) & (t <= window[1])
    if not np.all(A[inside] > 0):
        raise ValueError(
            f"the seeds' mean amplitude reaches {A[inside].min():.3g} in {window}: the wave is lost in the noise"
        )
    return -np.polyfit(s[inside], np.log(A[inside]), 1)[0], float(T[inside].mean())


def decay_fit(runs, wave: ShearWave, window):
    """eta / (E eta0) in ``window`` (t_start, t_end) [tau_c(0)]: the slope of ln <A> against s(t), with <A>
    and T the means over the seeds' tables ``runs``; its error by the jackknife over the seeds.  Returns
    (value, error, delta' at the window's mean T)."""
    if len(runs) < 2:
        raise ValueError("the jackknife needs two seeds or more")
    grids = {tuple(r["t_over_tauc0"].round(9)) for r in runs}
    if len(grids) != 1:
        raise ValueError("the seeds' runs are on different time grids")
    value, T = _slope(runs, wave, window)
    partial = np.array([_slope(runs[:i] + runs[i + 1 :], wave, window)[0] for i in range(len(runs))])
    n = len(runs)
    error = math.sqrt((n - 1) / n * np.sum((partial - partial.mean()) ** 2))
    return float(value), error, float(delta_prime(wave.case.material, T * wave.case.T0))
