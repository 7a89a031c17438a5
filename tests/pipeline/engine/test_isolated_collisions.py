"""Isolated collisions through the case's own in.hcs (engine.isolated_collisions): the layout, the engine's
excess loss over the rebuilt one, and the prediction of the uncounted-loss share made of it."""

import dataclasses

import numpy as np
import pandas as pd
import pytest
import scipy

from hcs_pipeline.analysis.molecular_chaos import chaos_cooling_rate, predicted_uncounted_loss, propagate
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.engines import LAMMPS, LIGGGHTS
from hcs_pipeline.engine.isolated_collisions import (
    PAIR_COLUMNS,
    PHASES,
    SPEEDS,
    _layout,
    collide_pairs,
    node_time_step,
    pair_grid,
    tangential_speeds,
    temperature_nodes,
)
from hcs_pipeline.rundata.rebuilt_collisions import contact_stride
from theory import thermal_speed
from theory.statistics import standard_error

from factories import valid_config
from paths import ROOT

CONFIG = valid_config()


def _setup(dimension=3, adaptive=True, engine="liggghts", steps_per_collision=50, **case):
    case = {"name": "c", "delta": 0.3, "packing_fraction": 0.05, "particles": 1200, "seeds": [1], "t_max": 60, **case}
    setup = case_setup(
        {**CONFIG, "adaptive_time_step": adaptive},
        {**case, "dimension": dimension, "steps_per_collision": steps_per_collision},
    )
    return dataclasses.replace(setup, engine=engine)


def test_the_time_step_at_a_temperature_is_the_runs():
    adaptive, fixed = _setup(), _setup(adaptive=False)
    assert node_time_step(adaptive, 1.0) == adaptive.dt
    assert node_time_step(adaptive, 1 / 1024) == pytest.approx(2 * adaptive.dt)  # (v_max ratio 1/32)^(-1/5)
    assert node_time_step(fixed, 1 / 1024) == fixed.dt


def test_the_tangential_speeds_are_the_medians_of_equally_likely_bins():
    # the size of dim - 1 unit Gaussian components: Rayleigh in 3D, half-normal in 2D
    cdf = {3: lambda x: -np.expm1(-(x**2) / 2), 2: lambda x: scipy.special.erf(x / np.sqrt(2))}
    for dim in (2, 3):
        assert cdf[dim](tangential_speeds(dim)) == pytest.approx([1 / 6, 1 / 2, 5 / 6], rel=1e-12)


@pytest.mark.parametrize("dimension", [2, 3])
def test_every_pair_touches_at_its_own_step_and_meets_no_other(dimension):
    setup = _setup(dimension)
    dt, stride = setup.dt, contact_stride(setup)
    v_T = float(thermal_speed(setup.T0, setup.material.mass))
    speed, tangential = pair_grid(SPEEDS, tangential_speeds(dimension))
    positions, velocities, box, steps = _layout(setup, speed * v_T, tangential * v_T, dt, stride)
    sigma = setup.material.diameter
    first, second = positions[0::2], positions[1::2]
    relative = velocities[1::2] - velocities[0::2]
    onset = 5 + np.arange(len(first)) * stride / PHASES
    at_onset = second - first + relative * (onset * dt)[:, None]
    assert np.allclose(np.linalg.norm(at_onset, axis=1), sigma, rtol=1e-12)  # they touch at their onset ...
    assert np.allclose(at_onset[:, 1:], 0, atol=1e-12 * sigma)  # ... head-on along x, whatever their obliquity
    assert np.all(np.linalg.norm(second - first, axis=1) > sigma)  # apart at the start
    assert np.all(np.diff(onset) > 0) and onset[-1] < steps
    centres = (first + second) / 2
    gaps = np.linalg.norm(centres[:, None] - centres[None], axis=-1) + np.eye(len(centres)) * box
    assert gaps.min() > 2.5 * sigma and np.all((positions[:, :2] > 0) & (positions[:, :2] < box))


def _node(setup, work, **kwargs):
    engine = LAMMPS if setup.engine == "lammps" else LIGGGHTS
    table = collide_pairs(engine.inputs(ROOT, "in.hcs")[0], setup, 1.0, work, **kwargs)
    assert list(table.columns) == list(PAIR_COLUMNS)
    return table


