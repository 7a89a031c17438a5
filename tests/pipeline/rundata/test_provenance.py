"""Run data that proves where it came from (hcs_pipeline.provenance): a run's seal in run.json, the stamps
of later files, and what each refuses: a changed value, a file or a record copied from another case or seed,
an edited run.json, and two seeds with identical runs; a study's table edited or made from another study's
files; and the version of a rule's code."""

import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from hcs_pipeline.config.settings import case_settings
from hcs_pipeline.rundata.provenance import (
    RUN_FILES,
    ProvenanceError,
    code_version,
    refuse_identical,
    seal_run,
    stamp,
    stamp_path,
    verify,
    verify_run,
)
from hcs_pipeline.rundata.tables import case_origin, read_table, write_table

from factories import valid_config


def _run(folder, config, case, seed):
    """A run folder with its files and a sealed run.json, as run_hcs leaves it."""
    folder.mkdir(parents=True)
    for name in RUN_FILES:
        (folder / name).write_text(f"{name} of {case['name']} seed {seed}\n")
    record = seal_run({"case": case["name"], "seed": seed, "wall_s": 2.0}, folder, case_origin(config, case, seed))
    (folder / "run.json").write_text(json.dumps(record))
    return folder


@pytest.fixture
def config():
    config = valid_config()
    config["cases"].append({**config["cases"][0], "name": "b", "delta": 0.3})  # another case, the same seeds
    return config


def test_a_sealed_run_passes_and_its_origin_is_the_case_and_the_seed(tmp_path, config):
    case = config["cases"][0]
    run = _run(tmp_path / "seed1", config, case, 1)
    assert verify_run(run / "run.json", case_origin(config, case, 1))["wall_s"] == 2.0
    origin = case_origin(config, case, 1)
    assert origin["case"] == case["name"] and origin["seed"] == 1
    assert case_origin(case_settings(config, case), case, 1) == origin  # a rule's settings give the same


@pytest.mark.fault("run data")
@pytest.mark.parametrize("name", RUN_FILES)
def test_a_changed_value_in_a_sealed_file_is_refused_with_the_file_named(tmp_path, config, name):
    case = config["cases"][0]
    run = _run(tmp_path / "seed1", config, case, 1)
    (run / name).write_text((run / name).read_text().replace("seed 1", "seed 2"))
    with pytest.raises(ProvenanceError, match=f"{name}: its SHA-256 .* run.json moved to run.json.refused"):
        verify_run(run / "run.json", case_origin(config, case, 1))
    assert not (run / "run.json").exists()  # run_hcs's output: the next run that needs it runs it again


@pytest.mark.fault("run data")
def test_an_edited_run_json_is_refused(tmp_path, config):
    case = config["cases"][0]
    run = _run(tmp_path / "seed1", config, case, 1)
    record = json.loads((run / "run.json").read_text())
    (run / "run.json").write_text(json.dumps({**record, "wall_s": 0.5}))
    with pytest.raises(ProvenanceError, match="own hash"):
        verify_run(run / "run.json", case_origin(config, case, 1))


@pytest.mark.fault("run data")
def test_a_run_copied_from_another_seed_or_case_is_refused(tmp_path, config):
    first, second = config["cases"][:2]
    source = _run(tmp_path / "a" / "seed1", config, first, 1)
    seed_copy = tmp_path / "a" / "seed2"
    shutil.copytree(source, seed_copy)  # a seed folder replaced by another seed's (or linked to it)
    with pytest.raises(ProvenanceError, match="seed"):
        verify_run(seed_copy / "run.json", case_origin(config, first, 2))
    case_copy = tmp_path / "b" / "seed1"
    shutil.copytree(source, case_copy)  # another case's run, same seed
    with pytest.raises(ProvenanceError, match="case"):
        verify_run(case_copy / "run.json", case_origin(config, second, 1))


