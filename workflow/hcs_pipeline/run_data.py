"""A cooling run's data: moments.txt verified, turned into T(t), a2(t), a3(t) and the collision
diagnostics (timeseries.csv), averaged over independent seeds (ensemble.csv), and read back verified.

a2 and a3 are the Sonine projections of ``theory.sonine.sonine_coefficient``.
"""

import math
from pathlib import Path

import numpy as np
import pandas as pd

from theory.sonine import sonine_coefficient

from .collision_statistics import DIAGNOSTIC_COLUMNS, RATIO_COLUMNS, run_diagnostics
from .collisions import SUM_COLUMNS as COLLISION_SUMS
from .collisions import sample_sums
from .columns import err
from .contact import elastic_energy
from .fourier_shells import excess_fraction, shell_columns
from .homogeneity import signals

__all__ = [
    "MomentError",
    "MOMENT_COLUMNS",
    "SUM_COLUMNS",
    "steps_per_sample",
    "read_moments",
    "read_segment",
    "timeseries",
    "ensemble",
    "read_timeseries",
    "read_ensemble",
    "TIMESERIES_COLUMNS",
    "MOMENTUM_TOLERANCE",
    "TEMPERATURE_RISE_TOLERANCE",
]

#: Largest allowed |total momentum| / (N m v_T(0)): the periodic gas conserves momentum exactly.
MOMENTUM_TOLERANCE = 1e-8
#: Largest allowed rise of the kinetic T above T0 in a cooling run, relative.  Kinetic plus elastic
#: energy only falls, so the kinetic T can exceed T0 only by the integrator's energy error, which
#: is O((dt/t_col)^2) per collision: 4e-4 of a collision's energy at n_dt = 50.
TEMPERATURE_RISE_TOLERANCE = 1e-3
#: The columns of moments.txt, as in.hcs prints them (its fix print title; tests/test_moments.py
#: checks in.hcs against this tuple).
MOMENT_COLUMNS = (
    "sample",
    "step",
    "dt",
    "speed_max",
    "sum_vx",
    "sum_vy",
    "sum_vz",
    "sum_v2",
    "sum_v4",
    "sum_v6",
    "n_contact",
    "shear_modes",
    "density_modes",
    "contact_pairs",
    "overlap_moment",
    "overlaps_beyond",
    *shell_columns(),
)
#: The columns of the sums over particles (cooling.velocity_sums computes them for a state).
SUM_COLUMNS = MOMENT_COLUMNS[4:10]
_BYTES_PER_LINE = 25 * len(MOMENT_COLUMNS)  # a moments.txt line: numbers of at most 25 characters
#: Relative rounding allowed in the time-grid checks: LIGGGHTS prints 15 significant digits.
_PRINTED = 1e-12


class MomentError(RuntimeError):
    """Run data that cannot come from a valid run; the message names the file, the line and the check."""


def _fail(path, line, check, detail):
    raise MomentError(f"{path}, line {line}: {check}: {detail}")


def _rows(path, first, samples):
    """The numbers of a moments file holding samples ``first`` .. ``first + samples - 1``: size, header,
    row count, columns, finite numbers and the sample numbers checked."""
    if not path.is_file():
        raise MomentError(f"{path}: not a regular file (check: moments.txt exists)")
    if path.stat().st_size > (samples + 1) * _BYTES_PER_LINE:
        raise MomentError(
            f"{path}: {path.stat().st_size} bytes, more than {samples + 1} lines can hold (check: file size)"
        )
    lines = path.read_text(errors="replace").splitlines()
    if not lines or lines[0].split() != list(MOMENT_COLUMNS):
        _fail(path, 1, "header", f"expected {' '.join(MOMENT_COLUMNS)!r}, got {(lines or [''])[0]!r}")
    if len(lines) - 1 != samples:
        found = f"{len(lines) - 1} rows, expected {samples}; a killed run or a full disk"
        _fail(path, len(lines), "number of samples", found)
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        fields = line.split()
        if len(fields) != len(MOMENT_COLUMNS):
            _fail(path, number, "columns", f"{len(fields)} fields, expected {len(MOMENT_COLUMNS)}")
        try:
            values = [float(x) for x in fields]
        except ValueError:
            _fail(path, number, "numbers", f"not a number in {line!r}")
        if not all(math.isfinite(v) for v in values):
            _fail(path, number, "finite values", line)
        if values[0] != first + number - 2:
            _fail(path, number, "samples", f"sample {values[0]:g}, expected {first + number - 2}")
        rows.append(values)
    return rows


def read_segment(path, first, samples):
    """The data lines of the moments.txt of one run segment (samples ``first`` .. ``first + samples - 1``),
    verified as :func:`read_moments` verifies a whole run's rows (but for the time grid, which needs
    the samples before)."""
    _rows(Path(path), first, samples)
    return "".join(Path(path).read_text().splitlines(keepends=True)[1:])


