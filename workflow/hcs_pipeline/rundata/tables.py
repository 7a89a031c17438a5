"""The tables a rule made, written stamped and read back verified: a run's or a case's (timeseries.csv,
ensemble.csv, the DSMC references) against its stamp's origin and its content (columns, rows, finite
values, the time axis); a study's (comparison.csv, beyond.csv, ...) against the files it was made from
(:func:`write_table`, :func:`read_table`)."""

import numpy as np
import pandas as pd

from theory.fourier_shells import SHELLS, modes

from ..config.settings import case_settings, case_setup
from .columns import CONTACT_VALUE_COLUMNS, DIAGNOSTIC_COLUMNS, RATIO_COLUMNS, err
from .moments import MomentError
from .provenance import ProvenanceError, origin, stamp_made, verify, verify_made
from .rebuilt_collisions import SUM_COLUMNS as COLLISION_SUMS


def case_origin(config, case, seed=None):
    """The origin (``provenance.origin``) of the case's files, or of one of its runs."""
    return origin(case_settings(config, case), seed)


def case_timeseries(path, config, case, seed):
    """timeseries.csv of one run of ``case``, its stamp checked and its content verified; and its SHA-256."""
    digest = verify(path, case_origin(config, case, seed))
    return read_timeseries(path, case_setup(config, case)), digest


def case_runs(paths, config, case):
    """The timeseries of every seed of ``case`` (``paths``: {seed: path}) with their SHA-256s, as
    :func:`case_timeseries`; every seed is checked before one refused run fails them all, so that one run of
    the workflow sets aside every damaged seed."""
    runs, refused = {}, []
    for seed, path in paths.items():
        try:
            runs[seed] = case_timeseries(path, config, case, seed)
        except ProvenanceError as err:
            refused.append(str(err))
    if refused:
        raise ProvenanceError("\n".join(refused))
    return runs


def case_ensemble(path, config, case):
    """ensemble.csv of ``case`` (a config entry or a case_settings dict), its stamp checked
    (``provenance.verify``) and its content verified (``run_data.read_ensemble``)."""
    verify(path, case_origin(config, case))
    return read_ensemble(path, case_setup(config, case), len(case["seeds"]))


SIGNALS = ("shear_signal", "density_signal")

_CONTACT_COLUMNS = ("contact_fraction", "contact_energy_fraction", "T_total_over_T0")

#: Each Fourier shell's excess over equipartition per velocity component (theory.fourier_shells.component_excess):
#: the same for any N, so the DEM, the box DSMC and linear hydrodynamics compare directly.
EXCESS_COLUMNS = tuple(f"x{s}_{part}" for s in SHELLS for part in ("transverse", "longitudinal"))
_FLOW_COLUMNS = ("flow", "flow_transverse", *EXCESS_COLUMNS)


def without_modes(dim):
    """The excess columns of the shells that have no modes in ``dim`` dimensions (NaN: |n|^2 = 3 in 2D)."""
    return tuple(
        c for s, vectors in modes(dim).items() if not vectors for c in EXCESS_COLUMNS if c.startswith(f"x{s}_")
    )


#: The columns of timeseries.csv (collision sums and diagnostics: collisions.py, collision_statistics.py).
TIMESERIES_COLUMNS = (
    "t",
    "t_over_tauc0",
    "T_over_T0",
    "a2",
    "a3",
    *_CONTACT_COLUMNS,
    *SIGNALS,
    *_FLOW_COLUMNS,
    *COLLISION_SUMS,
    *DIAGNOSTIC_COLUMNS,
    *CONTACT_VALUE_COLUMNS,
)

QUANTITIES = ("T_over_T0", "a2", "a3", *_CONTACT_COLUMNS, *_FLOW_COLUMNS, *DIAGNOSTIC_COLUMNS, *CONTACT_VALUE_COLUMNS)

#: Undefined at t = 0 (the first row): the ratios to molecular chaos (no collisions yet) and the contact
#: values (the snapshots are of the samples' ends).
_UNDEFINED_AT_START = (*RATIO_COLUMNS, *CONTACT_VALUE_COLUMNS)

_ENSEMBLE_COLUMNS = (
    "t",
    "t_over_tauc0",
    *(c for q in QUANTITIES for c in (q, err(q))),
    *(f"{q}_max" for q in SIGNALS),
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
        path,
        TIMESERIES_COLUMNS,
        setup.steps // setup.sample_every + 1,
        allow_nan=(*_UNDEFINED_AT_START, *without_modes(setup.dimension)),
    )


def read_ensemble(path, setup, n_seeds):
    """ensemble.csv of one case, verified like :func:`read_timeseries`, with ``n_seeds`` seeds."""
    df = _read_table(
        path,
        _ENSEMBLE_COLUMNS,
        setup.steps // setup.sample_every + 1,
        allow_nan=[
            *(err(q) for q in QUANTITIES if n_seeds == 1 or q in _UNDEFINED_AT_START),
            *_UNDEFINED_AT_START,
            *(c for q in without_modes(setup.dimension) for c in (q, err(q))),
        ],
    )
    if not (df["n_seeds"] == n_seeds).all():
        raise MomentError(f"{path}, line 2: seeds: n_seeds {df['n_seeds'].iloc[0]:g}, expected {n_seeds}")
    return df


def at(table, column, times):
    """``table``'s ``column`` interpolated linearly onto ``times`` on its t_over_tauc0 axis."""
    return np.interp(times, table["t_over_tauc0"].to_numpy(), table[column].to_numpy())


def case_table(path, settings):
    """A table of ``settings``'s case that its rule stamped with the case's origin (the DSMC references
    dsmc_<law>.csv and dsmc_size.csv, box_dsmc.csv, isolated_collisions.csv), its stamp checked: an edited value
    or a table copied from another case is refused with the file named."""
    verify(path, case_origin(settings, settings["case"]))
    return pd.read_csv(path)


def write_table(frame, path, sources):
    """Write ``frame`` to ``path`` (CSV) and stamp it with the files it was made from (a rule's input)."""
    frame.to_csv(path, index=False)
    stamp_made(path, sources)


def read_table(path, **read_csv):
    """A table :func:`write_table` wrote, after checking it against its stamp (``provenance.verify_made``)."""
    verify_made(path)
    return pd.read_csv(path, **read_csv)
