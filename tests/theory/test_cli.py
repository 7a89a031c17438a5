"""python -m theory: table, hcs, derive."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from theory.cli import main
from theory.coefficients import TABLE_KEYS, table

REQUIRED = {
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
}


@pytest.mark.parametrize("dim", [2, 3])
def test_table_json_as_subprocess(dim):
    out = subprocess.run(
        [sys.executable, "-m", "theory", "table", "--dim", str(dim), "--json"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    values = json.loads(out)
    assert REQUIRED <= set(values)
    assert values == pytest.approx(table(dim))


def test_table_text_shows_printed_decimals_and_errata(capsys):
    assert main(["table", "--dim", "2"]) == 0
    out = capsys.readouterr().out
    assert "5.246" in out and "NO (see ERRATA.md)" in out  # omega2 (2D), erratum E3
    assert "0.308; 0.309" in out


def test_hcs_csv(tmp_path):
    path = tmp_path / "hcs.csv"
    assert main(["hcs", "--delta", "0.1", "--t-max", "100", "--points", "11", "--csv", str(path)]) == 0
    df = pd.read_csv(path)
    assert list(df.columns) == [
        "t_over_tauc0",
        "T_over_T0_numerical",
        "a2_numerical",
        "T_over_T0_adiabatic",
        "a2_adiabatic",
        "T_over_T0_linear",
        "a2_linear",
        "T_over_T0_sonine_exact",
        "a2_sonine_exact",
        "T_over_T0_sonine_series",
        "a2_sonine_series",
        "T_over_T0_sonine3_exact",
        "a2_sonine3_exact",
        "a3_sonine3_exact",
    ]
    assert df["t_over_tauc0"].iloc[-1] == 100 and len(df) == 11
    assert df["T_over_T0_numerical"].iloc[0] == 1.0


def test_hcs_at_delta_zero_skips_the_linear_theory_and_says_why(tmp_path, capsys):
    # the linear theory needs delta > 0; the other variants are elastic there (one rule, theory.hcs)
    path = tmp_path / "elastic.csv"
    assert main(["hcs", "--delta", "0", "--t-max", "2", "--points", "3", "--csv", str(path)]) == 0
    assert "no 'linear' column (delta = 0" in capsys.readouterr().err
    df = pd.read_csv(path)
    assert "T_over_T0_linear" not in df and np.allclose(df["T_over_T0_sonine_exact"], 1.0, atol=1e-10)


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "args, message",
    [
        (["--delta", "-1"], "argument --delta: -1 is not a finite number in [0, 0.6]"),
        (["--delta", "5"], "argument --delta: 5 is not a finite number in [0, 0.6]"),  # once: delta_prime's
        (["--t-max", "1e308"], "argument --t-max: 1e308 is not a finite number in (0, 1e+06]"),
        (["--t-max", "nan"], "argument --t-max: nan is not a finite number"),  # once: a 600-character array
        (["--points", "1"], "argument --points: 1 is not a finite number in [2, 1e+06]"),
        (["--a2-0", "x"], "argument --a2-0: 'x' is not a number"),
    ],
)
def test_hcs_bad_input_is_refused_naming_the_argument(args, message, capsys):
    given = {"--delta": "0.1", "--t-max": "10", **dict(zip(args[::2], args[1::2], strict=True))}
    assert main(["hcs", *(x for item in given.items() for x in item)]) == 2
    assert message in capsys.readouterr().err


@pytest.mark.fault("theory input")
def test_csv_to_a_folder_a_missing_folder_or_a_full_disk_is_refused(tmp_path, capsys):
    run = ["hcs", "--delta", "0.1", "--t-max", "2", "--points", "3", "--csv"]
    assert main([*run, str(tmp_path)]) == 2 and "is a folder" in capsys.readouterr().err
    assert main([*run, str(tmp_path / "no" / "x.csv")]) == 2 and "does not exist" in capsys.readouterr().err
    assert main([*run, "/dev/full"]) == 2 and "No space left on device" in capsys.readouterr().err
    assert Path("/dev/full").is_char_device()  # written directly, never replaced or removed
    assert list(tmp_path.iterdir()) == []  # no partial or temporary file


def test_derive_json(capsys):
    pytest.importorskip("sympy")
    assert main(["derive", "--dim", "3", "--json"]) == 0
    values = json.loads(capsys.readouterr().out)
    assert set(TABLE_KEYS) | {"A", "B", "w", "u", "exact"} <= set(values)
    assert values["mu2"] == pytest.approx(table(3)["mu2"], rel=1e-10)
    assert values["exact"]["a21"] == "-3*sqrt(2)*omega0/(40*sqrt(pi))"


def test_derive_table_flags_errata(capsys):
    pytest.importorskip("sympy")
    assert main(["derive", "--dim", "3"]) == 0
    out = capsys.readouterr().out
    flagged = {line.split()[0] for line in out.splitlines() if "NO (see" in line}
    assert flagged == {"omega0", "mu2"}  # errata E1 and E2


def test_dsmc_csv(tmp_path, capsys):
    path = tmp_path / "dsmc.csv"
    args = ["dsmc", "--delta", "0.3", "--t-max", "2", "--particles", "2000", "--seeds", "2", "--csv", str(path)]
    assert main(args) == 0
    df = pd.read_csv(path)
    assert list(df.columns) == ["t_over_tauc0", "T_over_T0", "T_over_T0_err", "a2", "a2_err", "a3", "a3_err"]
    assert df["T_over_T0"].iloc[0] == pytest.approx(1.0, rel=1e-12) and df["T_over_T0"].iloc[-1] < 0.8
    assert "collisions" in capsys.readouterr().err


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "args, message",
    [
        (["--law", "constant"], "the constant law needs epsilon"),
        (["--law", "exact", "--epsilon", "0.9"], "--epsilon is for --law constant only"),
        (["--law", "constant", "--epsilon", "1.2"], "argument --epsilon: 1.2 is not a finite number in (0, 1]"),
        (["--particles", "1"], "argument --particles: 1 is not a finite number in [2, 1e+08]"),
        (["--seeds", "0"], "argument --seeds: 0 is not a finite number in [1, 10000]"),
        (["--delta", "-0.1"], "argument --delta: -0.1 is not a finite number"),
        ([], "--law exact needs --delta"),  # once: an elastic gas, silently
        (["--law", "constant", "--epsilon", "0.9", "--delta", "0.1"], "--delta is for --law exact and series"),
    ],
)
def test_dsmc_bad_arguments(args, message, capsys):
    assert (
        main(
            ["dsmc", "--t-max", "1", "--particles", "100", *args]
            if "--particles" not in args
            else ["dsmc", "--t-max", "1", *args]
        )
        == 2
    )
    assert message in capsys.readouterr().err
