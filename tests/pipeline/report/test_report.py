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