@pytest.mark.liggghts
def test_a_liggghts_collision_loses_more_than_its_rebuild_at_order_three_halves_in_the_time_step(tmp_path):
    # the uncounted-loss share of the gas (#29): at delta = 0.3, n_dt = 50, the engine's loss over the rebuilt
    # one grows with the normal speed (fewer steps per contact), from (5.7 +- 1.1)e-4 at 0.25 v_T to
    # (2.56 +- 0.24)e-3 at 4 v_T, the same at each tangential speed within 1e-4 (the onset's phase makes the
    # scatter). Pooled over the pairs it is 3.90e-3, 1.32e-3, 4.80e-4 and 1.64e-4 at n_dt = 25, 50, 100, 200:
    # order 1.56, 1.46, 1.56 in dt, not 1 (the force's xi^(1/2) at the onset; measured at 5a43abe)
    excess = {}
    for n_dt in (50, 100):
        table = _node(_setup(steps_per_collision=n_dt), tmp_path / f"ndt{n_dt}")
        relative = (table["engine_loss"] - table["rebuilt_loss"]) / table["rebuilt_loss"]
        by_speed = relative.groupby(table["speed"])
        assert np.all(by_speed.mean() > 3 * by_speed.apply(standard_error))  # more than the rebuild, every speed
        assert np.all(np.diff(by_speed.mean().to_numpy()) > 0)  # the more, the fewer steps a contact has
        excess[n_dt] = relative.mean(), standard_error(relative)
    (coarse, coarse_err), (fine, fine_err) = excess[50], excess[100]
    order = np.log2(coarse / fine)
    order_err = np.hypot(coarse_err / coarse, fine_err / fine) / np.log(2)
    assert abs(order - 1.5) < 3 * order_err and abs(order - 1) > 3 * order_err, (order, order_err)


@pytest.mark.liggghts
@pytest.mark.lammps
def test_both_engines_lose_the_same_in_the_same_isolated_collisions(tmp_path):
    # the same velocity Verlet on the same force law: the pairs' losses agree to rounding, so the prediction of
    # the uncounted loss serves a LAMMPS case through its own deck
    tables = {
        engine: _node(_setup(engine=engine), tmp_path / engine, speeds=SPEEDS[3:6], tangential=(0.0, 1.0))
        for engine in ("liggghts", "lammps")
    }
    for column in ("engine_loss", "rebuilt_loss"):
        np.testing.assert_allclose(tables["lammps"][column], tables["liggghts"][column], rtol=1e-6)


def _ensemble(t_max=40.0, samples=160):
    """A Haff-like ensemble at a2 = a3 = 0 without flow (the columns predicted_uncounted_loss reads)."""
    t = np.linspace(0, t_max, samples + 1)
    return pd.DataFrame({"t_over_tauc0": t, "T_over_T0": (1 + 0.1 * t) ** -2, "a2": 0.0, "a3": 0.0, "flow": 0.0})


def _pairs(excess, spread=0.0, nodes=(0.05, 0.2, 1.0)):
    """A pairs table whose engine loses ``excess(T, speed)`` more than its rebuilt loss of 1, each phase off by
    +-``spread``."""
    rows = [
        {
            "T_over_T0": T,
            "speed": g,
            "tangential": 0.0,
            "phase": k,
            "dt": 1e-7,
            "engine_loss": 1 + excess(T, g) + spread * (-1) ** k,
            "rebuilt_loss": 1.0,
        }
        for T in nodes
        for g in SPEEDS
        for k in range(PHASES)
    ]
    return pd.DataFrame(rows)


def test_a_uniform_excess_is_predicted_as_a_constant_defect():
    setup, ensemble = _setup(), _ensemble()
    share, error = predicted_uncounted_loss(ensemble, setup, _pairs(lambda T, g: 2e-3))
    thermal = ensemble["T_over_T0"].to_numpy()
    zeta, beta = chaos_cooling_rate(thermal, 0 * thermal, 0 * thermal, 3, setup.restitution.law(), setup.delta)
    expected = propagate(ensemble["t_over_tauc0"], zeta, beta, np.full(len(thermal) - 1, 2e-3))
    assert share == pytest.approx(expected, rel=1e-12, abs=1e-15) and np.all(error == 0)


def test_the_prediction_follows_where_the_loss_is():
    """An excess at one speed only moves the prediction by that speed's share of the loss, most at the speeds
    near the peak of g^3.2 exp(-g^2/2) (1.8 v_T), least at the ends; an excess at the coldest node moves it
    only once the gas has cooled towards it; the phases' scatter gives the error, linear in it."""
    setup, ensemble = _setup(), _ensemble()

    def last(excess, spread=0.0):
        share, error = predicted_uncounted_loss(ensemble, setup, _pairs(excess, spread))
        return share[-1], error[-1]

    uniform = last(lambda T, g: 1e-3)[0]
    parts = np.array([last(lambda T, g, s=s: 1e-3 * (g == s))[0] for s in SPEEDS]) / uniform
    assert parts.sum() == pytest.approx(1.0, rel=1e-9)
    assert np.argmax(parts) in (5, 6) and parts.min() in (parts[0], parts[-1]) and parts.min() < 0.01
    early = predicted_uncounted_loss(ensemble, setup, _pairs(lambda T, g: 1e-3 * (T == 0.05)))[0]
    assert abs(early[4]) < 1e-3 * abs(early[-1])  # t = 1: T = 0.83, nowhere near the node at 0.05
    _, error = last(lambda T, g: 1e-3, spread=1e-3)
    _, double = last(lambda T, g: 1e-3, spread=2e-3)
    assert error > 0 and double == pytest.approx(2 * error, rel=1e-9)


def test_the_nodes_span_the_run():
    nodes = temperature_nodes(pd.DataFrame({"T_over_T0": [1.0, 0.5, 0.04, 0.06]}))
    assert nodes == pytest.approx([0.04, 0.2, 1.0])
