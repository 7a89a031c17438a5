"""The paper's printed decimals against the package's closed forms, errata included."""

import pytest

from theory.coefficients import TABLE_KEYS, table
from theory.printed import PRINTED, PRINTED_CLOSED_FORM, agrees

# (dim, key) whose printed decimal is wrong (theory/ERRATA.md)
WRONG_DECIMALS = {(2, "omega2"): "E3"}


@pytest.mark.parametrize("dim, key, printed, where", PRINTED, ids=lambda v: str(v))
def test_printed_decimal(dim, key, printed, where):
    value = table(dim)[key]
    if (dim, key) in WRONG_DECIMALS:
        assert not agrees(value, printed)
    else:
        assert agrees(value, printed), f"{key} (d={dim}) = {value} vs printed {printed} ({where})"


def test_erratum_E1_omega0_closed_form_lacks_C1():
    printed_form = PRINTED_CLOSED_FORM[(3, "omega0")]
    assert printed_form == pytest.approx(5.622847, abs=1e-6)  # as printed: 2 sqrt(2pi) 2^(1/10) Gamma(21/10)
    assert not agrees(printed_form, "6.485")  # disagrees with its own decimal
    assert table(3)["omega0"] == pytest.approx(printed_form * table(3)["C1"], rel=1e-14)
    assert agrees(table(3)["omega0"], "6.485")


def test_erratum_E2_mu2_closed_form_sign():
    printed_form = PRINTED_CLOSED_FORM[(3, "mu2")]
    assert printed_form == pytest.approx(1.045193, abs=1e-6)  # the printed closed form, evaluated
    assert not agrees(printed_form, "1.415")
    assert table(3)["mu2"] == pytest.approx(1.415643, abs=1e-6)  # Table I prints 1.415


def test_erratum_E3_omega2_2d_decimal():
    assert table(2)["omega2"] == pytest.approx(5.247015, abs=1e-6)  # Eq. eq:zeta0_2D_visco prints 5.246
    assert agrees(table(2)["zeta2"], "-2.093")  # Table I zeta2 (2D) is consistent with 5.247


def test_agrees_reads_rounding_and_truncation():
    assert agrees(0.48379, "0.483") and agrees(0.48379, "0.484")
    assert not agrees(0.48379, "0.482")
    assert agrees(-1.64396, "-1.644") and not agrees(-1.64396, "-1.645")


@pytest.mark.parametrize("dim", [2, 3])
def test_table_has_all_keys(dim):
    assert tuple(table(dim)) == TABLE_KEYS


@pytest.mark.fault("theory input")
def test_table_bad_dim():
    with pytest.raises(ValueError, match="dim must be 2 or 3, got 4"):
        table(4)