@pytest.mark.fault("run data")
def test_a_stamped_file_passes_and_refuses_a_change_a_copy_and_a_missing_stamp(tmp_path, config):
    first, second = config["cases"][:2]
    path = tmp_path / "ensemble.csv"
    path.write_text("t,T\n0,1\n")
    stamp(path, case_origin(config, first))
    assert verify(path, case_origin(config, first))
    refused = "case.*ensemble.csv moved to ensemble.csv.refused, so that the next run makes ensemble.csv again"
    with pytest.raises(ProvenanceError, match=refused):
        verify(path, case_origin(config, second))
    # set aside with its stamp gone: the rule that writes it runs again
    assert not path.exists() and not stamp_path(path).exists() and (tmp_path / "ensemble.csv.refused").exists()
    path.write_text("t,T\n0,1\n")
    stamp(path, case_origin(config, first))
    path.write_text("t,T\n0,1.001\n")
    with pytest.raises(ProvenanceError, match="SHA-256"):
        verify(path, case_origin(config, first))
    other = tmp_path / "other.csv"
    other.write_text("t,T\n0,1\n")
    with pytest.raises(ProvenanceError, match="stamp"):
        verify(other, case_origin(config, first))


@pytest.mark.fault("run data")
def test_two_seeds_with_identical_runs_are_refused():
    refuse_identical({1: "a", 2: "b", 3: "c"})
    with pytest.raises(ProvenanceError, match="seeds 1 and 3"):
        refuse_identical({1: "a", 2: "b", 3: "a"})


def _checkout(root, files):
    """A checkout of ``files`` ({path: text}) under ``root``: its script's path and its code version."""
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    script = root / "workflow/scripts/run.py"
    return script, code_version(script, root)


def test_a_rules_code_version_follows_the_modules_its_script_imports(tmp_path):
    files = {
        "workflow/scripts/run.py": "from hcs_pipeline.study import run\nrun()\n",
        "workflow/hcs_pipeline/__init__.py": "",
        "workflow/hcs_pipeline/study.py": "from theory.kernel import step\n\ndef run():\n    return step(1)\n",
        "theory/__init__.py": "",
        "theory/kernel.py": "from ._helpers import twice\n\ndef step(x):\n    return twice(x)\n",
        "theory/_helpers.py": "def twice(x):\n    return 2 * x\n",
        "theory/unused.py": "X = 1\n",
    }
    script, version = _checkout(tmp_path, files)

    def edited(name, text):
        (tmp_path / name).write_text(text)
        new = code_version(script, tmp_path)
        (tmp_path / name).write_text(files[name])
        return new

    # a comment or a layout change is not a new version, nor is a module the script does not import
    assert edited("theory/_helpers.py", "# doubles\ndef twice(x):\n\n    return 2*x  # why\n") == version
    assert edited("theory/unused.py", "X = 2\n") == version
    # a change in code it imports two levels down (through a relative import), or in a package's __init__, is
    assert edited("theory/_helpers.py", "def twice(x):\n    return 3 * x\n") != version
    assert edited("theory/__init__.py", "from .kernel import step\n") != version
    assert code_version(script, tmp_path) == version


def test_the_code_version_follows_relative_imports_through_nested_packages(tmp_path):
    files = {
        "workflow/scripts/run.py": "from hcs_pipeline.analysis.fit import run\nrun()\n",
        "workflow/hcs_pipeline/__init__.py": "",
        "workflow/hcs_pipeline/analysis/__init__.py": "",
        "workflow/hcs_pipeline/analysis/fit.py": (
            "from ..config.settings import N\nfrom . import helpers\n\ndef run():\n    return helpers.f(N)\n"
        ),
        "workflow/hcs_pipeline/analysis/helpers.py": "def f(x):\n    return x\n",
        "workflow/hcs_pipeline/config/__init__.py": "",
        "workflow/hcs_pipeline/config/settings.py": "from ..other import M\nN = 1\n",
        "workflow/hcs_pipeline/other.py": "M = 1\n",
    }
    script, version = _checkout(tmp_path, files)
    # every module on the way counts: two dots up into a sibling package or to the package's own module,
    # 'from . import' a module, and the __init__ of each package passed through
    for name in files:
        if name == "workflow/scripts/run.py":
            continue
        (tmp_path / name).write_text(files[name] + "EDITED = 1\n")
        assert code_version(script, tmp_path) != version, name
        (tmp_path / name).write_text(files[name])
    assert code_version(script, tmp_path) == version


