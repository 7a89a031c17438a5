"""Report helpers: errata and theory tables, run statistics, LIGGGHTS version."""

import json

import pytest

from hcs_pipeline.report.builder import engine_versions, errata_table, run_statistics, theory_table
from hcs_pipeline.rundata.provenance import RUN_FILES, seal_run


def test_errata_table_lists_every_erratum():
    df = errata_table()
    assert list(df.columns) == ["#", "where", "printed", "correct", "evidence"]
    assert df["#"].tolist() == [f"E{i}" for i in range(1, 16)]


def test_theory_table_flags_the_wrong_decimal():
    two_d = theory_table(2).set_index("quantity")
    assert two_d.loc["omega2", "agrees"] == "no: erratum" and two_d.loc["eta1", "agrees"] == "yes"
    assert (theory_table(3)["agrees"] != "no: erratum").all()


def test_run_statistics(tmp_path):
    stats, bench = tmp_path / "run.json", tmp_path / "b.tsv"
    for name in RUN_FILES:
        (tmp_path / name).write_text(name)
    record = {
        "case": "c",
        "seed": 1,
        "atoms": 100,
        "steps": 800,
        "steps_fixed_dt": 1000,
        "procs": 1,
        "wall_s": 2.0,
        "particle_steps_per_s": 5e4,
    }
    run_origin = {"case": "c", "seed": 1, "settings": "f"}
    stats.write_text(json.dumps(seal_run(record, tmp_path, run_origin)))
    bench.write_text("s\th:m:s\n2.5\t0:00:02\n")
    row = run_statistics([stats], [bench], [run_origin]).iloc[0]
    assert row["overhead_s"] == pytest.approx(0.5) and row["particle_steps_per_s"] == 5e4
    assert row["steps_saved"] == pytest.approx(0.2)


def test_engine_versions_from_log_headers_each_once():
    liggghts = "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled ...)\nmore"
    assert engine_versions([liggghts, liggghts]) == "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled ...)"
    both = engine_versions([liggghts, "LAMMPS (29 Sep 2021 - Update 2)\n", liggghts])
    assert both == "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled ...) and LAMMPS (29 Sep 2021 - Update 2)"
    assert engine_versions([""]) == "unknown"


def test_the_beyond_sentence_says_which_way_the_collision_frequency_goes():
    import pandas as pd

    from hcs_pipeline.analysis.beyond import CONTACT_SPLIT, SHARES
    from hcs_pipeline.report.builder import beyond_section

    row = {"case": "a", "t_over_tauc0": 60.0, "beyond": 0.02, "beyond_err": 0.01, "sum_of_shares": 0.02}
    row |= {"remainder": 0.0, "remainder_err": 0.001} | {
        c: v for s in (*SHARES, *CONTACT_SPLIT) for c, v in ((s, 0.001), (f"{s}_err", 0.0))
    }
    limits = pd.DataFrame(columns=["cases", "quantity", "limit", "limit_err"])
    for ratio, rarer, size in ((0.9938, True, "0.62"), (1.004, False, "0.40")):
        (sentence,) = beyond_section(pd.DataFrame([{**row, "rate_ratio": ratio}]), limits)["sentences"]
        assert sentence["rarer"] is rarer and sentence["rate_size"] == size


def test_the_cooling_sentence_gives_each_cases_first_and_last_window_and_its_z_ranges():
    import pandas as pd

    from hcs_pipeline.report.builder import cooling_sentences

    row = {"case": "visco", "dimension": 3, "seeds": 4, "counted_err": 0.002, "from_temperature": 0.2}
    row |= {"first_sonine_measured_a2": 0.2, "dsmc": 0.2}
    zeta = pd.DataFrame(
        [
            {**row, "t_start": 0.0, "t_end": 10.0, "delta_prime": 0.30, "counted": 0.22, "table_I": 0.176},
            {**row, "t_start": 10.0, "t_end": 20.0, "delta_prime": 0.27, "counted": 0.20, "table_I": 0.17},
            {**row, "case": "control", "t_start": 0.0, "t_end": 10.0, "delta_prime": 0.0, "counted": 0.078},
        ]
    ).assign(table_I_z=[-22.0, -15.0, float("nan")], first_sonine_z=[0.4, -0.2, 1.5], dsmc_z=[-1.0, 0.3, 1.2])
    visco, control = cooling_sentences(zeta)
    assert "counted 0.2200 ± 0.0020 (t = 0–10 τc(0), δ′ = 0.300) … 0.2000 ± 0.0020 (t = 10–20 τc(0)" in visco
    assert "Table I -20.0 % … -15.0 % of it (z -22.0 to -15.0)" in visco
    assert "first Sonine at the measured a2 z -0.2 to +0.4; the homogeneous DSMC z -1.0 to +0.3" in visco
    assert "Table I" not in control and "δ′" not in control and "DSMC z +1.2" in control


def test_the_theory_variants_verdict_needs_errors_that_can_show_0_3_points():
    import pandas as pd

    from hcs_pipeline.report.builder import _variant_table

    rows = [
        {"case": "a", "t_over_tauc0": t, "unexplained": gap, "unexplained_err": error}
        for t, gap, error in ((5, 0.001, 0.001), (10, 0.005, 0.001), (20, 0.001, 0.01), (60, -0.0025, 0.0015))
    ]
    table = _variant_table(pd.DataFrame(rows))
    verdicts = [row[table["columns"].index("within 2 SE and 0.3 points")] for row in table["rows"]]
    # within both; 5 SE off; within 2 SE of errors too wide to tell; within 2 SE but 2 SE = 0.3 points
    assert verdicts == ["yes", "no", "2 SE > 0.3 points", "yes"]
    assert _variant_table(pd.DataFrame([{"case": "a", "t_over_tauc0": 5.0}])) is None
    assert table["rows"][0][table["columns"].index("z, with it")] == "–"  # no contact-value variant in the rows
