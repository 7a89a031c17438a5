r"""Table I's fourth row in the DEM: the cooling coefficient :math:`\zeta^{(0)}\eta_0/(nT)` of each case, window
by window, from the collisions the runs counted, beside Table I, the first Sonine approximation and the
homogeneous DSMC of the same case.

In the runs' reduced units (t in :math:`\tau_c(0)`, Enskog's, with the box's contact value g2; energies in
:math:`m v_T(0)^2`; :math:`\theta = T/T_0`) the thermal kinetic energy is :math:`N d\,\theta_{th}/4` with
:math:`\theta_{th} = \theta(1 - f)` (f: the flow, ``fourier_shells``), and :math:`\zeta\eta_0/(nT) =
\zeta\tau_c(T)(d + 2)/4` with :math:`\tau_c(T) = \tau_c(0)/\sqrt{\theta_{th}}`, the form of
``docs/transport.md``.  Both the DEM's :math:`\zeta` and its :math:`\tau_c` carry Enskog's factor, so the
value compares with the dilute Table I as :math:`\zeta/g_2` does.  Two DEM values per window:

* ``counted``: the energy the rebuilt collisions removed (``rundata.rebuilt_collisions``, ``energy_removed``)
  over the thermal energy and the time, interval by interval: the collision integral the paper's
  :math:`\zeta` is, measured;
* ``from_temperature``: the DEM's own cooling, :math:`2(\theta_e^{-1/2} - \theta_s^{-1/2})/\Delta s\,(d+2)/4`
  (what the cooling study measures in the DSMC); it differs from ``counted`` by the energy the count misses,
  the energy held in flow and in contacts (the shares of ``molecular_chaos.run_diagnostics``).

Beside them: Table I (Eq. ``eq:zetax``, 2D ``eq:zeta0_2D_visco``) at the window's mean :math:`\delta'`
(viscoelastic cases); the first-Sonine value at the window's measured a2, no :math:`\delta'` expansion
(:func:`theory.transport_quadrature.first_sonine_zeta_at`, the control at its realised epsilon); and the
homogeneous DSMC of the case (the exact law, dsmc_<law>.csv) from its temperature over the same window.
"""

import numpy as np
import pandas as pd

from theory import delta_prime_reduced
from theory.statistics import standard_error
from theory.transport import reduced_coefficient
from theory.transport_quadrature import first_sonine_zeta_at

__all__ = ["windows", "counted_zeta", "zeta_from_temperature", "cooling_table"]


def windows(t_max, length):
    """Consecutive windows [start, end] of ``length`` tau_c(0) from 0 to ``t_max``; the last may end up to 1 %
    of its length early, at ``t_max`` (a run's last sample falls a rounding short of its t_max); a run shorter
    than one window has the one window [0, t_max]."""
    count = max(1, int(np.floor(t_max / length + 0.01)))
    edges = np.minimum(np.arange(count + 1) * float(length), t_max)
    return list(zip(edges[:-1].tolist(), edges[1:].tolist(), strict=True))


def _unit(dim, theta):
    """eta0 / (n T tau_c(0)) at theta = T/T0: (d + 2)/4 over sqrt(theta)."""
    return (dim + 2) / 4 / np.sqrt(theta)


def counted_zeta(ts, particles, dim, start, end):
    """zeta eta0/(nT) of one run over [start, end] from its counted losses: the time mean of each interval's
    energy_removed over its thermal energy N d theta_th/4 and its length, in the units of Table I."""
    t = ts["t_over_tauc0"].to_numpy()
    thermal = ts["T_over_T0"].to_numpy() * (1 - ts["flow"].to_numpy())
    theta = 0.5 * (thermal[1:] + thermal[:-1])
    dt = np.diff(t)
    inside = (t[1:] > start + 1e-9) & (t[1:] <= end + 1e-9)
    if not inside.any():
        raise ValueError(f"no sample interval ends in the window [{start}, {end}] tau_c(0)")
    removed = ts["energy_removed"].to_numpy()[1:]
    zeta = removed / (dt * particles * dim * theta / 4) * _unit(dim, theta)
    return float(np.sum(zeta[inside] * dt[inside]) / np.sum(dt[inside]))


