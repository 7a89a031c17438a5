"""The Fourier shells of the momentum: the include files in.hcs reads, LIGGGHTS against numpy, and the
equipartition level of a gas without collective motion."""

import dataclasses
import json
import math

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.hcs_run import run_variables
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.engine.process import run_engine
from hcs_pipeline.rundata.fourier_shells import include_file
from hcs_pipeline.rundata.moments import MOMENT_COLUMNS
from theory.fourier_shells import SHELLS, excess_fraction, modes, shell_columns, shell_sums

from factories import valid_config
from paths import IN_HCS, ROOT


@pytest.mark.parametrize("dim", [2, 3])
def test_the_committed_include_files_are_what_the_generator_writes(dim):
    # tools/fourier_shells.py writes them; run it after changing fourier_shells.SHELLS
    assert (ROOT / "liggghts_inputs" / f"shells{dim}d.in").read_text() == include_file(dim)


def test_one_mode_per_pair_of_wave_vectors():
    counts = {s: len(v) for s, v in modes(3).items()}
    assert counts == {1: 3, 2: 6, 3: 4, 4: 3}  # half of the 6, 12, 8, 6 vectors with |n|^2 = s
    assert {s: len(v) for s, v in modes(2).items()} == {1: 2, 2: 2, 3: 0, 4: 2}


def test_a_gas_without_collective_motion_holds_no_excess():
    rng = np.random.default_rng(7)
    excess = []
    for _ in range(200):
        x, v = rng.uniform(0, 1.0, (500, 3)), rng.normal(size=(500, 3))
        f = excess_fraction(shell_sums(x, v, 1.0), (v * v).sum(), 500, 3)
        excess.append(sum(f[f"flow{s}"] for s in SHELLS))
    # 16 complex modes of 3 components, each |P|^2 exponential: the sum's mean is the equipartition level
    assert abs(np.mean(excess)) < 4 * np.std(excess) / math.sqrt(len(excess))
    # a shear flow u_y = U sin(2 pi x) of energy fraction f/2 sits in shell 1's transverse modes
    x, v = rng.uniform(0, 1.0, (20000, 3)), rng.normal(size=(20000, 3))
    v[:, 1] += 0.2 * np.sin(2 * np.pi * x[:, 0])
    f = excess_fraction(shell_sums(x, v, 1.0), (v * v).sum(), 20000, 3)
    flow = 0.5 * 0.2**2 / 2 / (0.5 * (v * v).sum() / 20000)  # <u^2>/2 over the kinetic energy per mass
    assert f["flow1_transverse"] == pytest.approx(flow, rel=0.1)
    assert abs(f["flow2"]) < 0.2 * flow


@pytest.mark.liggghts
@pytest.mark.parametrize("dim", [2, 3])
def test_liggghts_reduces_the_shells_as_numpy_computes_them(tmp_path, dim):
    """One step of 10^-14 s from the initial state moves no particle measurably: LIGGGHTS's shell sums of
    that first sample must equal numpy's of the initial state."""
    config = valid_config()
    config["cases"][0].update(particles=300, dimension=dim)
    setup = dataclasses.replace(case_setup({**config, "adaptive_time_step": False}, config["cases"][0]))
    make_initial_state(setup, 3, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    variables = {**run_variables(setup, initial), "dt": 1e-14, "sample_every": 1, "first": 1, "last": 1, "resume": 0}
    run_engine(IN_HCS, variables, tmp_path)
    row = pd.read_csv(tmp_path / "moments.txt", sep=" ").iloc[0]
    assert list(row.index) == list(MOMENT_COLUMNS)
    for column in shell_columns():
        assert row[column] == pytest.approx(initial[column], rel=1e-8, abs=1e-9 * initial["sum_v2"])