@pytest.mark.fault("run data")
def test_a_studys_table_is_refused_when_edited_or_made_from_another_studys_files(tmp_path, monkeypatch):
    # the tester's case: an edited number in comparison.csv was re-rendered into the report as it was
    monkeypatch.chdir(tmp_path)
    for study, value in (("a", "1"), ("b", "2")):
        Path(study, "results").mkdir(parents=True)
        Path(study, "results/ensemble.csv").write_text(f"t,T\n0,{value}\n")
    monkeypatch.chdir(tmp_path / "a")
    write_table(pd.DataFrame({"case": ["x"], "deviation": [0.016]}), "results/comparison.csv", ["results/ensemble.csv"])
    assert read_table("results/comparison.csv")["deviation"].iloc[0] == 0.016
    edited = Path("results/comparison.csv").read_text().replace("0.016", "0.138")
    Path("results/comparison.csv").write_text(edited)
    with pytest.raises(ProvenanceError, match="comparison.csv: its SHA-256 .* the next run makes comparison.csv"):
        read_table("results/comparison.csv")
    # set aside, so that its rule runs again on the next run
    assert not Path("results/comparison.csv").exists() and not stamp_path("results/comparison.csv").exists()
    assert Path("results/comparison.csv.refused").read_text() == edited
    write_table(pd.DataFrame({"case": ["x"], "deviation": [0.016]}), "results/comparison.csv", ["results/ensemble.csv"])
    stamp_path("results/comparison.csv").unlink()
    with pytest.raises(ProvenanceError, match="stamp comparison.csv.origin.json is missing"):
        read_table("results/comparison.csv")
    # study b's table, copied with its stamp, was made from b's ensemble, not from this one
    monkeypatch.chdir(tmp_path / "b")
    write_table(pd.DataFrame({"case": ["x"], "deviation": [0.5]}), "results/comparison.csv", ["results/ensemble.csv"])
    for name in ("comparison.csv", "comparison.csv.origin.json"):
        shutil.copy(Path("results", name), tmp_path / "a/results" / name)
    monkeypatch.chdir(tmp_path / "a")
    with pytest.raises(ProvenanceError, match="made from results/ensemble.csv, whose SHA-256 is now"):
        read_table("results/comparison.csv")


@pytest.mark.fault("run data")
def test_a_refused_file_reached_through_a_link_keeps_the_linked_folders_stamp(tmp_path):
    real, link = tmp_path / "seed1", tmp_path / "seed2"
    real.mkdir()
    (real / "timeseries.csv").write_text("t\n0\n")
    stamp(real / "timeseries.csv", {"case": "a", "seed": 1, "settings": "s"})
    link.symlink_to(real)
    with pytest.raises(ProvenanceError, match="symbolic link"):
        verify(link / "timeseries.csv", {"case": "a", "seed": 2, "settings": "s"})
    assert stamp_path(real / "timeseries.csv").exists()
    # the tester's case: a timeseries.csv replaced by a link (to another seed's) was called filesystem latency
    own = tmp_path / "seed3"
    own.mkdir()
    (own / "timeseries.csv").symlink_to(real / "timeseries.csv")
    (own / "timeseries.csv.origin.json").write_text(stamp_path(real / "timeseries.csv").read_text())
    with pytest.raises(ProvenanceError, match="seed3/timeseries.csv: its origin's seed is 1, expected 3 .* link"):
        verify(own / "timeseries.csv", {"case": "a", "seed": 3, "settings": "s"})
    assert (real / "timeseries.csv").exists() and stamp_path(real / "timeseries.csv").exists()
