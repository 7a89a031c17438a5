"""Argument checks shared by the theory modules.

Every public function validates its physical inputs here, so that a bad value
fails with a ``ValueError`` that names the argument and the value instead of
producing NaN further down.
"""

import numpy as np


def _as_array(name, value):
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


def _scalar_or_array(arr):
    return float(arr) if arr.ndim == 0 else arr


def finite(name, value):
    """Return ``value`` as float (or float array) after checking it is finite."""
    return _scalar_or_array(_as_array(name, value))


def positive(name, value):
    """Return ``value`` after checking every element is finite and > 0."""
    arr = _as_array(name, value)
    if np.any(arr <= 0):
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return _scalar_or_array(arr)


def non_negative(name, value):
    """Return ``value`` after checking every element is finite and >= 0."""
    arr = _as_array(name, value)
    if np.any(arr < 0):
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return _scalar_or_array(arr)


def open_interval(name, value, low, high):
    """Return ``value`` after checking ``low < value < high`` elementwise."""
    arr = _as_array(name, value)
    if np.any(arr <= low) or np.any(arr >= high):
        raise ValueError(f"{name} must lie in ({low}, {high}), got {value!r}")
    return _scalar_or_array(arr)


def dimension(dim):
    """Return ``dim`` after checking it is 2 or 3."""
    if isinstance(dim, bool) or dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, got {dim!r}")
    return int(dim)
