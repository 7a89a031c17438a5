"""The paper's printed decimals and the printed closed forms that differ from the correct ones.

Used to compare, never to compute: the package's values come from
``theory.coefficients`` (closed forms) and ``theory.derivation`` (integrals).
"""

from decimal import Decimal
from math import gamma, pi, sqrt

from .coefficients import OMEGA0, OMEGA1

__all__ = ["PRINTED", "PRINTED_CLOSED_FORM", "printed_values", "agrees", "compare_with_print"]

#: (dim, key, printed decimal as typeset, where).  Keys as in ``theory.coefficients.TABLE_KEYS``;
#: C1, omega0, omega1 and q0 are dimension-independent constants, listed under both dims.
PRINTED = [
    (d, key, text, where)
    for d in (2, 3)
    for key, text, where in (
        ("C1", "1.15344", "Eq. eq:coeffepsC1"),
        ("omega0", "6.485", "Eq. eq:omegadef"),
        ("omega1", "9.285", "Eq. eq:omegadef"),
        ("q0", "0.173", "text after Eq. tau0"),
    )
    if not (d == 2 and key == "q0")  # q0 belongs to the 3D linear theory
] + [
    (3, "a21", "-0.388", "Eq. a2adiab"),
    (3, "a22", "2.752", "Eq. a2adiab"),
    (3, "eta1", "0.483", "Eq. eta1eta2, Table I"),
    (3, "eta2", "0.094", "Eq. eta1eta2, Table I"),
    (3, "kappa1", "0.393", "Eq. kappa12visco, Table I"),
    (3, "kappa2", "4.904", "Eq. kappa12visco, Table I"),
    (3, "mu1", "1.229", "Eq. eq:mu_12, Table I"),
    (3, "mu2", "1.415", "Eq. eq:mu_12, Table I"),
    (3, "zeta1", "1.078", "Table I"),
    (3, "zeta2", "-1.644", "Table I"),
    (2, "eta1", "0.234", "Eq. eq:eta012_2D_visco, Table I"),
    (2, "eta2", "0.308", "Eq. eq:eta012_2D_visco"),
    (2, "eta2", "0.309", "Table I"),
    (2, "kappa1", "-0.700", "Eq. eq:kappa012_2D_visco, Table I"),
    (2, "kappa2", "11.89", "Eq. eq:kappa012_2D_visco"),
    (2, "kappa2", "11.893", "Table I"),
    (2, "mu1", "1.811", "Eq. eq:MU12_2D_visco, Table I"),
    (2, "mu2", "0.056", "Eq. eq:MU12_2D_visco, Table I"),
    (2, "zeta1", "1.294", "Table I"),
    (2, "zeta2", "-2.093", "Table I"),
    (2, "omega2", "5.246", "Eq. eq:zeta0_2D_visco"),
]

_S = sqrt(2 * pi)

#: Printed closed forms that are wrong, evaluated as printed: (dim, key) -> value.
#: Every other printed closed form equals the one in ``theory.coefficients``.
PRINTED_CLOSED_FORM = {
    # Eq. eq:omegadef without the factor C1 (erratum E1)
    (2, "omega0"): 2 * _S * 2**0.1 * gamma(21 / 10),
    (3, "omega0"): 2 * _S * 2**0.1 * gamma(21 / 10),
    # Eq. eq:mu_12 with "- 1/40 sqrt(2 pi) omega1" (erratum E2)
    (3, "mu2"): (58813 / 640000 * OMEGA0**2 - 1 / 40 * _S * OMEGA1) / pi,
}


def printed_values(dim, key):
    """The printed decimals (as strings) for ``key`` in dimension ``dim``, with where they are printed."""
    return [(text, where) for d, k, text, where in PRINTED if d == dim and k == key]


def agrees(value, printed):
    """True if ``value`` rounded or truncated to the printed digits gives the printed decimal.

    The paper mostly truncates (e.g. eta1 = 0.48379 is printed 0.483), so both readings count.
    """
    printed = Decimal(printed)
    quantum = Decimal(1).scaleb(printed.as_tuple().exponent)
    exact = Decimal(repr(float(value)))
    rounded = exact.quantize(quantum, rounding="ROUND_HALF_EVEN")
    truncated = exact.quantize(quantum, rounding="ROUND_DOWN")
    return printed in (rounded, truncated)


def compare_with_print(dim, key, value):
    """(the paper's decimals for ``key`` as text, whether ``value`` reproduces all of them or None if none)."""
    entries = printed_values(dim, key)
    text = "; ".join(p for p, _ in entries)
    return text, (all(agrees(value, p) for p, _ in entries) if entries else None)