def steps_per_sample(setup, speed_max, speed_max0):
    """The steps in.hcs takes for a sample that starts with the fastest particle at ``speed_max``
    (``speed_max0`` at t = 0): the same rule as in.hcs, sample_every (v_max / v_max(0))^(1/5) rounded up."""
    if setup.adaptive is None:
        raise ValueError(f"case {setup.name}: adaptive_time_step not given (config.run_settings has it)")
    if not setup.adaptive:
        return np.full(np.shape(speed_max), setup.sample_every)
    return np.ceil(setup.sample_every * (np.asarray(speed_max) / speed_max0) ** 0.2 - 1e-6)


def _check_time_grid(path, df, setup, initial):
    """Every sample spans sample_time exactly, in the number of steps the rule gives (within the
    printed digits: the rule is evaluated at both ends of the printed speed's rounding interval)."""
    steps = np.diff(df["step"].to_numpy(), prepend=0)
    before = np.concatenate([[initial["speed_max"]], df["speed_max"].to_numpy()[:-1]])
    low = steps_per_sample(setup, before * (1 - _PRINTED), initial["speed_max"])
    high = steps_per_sample(setup, before * (1 + _PRINTED), initial["speed_max"])
    bad = (steps < low) | (steps > high) | (steps < 1)
    if bad.any():
        i = int(np.argmax(bad))
        _fail(path, i + 2, "steps", f"{steps[i]:g} steps in sample {i + 1}, the time-step rule gives {high[i]:g}")
    span = steps * df["dt"].to_numpy() / setup.sample_time - 1
    if np.max(np.abs(span)) > _PRINTED * 1e3:
        i = int(np.argmax(np.abs(span)))
        _fail(path, i + 2, "time grid", f"sample {i + 1} spans {span[i]:+.3g} (relative) more than sample_every * dt")


def read_moments(path, setup, initial):
    """moments.txt of in.hcs, verified against the run it must come from.

    Checks, each failure naming the file, the line and the check: a regular file of plausible size
    (a write to a full disk or to /dev/full leaves a short file or none); the header is the column
    contract :data:`MOMENT_COLUMNS`; exactly ``setup.samples`` rows numbered from 1; every value
    finite; each sample made of the steps the time-step rule gives (:func:`steps_per_sample`, from
    the fastest particle at the sample before) that add up to the sample time; the total momentum
    within :data:`MOMENTUM_TOLERANCE`; T never above T0 by more than :data:`TEMPERATURE_RISE_TOLERANCE`;
    every overlap inside the histogram's range, and as many contact pairs in the histogram as the
    particles in contact need (two independent reductions of the same sample's contacts).
    ``initial``: the t = 0 sums (initial.json).
    """
    path = Path(path)
    df = pd.DataFrame(_rows(path, 1, setup.samples), columns=list(MOMENT_COLUMNS))
    _check_time_grid(path, df, setup, initial)
    N, m = setup.particles, setup.material.mass
    drift = np.linalg.norm(df[["sum_vx", "sum_vy", "sum_vz"]].to_numpy(), axis=1) / (N * math.sqrt(2 * setup.T0 / m))
    if np.max(drift) > MOMENTUM_TOLERANCE:
        i = int(np.argmax(drift))
        _fail(path, i + 2, "momentum", f"drift {drift[i]:.3g} > {MOMENTUM_TOLERANCE}")
    rise = df["sum_v2"].to_numpy() / initial["sum_v2"] - 1
    if np.max(rise) > TEMPERATURE_RISE_TOLERANCE:
        i = int(np.argmax(rise))
        _fail(path, i + 2, "cooling", f"T rose {rise[i]:.3g} above T0 (> {TEMPERATURE_RISE_TOLERANCE})")
    beyond = df["overlaps_beyond"].to_numpy() > 0
    if beyond.any():
        i = int(np.argmax(beyond))
        _fail(path, i + 2, "overlaps", f"{df['overlaps_beyond'].iloc[i]:g} beyond the histogram's range")
    unpaired = (2 * df["contact_pairs"] < df["n_contact"]).to_numpy() | (df["overlap_moment"] < 0).to_numpy()
    if unpaired.any():
        i = int(np.argmax(unpaired))
        row = df.iloc[i]
        detail = f"{row['n_contact']:g} particles in contact, {row['contact_pairs']:g} pairs in the histogram"
        _fail(path, i + 2, "contacts", f"{detail}, overlap moment {row['overlap_moment']:g}")
    return df


