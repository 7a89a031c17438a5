"""Every run's data is verified before anything downstream uses it: corrupt, truncated or
unwritten files stop the rule, naming the file, the line and the check."""

import dataclasses
import json
import math
import os
import re

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.timeseries import ensemble, timeseries
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine import hcs_run as cooling
from hcs_pipeline.engine.hcs_run import run_hcs
from hcs_pipeline.engine.initial_state import make_initial_state, state_sums
from hcs_pipeline.rundata.moments import MOMENT_COLUMNS, MomentError, read_moments, steps_per_sample
from hcs_pipeline.rundata.tables import read_ensemble, read_timeseries
from theory.laws import ExactLaw

from factories import valid_config
from paths import IN_HCS


@pytest.fixture
def run(tmp_path):
    """A short, valid run's files: moments.txt (4 samples), initial sums, timeseries.csv, ensemble.csv."""
    config = valid_config()
    setup = dataclasses.replace(case_setup(config, config["cases"][0]), particles=50)
    setup = dataclasses.replace(setup, steps=4 * setup.sample_every)
    rng = np.random.default_rng(3)
    v = rng.normal(size=(setup.particles, 3)) * math.sqrt(setup.T0 / setup.material.mass)
    v -= v.mean(axis=0)
    positions = rng.uniform(0, setup.box, size=v.shape)
    initial = state_sums(positions, v, setup.box)
    lines, before, step = [" ".join(MOMENT_COLUMNS)], initial, 0
    for k in range(1, 5):
        s = state_sums(positions, v * 0.8**k, setup.box)  # cooling, so that the adaptive step grows
        steps = int(steps_per_sample(setup, before["speed_max"], initial["speed_max"]))
        step += steps
        s.update(sample=k, step=step, dt=setup.sample_time / steps, n_contact=2)
        s.update(contact_pairs=1, overlap_moment=1e-14, overlaps_beyond=0)
        lines.append(" ".join(repr(s[c]) for c in MOMENT_COLUMNS))
        before = s
    moments = tmp_path / "moments.txt"
    moments.write_text("\n".join(lines) + "\n")
    speeds = np.array([1.0, 0.5, 1.5])  # one collision at the end of each of the first three samples
    collisions = pd.DataFrame(
        {
            "onset": np.arange(1, 4) * setup.sample_time * 0.99,
            "impact_speed": speeds,
            "rebound_speed": 0.9 * speeds,
            "energy_lost": 0.25 * setup.material.mass * 0.19 * speeds**2,
            "duration": setup.sample_time * 1e-3,
            "sightings": 5,
            "multiple": 0,
        }
    )
    ts = timeseries(read_moments(moments, setup, initial), initial, setup, collisions, ExactLaw())
    ts.to_csv(tmp_path / "timeseries.csv", index=False)
    ensemble([ts, ts]).to_csv(tmp_path / "ensemble.csv", index=False)
    return setup, initial, tmp_path


def _edit_lines(path, edit):
    lines = path.read_text().splitlines()
    path.write_text("\n".join(edit(lines)) + "\n")


def _set_field(lines, row, column, value):
    fields = lines[row].split()
    fields[MOMENT_COLUMNS.index(column)] = value
    lines[row] = " ".join(fields)
    return lines


def _scale_field(lines, row, column, factor):
    return _set_field(lines, row, column, repr(float(lines[row].split()[MOMENT_COLUMNS.index(column)]) * factor))


def _fewer_steps(lines):
    """Sample 3 in one step fewer, each step longer: the time grid holds, the time-step rule does not."""
    for row in (3, 4):
        step = int(float(lines[row].split()[MOMENT_COLUMNS.index("step")]))
        lines = _set_field(lines, row, "step", str(step - 1))
    steps = int(float(lines[3].split()[1])) - int(float(lines[2].split()[1]))
    return _set_field(lines, 3, "dt", repr(float(lines[3].split()[2]) * (steps + 1) / steps))


MOMENT_CORRUPTIONS = {
    "last two lines deleted": (lambda ls: ls[:-2], "line 3: number of samples: 2 rows, expected 4"),
    "a line duplicated": (lambda ls: ls + ls[-1:], "number of samples: 5 rows"),
    "empty": (lambda ls: [], "line 1: header"),
    "header renamed": (lambda ls: [ls[0].replace("sum_v4", "sum_w4"), *ls[1:]], "line 1: header"),
    "columns swapped in header": (lambda ls: [" ".join(ls[0].split()[::-1]), *ls[1:]], "line 1: header"),
    "NaN value": (lambda ls: _set_field(ls, 2, "sum_v4", "nan"), "line 3: finite values"),
    "inf value": (lambda ls: _set_field(ls, 3, "sum_v2", "inf"), "line 4: finite values"),
    "text in a number": (lambda ls: _set_field(ls, 1, "sum_vx", "1.2.3"), "line 2: numbers"),
    "truncated line": (lambda ls: [*ls[:-1], " ".join(ls[-1].split()[:5])], "line 5: columns: 5 fields"),
    "extra column": (
        lambda ls: [*ls[:-1], ls[-1] + " 7"],
        f"line 5: columns: {len(MOMENT_COLUMNS) + 1} fields, expected {len(MOMENT_COLUMNS)}",
    ),
    "lines swapped": (lambda ls: [ls[0], ls[2], ls[1], *ls[3:]], "line 2: samples"),
    "a sample skipped": (lambda ls: _set_field(ls, 4, "sample", "7"), "line 5: samples"),
    "steps missing": (lambda ls: _set_field(ls, 4, "step", "1"), "line 5: steps"),
    "a step longer than the rule": (_fewer_steps, "line 4: steps"),
    "time step off the grid": (lambda ls: _scale_field(ls, 2, "dt", 1.001), "line 3: time grid"),
    "momentum drift": (lambda ls: _set_field(ls, 2, "sum_vy", "1.0"), "line 3: momentum"),
    "temperature rise": (lambda ls: _set_field(ls, 1, "sum_v2", "1e9"), "line 2: cooling"),
    "an overlap beyond the histogram": (lambda ls: _set_field(ls, 3, "overlaps_beyond", "1"), "line 4: overlaps"),
    "contacts without pairs": (lambda ls: _set_field(ls, 2, "contact_pairs", "0"), "line 3: contacts"),
    "negative overlap moment": (lambda ls: _set_field(ls, 4, "overlap_moment", "-1e-14"), "line 5: contacts"),
}