def zeta_from_temperature(table, dim, start, end, column="T_over_T0"):
    """zeta eta0/(nT) over [start, end] from a temperature curve: with theta = T/T0 and s = t/tau_c(0),
    zeta tau_c(0)/sqrt(theta) = 2 d(theta^-1/2)/ds, whose mean is 2 (theta_e^-1/2 - theta_s^-1/2)/(end - start),
    times eta0/(n T tau_c) = (d + 2)/4; theta interpolated at the window's ends."""
    t = table["t_over_tauc0"].to_numpy()
    if start < t[0] - 1e-9 or end > t[-1] + 1e-9:
        raise ValueError(f"the window [{start}, {end}] tau_c(0) is outside the table's times [{t[0]}, {t[-1]}]")
    theta_start, theta_end = np.interp([start, end], t, table[column].to_numpy())
    return float(2 * (theta_end**-0.5 - theta_start**-0.5) / (end - start) * (dim + 2) / 4)


def _window_mean(table, column, start, end):
    t = table["t_over_tauc0"].to_numpy()
    inside = (t >= start - 1e-9) & (t <= end + 1e-9)
    return float(table[column].to_numpy()[inside].mean())


def _z(theory, measured, error):
    return (theory - measured) / error if error > 0 else np.nan


def cooling_table(name, runs, dsmc, setup, law, length):
    """One case's rows: per window of ``length`` tau_c(0), the DEM's ``counted`` and ``from_temperature``
    zeta eta0/(nT) (means over the seeds' ``runs``, their timeseries, with standard errors), the window's mean
    thermal ``delta_prime`` and ``a2``, ``table_I`` (viscoelastic cases; NaN for the control),
    ``first_sonine_measured_a2`` (``law``: the case's collisions), ``dsmc`` (the homogeneous DSMC ``dsmc``)
    and the z-scores (theory - DEM counted) / its error."""
    dim, rows = setup.dimension, []
    viscoelastic = not setup.restitution.constant
    t_max = min(float(table["t_over_tauc0"].iloc[-1]) for table in (*runs, dsmc))  # the times all of them cover
    for start, end in windows(t_max, length):
        counted = np.array([counted_zeta(r, setup.particles, dim, start, end) for r in runs])
        cooled = np.array([zeta_from_temperature(r, dim, start, end) for r in runs])
        thermal = pd.concat([r.assign(thermal=r["T_over_T0"] * (1 - r["flow"])) for r in runs])
        theta = _window_mean(thermal, "thermal", start, end)
        a2 = _window_mean(thermal, "a2", start, end)
        delta_prime = float(delta_prime_reduced(setup.delta, theta)) if viscoelastic else 0.0
        table_I = float(reduced_coefficient("zeta", delta_prime, dim)) if viscoelastic else np.nan
        sonine = float(first_sonine_zeta_at(delta_prime, a2, law, dim))
        reference = zeta_from_temperature(dsmc, dim, start, end)
        err = float(standard_error(counted))
        rows.append(
            {
                "case": name,
                "dimension": dim,
                "t_start": start,
                "t_end": end,
                "delta_prime": delta_prime,
                "a2": a2,
                "counted": float(counted.mean()),
                "counted_err": err,
                "from_temperature": float(cooled.mean()),
                "from_temperature_err": float(standard_error(cooled)),
                "seeds": len(runs),
                "table_I": table_I,
                "table_I_z": _z(table_I, counted.mean(), err),
                "first_sonine_measured_a2": sonine,
                "first_sonine_z": _z(sonine, counted.mean(), err),
                "dsmc": reference,
                "dsmc_z": _z(reference, counted.mean(), err),
            }
        )
    return pd.DataFrame(rows)
