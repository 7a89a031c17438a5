"""The small statistics the package and the workflow share: the standard error of a mean over
independent samples, and a weighted least-squares fit with its covariance."""

import numpy as np

__all__ = ["standard_error", "weighted_least_squares"]


def standard_error(values, axis=0):
    """Standard error of the mean of ``values`` along ``axis`` (the samples: seeds), NaN for one sample.

    Examples
    --------
    >>> round(float(standard_error([1.0, 2.0, 3.0])), 12)
    0.57735026919
    """
    values = np.asarray(values, dtype=float)
    n = values.shape[axis]
    if n < 2:
        return np.full(np.delete(values.shape, axis), np.nan)[()]
    return values.std(axis=axis, ddof=1) / np.sqrt(n)


def weighted_least_squares(design, y, err):
    """Fit ``y`` ~ ``design`` @ coef with standard errors ``err``: (coef, covariance, chi^2 per degree of
    freedom, NaN without a degree of freedom).  The covariance is the fit's from the given errors.

    Examples
    --------
    >>> coef, cov, chi2 = weighted_least_squares(np.array([[1, 0], [1, 1], [1, 2.0]]), [1.0, 3.0, 5.0], [0.1] * 3)
    >>> [round(float(c), 12) for c in coef], round(chi2, 12)
    ([1.0, 2.0], 0.0)
    """
    design, y, err = np.asarray(design, float), np.asarray(y, float), np.asarray(err, float)
    if y.size < design.shape[1] or np.any(~(err > 0)) or not np.all(np.isfinite(err)):
        raise ValueError(f"{y.size} points with errors {err.tolist()} cannot fit {design.shape[1]} parameters")
    scaled = design / err[:, None]
    coef, *_ = np.linalg.lstsq(scaled, y / err, rcond=None)
    cov = np.linalg.inv(scaled.T @ scaled)
    dof = y.size - design.shape[1]
    chi2 = float(np.sum(((y - design @ coef) / err) ** 2) / dof) if dof else float("nan")
    return coef, cov, chi2
