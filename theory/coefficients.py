r"""Numerical constants and Table I coefficients of the paper, from their closed forms.

Every number here is computed from special functions; none is typed in as a
decimal.  Where a printed closed form is wrong (see ``theory/ERRATA.md``) the
corrected one is used and the docstring says so.  ``theory.derivation``
re-derives each coefficient from its defining integrals; the test-suite checks
both routes against each other and against the printed decimals.

References
----------
N. V. Brilliantov and T. Pöschel, "Hydrodynamics and transport coefficients
for granular gases" (the paper); equation labels refer to its LaTeX source.
"""

from math import gamma, pi, sqrt

from ._checks import dimension

__all__ = [
    "C1",
    "OMEGA0",
    "OMEGA1",
    "OMEGA2",
    "OMEGA2_2D",
    "Q0",
    "A21",
    "A22",
    "A21_2D",
    "A22_2D",
    "Q0_2D",
    "table",
    "TABLE_KEYS",
    "label",
]

_S = sqrt(2 * pi)

#: :math:`C_1 = \frac{\sqrt\pi}{2^{1/5}5^{2/5}}\frac{\Gamma(3/5)}{\Gamma(21/10)}`, Eq. ``eq:coeffepsC1``.
C1 = sqrt(pi) / (2**0.2 * 5**0.4) * gamma(3 / 5) / gamma(21 / 10)

#: :math:`\omega_0 = 2\sqrt{2\pi}\,2^{1/10}\Gamma(21/10)\,C_1`, Eq. ``eq:omegadef``.
#: The printed closed form lacks the factor :math:`C_1`; its printed decimal
#: 6.485 includes it (erratum E1).
OMEGA0 = 2 * _S * 2**0.1 * gamma(21 / 10) * C1

#: :math:`\omega_1 = \sqrt{2\pi}\,2^{1/5}\Gamma(16/5)\,C_1^2`, Eq. ``eq:omegadef``.
OMEGA1 = _S * 2**0.2 * gamma(16 / 5) * C1**2

#: :math:`\omega_2 = \omega_1 + \frac{9}{500}\omega_0^2\sqrt{2/\pi}`, text after Eq. ``zetavisco`` (3D).
OMEGA2 = OMEGA1 + 9 / 500 * OMEGA0**2 * sqrt(2 / pi)

#: :math:`\tilde\omega_2 = \frac12\omega_1 + \frac{9\sqrt{2\pi}}{500\pi}\omega_0^2`, Eq. ``eq:zeta0_2D_visco`` (2D).
OMEGA2_2D = OMEGA1 / 2 + 9 * _S / (500 * pi) * OMEGA0**2

#: :math:`q_0 = 2^{1/5}\Gamma(21/10)C_1/8`, text after Eq. ``tau0``.
Q0 = 2**0.2 * gamma(21 / 10) * C1 / 8

#: 2D analogue of :math:`q_0`: :math:`\tau_c(0)/\tau_0 = \frac{16}{5}q_0\delta` with the 2D
#: collision time; :math:`q_0^{2D} = \frac32 q_0`.  Not in the paper (its linear
#: theory is 3D); derived by ``theory.derivation`` from the 2D cooling equation.
Q0_2D = 1.5 * Q0

#: :math:`a_{21} = -\frac{3\omega_0}{20\sqrt{2\pi}}`, Eq. ``a2adiab`` (3D).
A21 = -3 * OMEGA0 / (20 * _S)

#: :math:`a_{22} = \frac{12063}{640000}\frac{\omega_0^2}{\pi} + \frac{27}{40}\frac{\omega_1}{\sqrt{2\pi}}`,
#: Eq. ``a2adiab`` (3D).
A22 = 12063 / 640000 * OMEGA0**2 / pi + 27 / 40 * OMEGA1 / _S

#: 2D adiabatic Sonine coefficient, first order, :math:`-\frac{3\omega_0}{10\sqrt{2\pi}}`.
#: Not printed in the paper; derived by ``theory.derivation`` from
#: :math:`(d+2)\mu_2(1+a_2)-\mu_4=0` (Eq. ``eq:eqa2adiab`` in d = 2).
A21_2D = -3 * OMEGA0 / (10 * _S)

#: 2D adiabatic Sonine coefficient, second order (derived as ``A21_2D``):
#: :math:`\frac{20463}{160000}\frac{\omega_0^2}{\pi} + \frac{27}{20}\frac{\omega_1}{\sqrt{2\pi}}`.
A22_2D = 20463 / 160000 * OMEGA0**2 / pi + 27 / 20 * OMEGA1 / _S

