"""The reliability tally of the tests marked ``fault`` (tests/reliability.py) and its table in
docs/results.md (tools/results_document.py)."""

import json
import re
import sys

import pytest

from paths import ROOT
from reliability import KINDS, tally, write_tally

sys.path.insert(0, str(ROOT / "tools"))
from results_document import reliability_section  # noqa: E402

_FAULT = re.compile(r'@pytest\.mark\.fault\("([^"]+)"\)')


def test_each_case_counts_once_by_kind_and_outcome():
    counts = tally([("run data", "passed"), ("run data", "failed"), ("slurm", "skipped"), ("run data", "passed")])
    assert counts["run data"] == {"tried": 3, "met": 2, "failed": 1, "skipped": 0}
    assert counts["slurm"] == {"tried": 0, "met": 0, "failed": 0, "skipped": 1}
    assert list(counts) == list(KINDS)
    with pytest.raises(ValueError, match="fault kind 'typo' is not one of"):
        tally([("typo", "passed")])


def test_every_marked_test_names_a_known_kind():
    marks = [m for path in (ROOT / "tests").rglob("test_*.py") for m in _FAULT.findall(path.read_text())]
    assert len(marks) > 40 and set(marks) <= set(KINDS), set(marks) - set(KINDS)


def test_the_results_document_tabulates_a_test_runs_tally(tmp_path):
    path = tmp_path / "reliability.json"
    write_tally(path, [("configuration", "passed")] * 3 + [("pre-flight", "failed")], ["tests"], ROOT)
    record = json.loads(path.read_text())
    lines = reliability_section(path)
    assert f"commit `{record['commit']}`" in lines[2] and "`python3 -m pytest tests`" in lines[2]
    assert f"| configuration | {KINDS['configuration']} | 3 | 3 | 0 | 0 |" in lines
    assert f"| pre-flight | {KINDS['pre-flight']} | 1 | 0 | 1 | 0 |" in lines
    assert "| all |  | 4 | 3 | 1 | 0 |" in lines


def test_an_earlier_documents_sections_are_read_by_configuration():
    # --keep carries these over for the studies not given again
    from results_document import study_sections

    earlier = "# Results\n\nGenerated ...\n\n## `config/a.yaml`\n\nold a\n\n## `config/b.yaml`\n\nold b\n\n"
    earlier += "## Reliability\n\nx\n"
    sections = study_sections(earlier)
    assert list(sections) == ["config/a.yaml", "config/b.yaml"]
    assert sections["config/b.yaml"] == "## `config/b.yaml`\n\nold b"  # up to the next heading, not beyond


def test_an_earlier_documents_reliability_section_is_carried_over_unless_a_new_tally_is_given(tmp_path):
    # regenerating one study's section with --keep once dropped the Reliability section silently
    from results_document import reliability_to_write

    earlier = "# Results\n\n## `config/a.yaml`\n\nold a\n\n## Reliability\n\nFrom the test run x\n"
    assert reliability_to_write(earlier) == "## Reliability\n\nFrom the test run x"
    assert reliability_to_write("# Results\n\n## `config/a.yaml`\n\nold a\n") is None
    path = tmp_path / "reliability.json"
    write_tally(path, [("configuration", "passed")], ["tests"], ROOT)
    fresh = reliability_to_write(earlier, path)
    assert fresh.startswith("## Reliability") and "From the test run x" not in fresh and "| all |  | 1 | 1 |" in fresh


def test_the_cost_section_sets_each_commits_job_against_its_loop_and_the_baseline_round_by_round(tmp_path):
    from results_document import cost_section, cost_to_write

    def run(r, mode, job, loop, process):
        phases = {"engine_process": process, "contact_dump": 1.0, "checkpoint": 0.0, "collisions": 2.0}
        return {"round": r, "mode": mode, "job_s": job, "loop_s": loop, "phase_s": phases}

    runs = [run(1, "adaptive", 12.0, 10.0, 10.5), run(1, "baseline", 15.0, 10.0, 11.0)]
    runs += [run(2, "adaptive", 24.0, 20.0, 20.5), run(2, "baseline", 40.0, 20.0, 22.0)]  # a slower round
    record = {"case": "c", "configfile": "beyond.yaml", "engine": "lammps", "commit": "new1", "baseline_commit": "old1"}
    path = tmp_path / "cost.json"
    path.write_text(json.dumps(record | {"date": "d", "runs": runs}))
    lines = "\n".join(cost_section([path])).splitlines()
    new, old = (next(line for line in lines if f"| {c} |" in line).strip("| ").split(" | ") for c in ("new1", "old1"))
    header = next(line for line in lines if line.startswith("| engine")).strip("| ").split(" | ")
    new, old = dict(zip(header, new, strict=True)), dict(zip(header, old, strict=True))
    assert float(new["job / loop - 1"]) == pytest.approx(0.2) and float(old["job / loop - 1"]) == pytest.approx(0.75)
    assert float(new["job / baseline's (same round)"]) == pytest.approx((12 / 15 + 24 / 40) / 2)
    assert float(new["rest of the job [s]"]) == pytest.approx(((12 - 13.5) + (24 - 23.5)) / 2)
    earlier = "# Results\n\n## What a run costs beyond the engine\n\nold\n\n## Reliability\n\nx\n"
    assert cost_to_write(earlier) == "## What a run costs beyond the engine\n\nold"
    assert cost_to_write(earlier, [path]).startswith("## What a run costs beyond the engine\n\nFrom `python3")