@pytest.mark.fault("run data")
@pytest.mark.parametrize("name", MOMENT_CORRUPTIONS)
def test_corrupt_moments_are_refused(run, name):
    setup, initial, folder = run
    edit, message = MOMENT_CORRUPTIONS[name]
    _edit_lines(folder / "moments.txt", edit)
    with pytest.raises(MomentError, match=re.escape(message)) as err:
        read_moments(folder / "moments.txt", setup, initial)
    assert str(folder / "moments.txt") in str(err.value)


@pytest.mark.fault("run data")
def test_unwritten_and_oversized_moments_are_refused(run):
    setup, initial, folder = run
    full = folder / "full.txt"
    full.symlink_to("/dev/full")  # what a write to a full disk would have been read back from
    with pytest.raises(MomentError, match="not a regular file"):
        read_moments(full, setup, initial)
    with pytest.raises(MomentError, match="not a regular file"):
        read_moments(folder / "missing.txt", setup, initial)
    (folder / "big.txt").write_text("x" * 10**5)
    with pytest.raises(MomentError, match="file size"):
        read_moments(folder / "big.txt", setup, initial)


TABLE_CORRUPTIONS = {
    "last row deleted": (lambda df: df.iloc[:-1], "number of samples: 4 rows, expected 5"),
    "row duplicated": (lambda df: pd.concat([df, df.iloc[-1:]]), "number of samples: 6 rows"),
    "NaN": (lambda df: df.assign(a2=[0, 0, np.nan, 0, 0]), "line 4: finite values: column a2"),
    "column dropped": (lambda df: df.drop(columns="a3"), "line 1: columns"),
    "time reversed": (lambda df: df.assign(t_over_tauc0=df["t_over_tauc0"][::-1].to_numpy()), "time axis"),
}


@pytest.mark.fault("run data")
@pytest.mark.parametrize("name", TABLE_CORRUPTIONS)
def test_corrupt_timeseries_and_ensemble_are_refused(run, name):
    setup, _, folder = run
    edit, message = TABLE_CORRUPTIONS[name]
    for file, reader in (
        ("timeseries.csv", lambda p: read_timeseries(p, setup)),
        ("ensemble.csv", lambda p: read_ensemble(p, setup, 2)),
    ):
        edit(pd.read_csv(folder / file)).to_csv(folder / file, index=False)
        with pytest.raises(MomentError, match=re.escape(message)):
            reader(folder / file)


@pytest.mark.fault("run data")
def test_ensemble_seed_count_and_garbage(run):
    setup, _, folder = run
    assert len(read_ensemble(folder / "ensemble.csv", setup, 2)) == 5
    with pytest.raises(MomentError, match="seeds: n_seeds 2, expected 3"):
        read_ensemble(folder / "ensemble.csv", setup, 3)
    (folder / "timeseries.csv").write_bytes(os.urandom(300))
    with pytest.raises(MomentError, match="timeseries.csv"):
        read_timeseries(folder / "timeseries.csv", setup)


@pytest.mark.fault("interruptions")
@pytest.mark.liggghts
def test_full_disk_during_a_liggghts_run_is_detected(tmp_path, monkeypatch):
    # LIGGGHTS exits 0 although every write of moments.txt failed (the file is /dev/full)
    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    setup = dataclasses.replace(setup, steps=2 * setup.sample_every)
    make_initial_state(setup, 1, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    run_engine = cooling.run_engine

    def onto_full_disk(script, variables, workdir, *args):
        (workdir / "moments.txt").symlink_to("/dev/full")
        return run_engine(script, variables, workdir, *args)

    monkeypatch.setattr(cooling, "run_engine", onto_full_disk)
    with pytest.raises(MomentError, match="not a regular file"):
        run_hcs(
            IN_HCS,
            setup,
            tmp_path / "initial.data",
            initial,
            tmp_path / "out/moments.txt",
            tmp_path / "out/log.liggghts",
        )
    assert not (tmp_path / "out/moments.txt").exists()


def test_in_hcs_prints_the_column_contract():
    text = IN_HCS.read_text()
    title = re.search(r'print +"([^"]+)" file moments.txt', text).group(1)
    row = re.search(r'print +"([^"]+)" append moments.txt', text).group(1)
    assert tuple(title.split()) == MOMENT_COLUMNS and len(row.split()) == len(MOMENT_COLUMNS)
