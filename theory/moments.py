r"""Collision moments :math:`\mu_2`, :math:`\mu_4` of the homogeneous cooling state.

:math:`\mu_p = \sum_{k,n=0}^{2} \mathcal{A}_{kn}\,\delta'^k a_2^n` (Eq. ``mu2A``)
with the matrices of Eq. ``eq:A`` in 3D.  The 2D matrices are not printed in
the paper; they come from ``theory.derivation`` (the same code reproduces the
3D matrices of Eq. ``eq:A`` exactly).
"""

from math import pi, sqrt

import numpy as np

from ._checks import dimension, finite, non_negative
from .coefficients import OMEGA0 as W0
from .coefficients import OMEGA1 as W1

__all__ = ["moment_matrices", "mu2", "mu4", "mu2_expansion_ratio"]

_S = sqrt(2 * pi)

_MATRICES = {
    3: (  # Eq. eq:A
        np.array([[0.0, 0.0, 0.0], [W0, 6 / 25 * W0, 21 / 2500 * W0], [-W1, -119 / 400 * W1, -4641 / 640000 * W1]]),
        np.array(
            [
                [0.0, 4 * _S, _S / 8],
                [28 / 5 * W0, 903 / 125 * W0, -567 / 12500 * W0],
                [-77 / 10 * W1, -476973 / 44000 * W1, 4459833 / 70400000 * W1],
            ]
        ),
    ),
    2: (  # theory.derivation.derive(2)
        np.array(
            [[0.0, 0.0, 0.0], [W0 / 2, 3 / 25 * W0, 21 / 5000 * W0], [-W1 / 2, -119 / 800 * W1, -4641 / 1280000 * W1]]
        ),
        np.array(
            [
                [0.0, _S, _S / 32],
                [23 / 10 * W0, 1671 / 500 * W0, -369 / 50000 * W0],
                [-67 / 20 * W1, -438483 / 88000 * W1, 2895543 / 140800000 * W1],
            ]
        ),
    ),
}


def moment_matrices(dim=3):
    r"""Return copies of the matrices :math:`(\hat{\mathcal A}, \hat{\mathcal B})` of Eq. ``eq:A``.

    Rows are the order in :math:`\delta'`, columns the order in :math:`a_2`.

    Parameters
    ----------
    dim : int
        2 or 3.

    Examples
    --------
    >>> A, B = moment_matrices(3)
    >>> round(float(A[1, 0]), 3)  # omega0
    6.486
    """
    A, B = _MATRICES[dimension(dim)]
    return A.copy(), B.copy()


def _series(matrix, delta_prime, a2):
    dp = non_negative("delta_prime", delta_prime)
    a2 = finite("a2", a2)
    dp_pow = np.stack([np.ones_like(np.asarray(dp, dtype=float)), dp, np.square(dp)])
    a2_pow = np.stack([np.ones_like(np.asarray(a2, dtype=float)), a2, np.square(a2)])
    return np.einsum("kn,k...,n...->...", matrix, dp_pow, a2_pow)


def mu2(delta_prime, a2, dim=3):
    r"""Second collision moment :math:`\mu_2(\delta', a_2)`, Eq. ``mu2A``.

    Parameters
    ----------
    delta_prime : float or array
        :math:`\delta'` (Eq. ``deltaprime``) [-].
    a2 : float or array
        Second Sonine coefficient [-].
    dim : int
        2 or 3.

    Examples
    --------
    >>> round(float(mu2(0.1, 0.0)), 4)
    0.5557
    """
    return _series(_MATRICES[dimension(dim)][0], delta_prime, a2)


def mu4(delta_prime, a2, dim=3):
    r"""Fourth collision moment :math:`\mu_4(\delta', a_2)`, Eq. ``mu2A``.

    Parameters
    ----------
    delta_prime : float or array
        :math:`\delta'` (Eq. ``deltaprime``) [-].
    a2 : float or array
        Second Sonine coefficient [-].
    dim : int
        2 or 3.

    Examples
    --------
    >>> round(float(mu4(0.0, 0.01)), 4)  # 4 sqrt(2 pi) a2 + sqrt(2 pi)/8 a2^2
    0.1003
    """
    return _series(_MATRICES[dimension(dim)][1], delta_prime, a2)


def mu2_expansion_ratio(delta_prime, dim=3):
    r"""Last kept term of :math:`\mu_2` relative to the first, :math:`|\mathcal A_{20}|\delta'/\mathcal A_{10}`.

    The paper truncates :math:`\mu_2` (Eq. ``mu2A``) after :math:`\delta'^2`; where this ratio is not
    small, the dropped orders matter (it is :math:`(\omega_1/\omega_0)\delta' = 1.43\,\delta'` in 3D).

    Parameters
    ----------
    delta_prime : float or array
        :math:`\delta'` [-], >= 0.
    dim : int

    Examples
    --------
    >>> round(float(mu2_expansion_ratio(0.2)), 3)
    0.286
    """
    A = _MATRICES[dimension(dim)][0]
    return abs(A[2, 0]) * non_negative("delta_prime", delta_prime) / A[1, 0]
