"""The engine seam: LAMMPS runs the project's cooling box and binary collisions as LIGGGHTS does.

From one initial state both engines integrate the same force law with the same velocity Verlet, so while the
gas has not yet amplified rounding (its first samples) their moments and the contacts they report agree to many
digits; that checks LAMMPS's deck (reductions, overlaps, adaptive step) and the join of its two contact dumps."""

import dataclasses
import json

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.engines import LAMMPS, LIGGGHTS, EngineError, engine_named
from hcs_pipeline.engine.hcs_run import run_hcs, run_variables
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.engine.process import run_engine
from hcs_pipeline.engine.restitution_sweep import engine_pairs
from hcs_pipeline.rundata.moments import MOMENT_COLUMNS
from hcs_pipeline.rundata.rebuilt_collisions import ContactForce, step_lengths
from theory import Material

from factories import valid_config
from paths import ROOT

pytestmark = [pytest.mark.liggghts, pytest.mark.lammps]

CONFIG = valid_config()  # the material and defaults; each test gives its own case


def _moments(path):
    rows = np.loadtxt(path, skiprows=1, ndmin=2)
    return dict(zip(MOMENT_COLUMNS, rows.T, strict=True))


@pytest.mark.parametrize(
    "case", [{"delta": 0.2}, {"restitution": "constant", "epsilon": 0.8}, {"delta": 0.2, "dimension": 2}]
)
def test_lammps_cools_the_box_as_liggghts_does_from_the_same_state(tmp_path, case):
    case = {"name": "c", "packing_fraction": 0.05, "particles": 300, "seeds": [1], "t_max": 1.0, **case}
    setup = case_setup(CONFIG, case)
    make_initial_state(setup, 7, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    variables = {**run_variables(setup, initial), "first": 1, "last": setup.samples, "resume": 0}
    moments, seen = {}, {}
    for engine in (LIGGGHTS, LAMMPS):
        work = tmp_path / engine.name
        work.mkdir()
        (work / "initial.data").write_bytes((tmp_path / "initial.data").read_bytes())
        run_engine(engine.inputs(ROOT, "in.hcs")[0], {**variables, **engine.run_variables(setup)}, work, engine=engine)
        moments[engine.name] = _moments(work / "moments.txt")
        steps = pd.DataFrame({"step": moments[engine.name]["step"], "dt": moments[engine.name]["dt"]})
        seen[engine.name] = engine.read_contacts(work, setup, ContactForce.of(setup), step_lengths(steps))
    a, b = moments["lammps"], moments["liggghts"]
    assert np.array_equal(a["step"], b["step"]) and len(a["step"]) == setup.samples
    for column in ("sum_v2", "sum_v4", "overlap_moment", "shell1_all"):
        np.testing.assert_allclose(a[column][:2], b[column][:2], rtol=1e-9, err_msg=column)
    assert np.array_equal(a["contact_pairs"][:2], b["contact_pairs"][:2])
    early = {name: s[s["step"] <= b["step"][1]].reset_index(drop=True) for name, s in seen.items()}
    assert len(early["liggghts"]) > 20  # contacts seen, several times each
    assert early["lammps"][["step", "id_lo", "id_hi", "multiple"]].equals(
        early["liggghts"][["step", "id_lo", "id_hi", "multiple"]]
    )
    # LIGGGHTS's ghost velocities are half a step old and brought up to date by ContactForce.current_approach,
    # exactly for a pair in no other contact; LAMMPS's dumped velocities are current.  So the pairs touching a
    # third sphere differ by the correction's error (measured: up to 1e-5 of the approach speed), the others not.
    alone = early["liggghts"]["multiple"].to_numpy() == 0
    for column, atol in (("overlap", 1e-15), ("approach", 1e-7), ("tangential", 1e-7)):  # [m], [m/s]
        lammps, liggghts = early["lammps"][column].to_numpy(), early["liggghts"][column].to_numpy()
        # the speeds to 1e-7 of v_T(0) too: a pair near its turning point has a vanishing approach speed
        np.testing.assert_allclose(lammps[alone], liggghts[alone], rtol=1e-6, atol=atol, err_msg=column)
        np.testing.assert_allclose(lammps, liggghts, rtol=1e-4, atol=atol, err_msg=column)


def test_the_same_binary_collisions_in_both_engines_agree_to_1e_10(tmp_path):
    material = Material(1e9, 0.3, 2500.0, 1e-3).with_A(2e-6)
    scripts = {engine: engine.inputs(ROOT, "in.binary")[0] for engine in (LIGGGHTS, LAMMPS)}
    for epsilon in (None, 0.7):
        pairs = engine_pairs(scripts, material, [0.1, 3.0], tmp_path / f"eps{epsilon}", epsilon=epsilon)
        assert len(pairs) == 4 and pairs["spread"].max() < 1e-10
        assert pairs["eps_lammps"].between(0.3, 0.99).all()  # real, dissipative collisions


def test_an_engine_is_named_or_refused():
    assert engine_named("lammps") is LAMMPS
    with pytest.raises(EngineError, match="engine = 'yade'"):
        engine_named("yade")
    with pytest.raises(EngineError, match="LAMMPS has no input 'in.shear_wave'"):
        LAMMPS.inputs(ROOT, "in.shear_wave")


def test_a_lammps_run_resumed_from_its_restart_files_is_the_uninterrupted_run(tmp_path):
    # one segment against one segment per sample, each resumed from the restart file of the one before: the same
    # moments.txt and collisions.csv.gz, byte for byte (as for LIGGGHTS, tests/pipeline/engine/test_checkpoint.py)
    case = {"name": "c", "delta": 0.2, "packing_fraction": 0.05, "particles": 300, "seeds": [1], "t_max": 2.0}
    setup = dataclasses.replace(case_setup(CONFIG, case), engine="lammps")
    make_initial_state(setup, 3, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    files = {}
    for name, minutes in (("whole", 1e6), ("segments", 1e-9)):
        stats = run_hcs(
            LAMMPS.inputs(ROOT, "in.hcs")[0],
            setup,
            tmp_path / "initial.data",
            initial,
            tmp_path / name / "moments.txt",
            tmp_path / name / "engine.log",
            checkpoint_minutes=minutes,
        )
        assert stats["engine"] == "lammps" and stats["segments"] == (1 if name == "whole" else setup.samples)
        files[name] = [(tmp_path / name / f).read_bytes() for f in ("moments.txt", "collisions.csv.gz")]
    assert files["whole"] == files["segments"]