_TABLE = {
    3: {
        # Eq. eta1eta2
        "eta1": 359 / 3840 * _S / pi * OMEGA0,
        "eta2": 41881 / 2304000 * OMEGA0**2 / pi - 567 / 28160 * OMEGA1 * _S / pi,
        # Eq. kappa12visco
        "kappa1": 487 / 6400 * _S * OMEGA0 / pi,
        "kappa2": (2872113 / 51200000 * OMEGA0**2 + 78939 / 140800 * _S * OMEGA1) / pi,
        # Eq. eq:mu_12, with the sign of the omega1 term corrected (erratum E2)
        "mu1": 19 / 80 * OMEGA0 * _S / pi,
        "mu2": (58813 / 640000 * OMEGA0**2 + 1 / 40 * _S * OMEGA1) / pi,
        # Eq. eq:zetax with zeta^(0) of Eq. zetavisco and eta0 of Eq. etaelastic:
        # zeta1 = (5/24) sqrt(2/pi) omega0, zeta2 = -(5/24) sqrt(2/pi) omega2
        "zeta1": 5 / 24 * sqrt(2 / pi) * OMEGA0,
        "zeta2": -5 / 24 * sqrt(2 / pi) * OMEGA2,
    },
    2: {
        # Eq. eq:eta012_2D_visco
        "eta1": 29 / 640 * _S / pi * OMEGA0,
        "eta2": 111 / 160000 * OMEGA0**2 / pi + 569 / 14080 * OMEGA1 * _S / pi,
        # Eq. eq:kappa012_2D_visco
        "kappa1": -433 / 3200 * _S * OMEGA0 / pi,
        "kappa2": (1749573 / 12800000 * OMEGA0**2 + 95619 / 70400 * _S * OMEGA1) / pi,
        # Eq. eq:MU12_2D_visco
        "mu1": 7 / 20 * OMEGA0 * _S / pi,
        "mu2": (-7411 / 80000 * OMEGA0**2 + 7 / 40 * _S * OMEGA1) / pi,
        # Eq. eq:zetax with Eq. eq:zeta0_2D_visco and the 2D eta0:
        # zeta1 = omega0 / (2 sqrt(2 pi)), zeta2 = -omega2_2D / sqrt(2 pi)
        "zeta1": OMEGA0 / (2 * _S),
        "zeta2": -OMEGA2_2D / _S,
    },
}

TABLE_KEYS = (
    "C1",
    "omega0",
    "omega1",
    "omega2",
    "q0",
    "a21",
    "a22",
    "eta1",
    "eta2",
    "kappa1",
    "kappa2",
    "mu1",
    "mu2",
    "zeta1",
    "zeta2",
)


def table(dim=3):
    r"""Return the paper's coefficients for dimension ``dim`` as a dict.

    Keys are :data:`TABLE_KEYS`: :math:`C_1, \omega_0, \omega_1, \omega_2, q_0,
    a_{21}, a_{22}` and the Table I coefficients :math:`\tilde\eta_{1,2},
    \tilde\kappa_{1,2}, \tilde\mu_{1,2}, \tilde\zeta_{1,2}` (Eqs.
    ``etexpvisco1``-``eq:zetax``).  For ``dim=2``, ``omega2`` is the 2D
    :math:`\tilde\omega_2` of Eq. ``eq:zeta0_2D_visco``, and ``q0``, ``a21``,
    ``a22`` are the 2D analogues (not printed in the paper).

    Parameters
    ----------
    dim : int
        2 or 3.

    Returns
    -------
    dict
        Coefficient name -> float (dimensionless).

    Examples
    --------
    >>> round(table(3)["eta1"], 4)
    0.4838
    """
    dim = dimension(dim)
    common = {"C1": C1, "omega0": OMEGA0, "omega1": OMEGA1}
    if dim == 3:
        common.update(omega2=OMEGA2, q0=Q0, a21=A21, a22=A22)
    else:
        common.update(omega2=OMEGA2_2D, q0=Q0_2D, a21=A21_2D, a22=A22_2D)
    common.update(_TABLE[dim])
    return {key: common[key] for key in TABLE_KEYS}


#: The 2D entries of :func:`table` that are this package's analogues, not numbers of the paper.
_NOT_IN_PAPER_2D = {"q0": "2D analogue, 3/2 of the paper's q0", "a21": "2D, derived", "a22": "2D, derived"}


def label(key, dim=3):
    """Name of a :func:`table` entry for display, saying when a 2D value is not the paper's.

    Examples
    --------
    >>> label("q0", 2)
    "q0 (2D analogue, 3/2 of the paper's q0)"
    """
    note = _NOT_IN_PAPER_2D.get(key) if dimension(dim) == 2 else None
    return f"{key} ({note})" if note else key
