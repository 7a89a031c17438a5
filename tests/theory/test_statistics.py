"""theory.statistics: the standard error and the weighted least-squares fit the package and the workflow share."""

import numpy as np
import pytest

from theory.statistics import standard_error, weighted_least_squares


def test_the_weighted_fit_gives_the_textbook_line_and_covariance():
    # a line through three points with unequal errors: the normal equations by hand
    x, y, e = np.array([0.0, 1.0, 2.0]), np.array([1.1, 2.9, 5.2]), np.array([0.1, 0.2, 0.4])
    design = np.stack([np.ones(3), x], axis=1)
    w = 1 / e**2
    cov = np.linalg.inv(design.T @ (w[:, None] * design))
    coef, fitted_cov, chi2 = weighted_least_squares(design, y, e)
    assert coef == pytest.approx(cov @ design.T @ (w * y), rel=1e-12)
    assert fitted_cov == pytest.approx(cov, rel=1e-12)
    assert chi2 == pytest.approx(np.sum(((y - design @ coef) / e) ** 2), rel=1e-12)  # one degree of freedom


@pytest.mark.parametrize("err", [[0.1, 0.0, 0.1], [0.1, np.nan, 0.1], [0.1, -1.0, 0.1]])
def test_the_weighted_fit_refuses_errors_that_are_not_positive(err):
    with pytest.raises(ValueError, match="cannot fit"):
        weighted_least_squares(np.stack([np.ones(3), np.arange(3.0)], axis=1), [1.0, 2.0, 3.0], err)


def test_the_standard_error_is_over_the_samples_axis_and_undefined_for_one():
    values = np.array([[1.0, 2.0], [3.0, 6.0]])
    assert standard_error(values, axis=0) == pytest.approx([1.0, 2.0])
    assert np.isnan(standard_error(values[:1], axis=0)).all() and standard_error(values[:1], axis=0).shape == (2,)