def timeseries(moments, initial, setup, collisions=None, law=None, epsilon=None):
    """Per-run table: t, t_over_tauc0, T_over_T0, a2, a3, contact_fraction, contact_energy_fraction
    (elastic energy in contacts / kinetic energy), T_total_over_T0 (T of the kinetic plus elastic
    energy), shear_signal, density_signal (homogeneity.signals), flow and flow_transverse (the share
    of the kinetic energy in collective motion beyond equipartition, fourier_shells, summed over the
    shells), and from the run's ``collisions`` (collisions.csv) the per-sample sums
    (collisions.SUM_COLUMNS) and the comparison with molecular chaos under the restitution ``law``
    (collision_statistics.DIAGNOSTIC_COLUMNS); without ``collisions`` those columns are NaN.
    ``epsilon``: the control's realised restitution.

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
    flow = excess_fraction({c: df[c].to_numpy() for c in shell_columns()}, values[:, 3], N, dim)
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
        }
    )
    if collisions is None:
        nan = np.full(len(ts), np.nan)
        return ts.assign(**{c: nan for c in (*COLLISION_SUMS, *DIAGNOSTIC_COLUMNS)})
    ts = pd.concat([ts, sample_sums(collisions, setup, epsilon)], axis=1)
    diagnostics = run_diagnostics(ts, N, dim, law, setup.delta)
    return pd.concat([ts, diagnostics], axis=1)


_SIGNALS = ("shear_signal", "density_signal")
_CONTACT_COLUMNS = ("contact_fraction", "contact_energy_fraction", "T_total_over_T0")
_FLOW_COLUMNS = ("flow", "flow_transverse")
#: The columns of timeseries.csv (collision sums and diagnostics: collisions.py, collision_statistics.py).
TIMESERIES_COLUMNS = (
    "t",
    "t_over_tauc0",
    "T_over_T0",
    "a2",
    "a3",
    *_CONTACT_COLUMNS,
    *_SIGNALS,
    *_FLOW_COLUMNS,
    *COLLISION_SUMS,
    *DIAGNOSTIC_COLUMNS,
)
_QUANTITIES = ("T_over_T0", "a2", "a3", *_CONTACT_COLUMNS, *_FLOW_COLUMNS, *DIAGNOSTIC_COLUMNS)
#: Ratios to molecular chaos are undefined for a sample without collisions (the first row, t = 0, has none).
_UNDEFINED_WITHOUT_COLLISIONS = RATIO_COLUMNS
_ENSEMBLE_COLUMNS = (
    "t",
    "t_over_tauc0",
    *(c for q in _QUANTITIES for c in (q, err(q))),
    *(f"{q}_max" for q in _SIGNALS),
    "n_seeds",
)


def _read_table(path, columns, rows, allow_nan=()):
    """A CSV the pipeline wrote: the columns, ``rows`` rows, finite values, times from 0 increasing."""
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as err:
        raise MomentError(f"{path}: unreadable ({err}) (check: CSV)") from None
    if list(df.columns) != list(columns):
        raise MomentError(f"{path}, line 1: columns: expected {','.join(columns)}, got {','.join(df.columns)}")
    if len(df) != rows:
        raise MomentError(f"{path}, line {len(df) + 1}: number of samples: {len(df)} rows, expected {rows}")
    for col in columns:
        values = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(values) if col not in allow_nan else np.isinf(values)
        if bad.any():
            raise MomentError(
                f"{path}, line {int(np.argmax(bad)) + 2}: finite values: column {col} is "
                f"{df[col].iloc[int(np.argmax(bad))]!r}"
            )
        df[col] = values
    s = df["t_over_tauc0"].to_numpy()
    if s[0] != 0 or np.any(np.diff(s) <= 0):
        i = 0 if s[0] != 0 else int(np.argmax(np.diff(s) <= 0)) + 1
        raise MomentError(f"{path}, line {i + 2}: time axis: t_over_tauc0 must start at 0 and increase")
    return df


def read_timeseries(path, setup):
    """timeseries.csv of one run, verified (columns, steps/sample_every + 1 rows, finite, time axis)."""
    return _read_table(
        path, TIMESERIES_COLUMNS, setup.steps // setup.sample_every + 1, allow_nan=_UNDEFINED_WITHOUT_COLLISIONS
    )


def read_ensemble(path, setup, n_seeds):
    """ensemble.csv of one case, verified like :func:`read_timeseries`, with ``n_seeds`` seeds."""
    df = _read_table(
        path,
        _ENSEMBLE_COLUMNS,
        setup.steps // setup.sample_every + 1,
        allow_nan=[
            *(err(q) for q in _QUANTITIES if n_seeds == 1 or q in _UNDEFINED_WITHOUT_COLLISIONS),
            *_UNDEFINED_WITHOUT_COLLISIONS,
        ],
    )
    if not (df["n_seeds"] == n_seeds).all():
        raise MomentError(f"{path}, line 2: seeds: n_seeds {df['n_seeds'].iloc[0]:g}, expected {n_seeds}")
    return df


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
    for col in _QUANTITIES:
        stack = np.stack([r[col].to_numpy() for r in runs])
        out[col] = stack.mean(axis=0)
        out[err(col)] = (
            stack.std(axis=0, ddof=1) / math.sqrt(len(runs)) if len(runs) > 1 else np.full(len(grid), np.nan)
        )
    for col in _SIGNALS:
        out[f"{col}_max"] = np.max([r[col].to_numpy() for r in runs], axis=0)
    out["n_seeds"] = len(runs)
    return pd.DataFrame(out)
