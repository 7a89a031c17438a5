"""Contact model mapping, time step, safe LIGGGHTS invocation, and real binary collisions."""

import math
import os
from pathlib import Path

import numpy as np
import pytest

from hcs_pipeline.config.contact import time_step
from hcs_pipeline.engine.engines import EngineError
from hcs_pipeline.engine.liggghts_contact import contact_parameters
from hcs_pipeline.engine.process import check_log, engine_command, require_engine, run_engine
from hcs_pipeline.engine.restitution_sweep import RESTITUTION_TOLERANCE, restitution_from_final_state, run_binary, sweep
from theory import Material, dissipation_for_delta, epsilon_exact, hertz_contact_time, temperature_from_thermal_speed
from theory.collision import oblique_restitution

from paths import IN_BINARY


def _material(Y=1e9, delta=0.2):
    m = Material(Y, 0.3, 2500.0, 1e-3)
    return m.with_A(dissipation_for_delta(delta, m, temperature_from_thermal_speed(1.0, m.mass)))


def test_hertz_stiffness_reproduces_viscoelastic_force():
    # LIGGGHTS: F = kn sqrt(R* xi) xi + gamman M* sqrt(R* xi) xidot; paper: rho_H (xi^1.5 + 1.5 A xi^0.5 xidot)
    m = _material()
    p = contact_parameters(m)
    R, M = m.effective_radius, m.effective_mass
    for xi, xidot in [(1e-7, 0.3), (2e-6, -0.8), (5e-6, 0.0)]:
        liggghts = p.kn * math.sqrt(R * xi) * xi + p.gamman * M * math.sqrt(R * xi) * xidot
        paper = m.rho_hertz * (xi**1.5 + 1.5 * m.A * math.sqrt(xi) * xidot)
        assert liggghts == pytest.approx(paper, rel=1e-13)


def test_time_step_from_hertz_time():
    m = _material()
    assert time_step(m, 5.0, 50) == pytest.approx(hertz_contact_time(5.0, m) / 50)
    for bad in (9, 0, -5, float("nan"), "50", True):
        with pytest.raises(ValueError, match="n_dt"):
            time_step(m, 5.0, bad)


def test_engine_command_accepts_only_numbers_and_plain_paths():
    argv = engine_command(Path("/x/in.hcs"), {"dt": 1e-7, "steps": 10, "inputs": Path("/a/b_c-1")})
    i = argv.index("liggghts")
    # dies with its parent (util-linux setpriv); line-buffered stdout (coreutils stdbuf)
    assert argv[:i] == ["setpriv", "--pdeathsig", "KILL", "stdbuf", "-oL"]
    mpi = engine_command(Path("/x/in.hcs"), {}, mpi="mpirun", tasks=2)
    assert mpi[: mpi.index("liggghts")] == ["setpriv", "--pdeathsig", "KILL", "mpirun", "-n", "2", *argv[:i]]
    assert argv[i : i + 3] == ["liggghts", "-in", "/x/in.hcs"]
    assert ["-var", "dt", "1e-07"] == argv[i + 7 : i + 10] and ["-var", "steps", "10"] == argv[i + 10 : i + 13]
    for name, value in [
        ("dt", "1e-7; shell rm -rf /"),
        ("dt", float("inf")),
        ("dt", None),
        ("bad name", 1.0),
        ("inputs", Path("/tmp/x y")),
        ("inputs", Path("/tmp/$(x)")),
    ]:
        with pytest.raises(ValueError):
            engine_command(Path("in.hcs"), {name: value})


def test_check_log_quotes_the_offending_line():
    with pytest.raises(EngineError, match=r"ERROR: Lost atoms: original 200 current 199"):
        check_log("Setting up run\nERROR: Lost atoms: original 200 current 199 (src/thermo.cpp:389)\n")
    with pytest.raises(EngineError, match="no 'Loop time' line"):
        check_log("Setting up run\n")
    check_log("Loop time of 0.1 on 1 procs for 10 steps with 2 atoms\n")


@pytest.mark.fault("pre-flight")
def test_missing_liggghts_says_how_to_install(monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    with pytest.raises(EngineError, match="apt-get install liggghts"):
        require_engine()


def test_restitution_from_final_state_traces_back_to_contact():
    # spheres separated along a tilted normal: back-tracing must recover the normal speed
    sigma, g_in, eps = 1e-3, 2.0, 0.8
    n = np.array([math.cos(0.3), math.sin(0.3), 0.0])
    t = np.array([-math.sin(0.3), math.cos(0.3), 0.0])
    v12 = eps * g_in * n + 0.7 * t
    r12 = sigma * n + v12 * 3e-4
    values = [0, 0, 0, *r12, 0, 0, 0, *v12]
    assert restitution_from_final_state(values, sigma, g_in) == pytest.approx(eps, rel=1e-12)
    with pytest.raises(EngineError, match="did not separate"):
        restitution_from_final_state([0, 0, 0, 0.9 * sigma, 0, 0, 0, 0, 0, -1, 0, 0], sigma, g_in)


@pytest.mark.liggghts
def test_liggghts_restitution_matches_exact(tmp_path):
    # CI's reduced sweep: 3 speeds over two decades at the default time step
    df = sweep(IN_BINARY, _material(), [0.05, 0.5, 5.0], tmp_path)
    assert np.all(np.abs(df["rel_err"]) <= RESTITUTION_TOLERANCE), df
    # the series misses the exact law by more than LIGGGHTS does at high speed (third-order terms)
    assert abs(df["eps_series"].iloc[-1] / df["eps_exact"].iloc[-1] - 1) > 10 * abs(df["rel_err"].iloc[-1])


@pytest.mark.liggghts
def test_oblique_impact_gives_head_on_restitution(tmp_path):
    # An oblique collision of frictionless spheres of finite stiffness differs from a head-on one by a
    # geometric term ~ (v_t/g)^2 xi_max/sigma (the contact normal turns during the contact). It must
    # vanish in the hard-sphere limit: the relative gap shrinks like xi_max ~ Y^(-2/5).
    gaps = []
    for Y in (1e9, 1e11):
        m = _material(Y)
        head_on = run_binary(IN_BINARY, m, 1.0, tmp_path / f"h{Y:g}")[0]
        oblique = run_binary(IN_BINARY, m, 1.0, tmp_path / f"o{Y:g}", offset=0.5)[0]
        xi_max = (1.25 * m.effective_mass / m.rho_hertz) ** 0.4
        gaps.append(oblique / head_on - 1)
        assert abs(gaps[-1]) < (0.5**2 / 0.75) * xi_max / m.diameter
    assert gaps[1] / gaps[0] == pytest.approx(100**-0.4, rel=0.1)


@pytest.mark.fault("interruptions")
def test_a_killed_liggghts_says_which_signal(tmp_path, monkeypatch, logged):
    fake = tmp_path / "bin" / "liggghts"
    fake.parent.mkdir()
    fake.write_text("#!/bin/sh\necho started\necho about to die >&2\nkill -9 $$\n")
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{fake.parent}:{os.environ['PATH']}")
    logged.clear()
    with pytest.raises(EngineError, match=r"killed by signal SIGKILL \(9\)"):
        run_engine(IN_BINARY, {}, tmp_path / "run")
    assert "started" in logged() and "about to die" in logged()  # stdout and stderr reach the log


@pytest.mark.liggghts
def test_an_mpi_launch_failure_quotes_mpirun(tmp_path):
    with pytest.raises(EngineError, match="exited with code .*slots"):
        run_engine(IN_BINARY, {}, tmp_path, mpi="mpirun", tasks=64)


@pytest.mark.liggghts
def test_constant_restitution_contact_is_constant_and_as_asked_over_the_contacts_phases(tmp_path):
    # LIGGGHTS model hertz with coefficientRestitution: one epsilon at every impact speed (to the 1e-3 of the
    # viscoelastic check); averaged over the phase in a step at which the contact begins, 2.9e-5 above the
    # requested 0.9 at 50 steps per collision (measured), while a contact that begins on a step is 6.1e-4 above
    from hcs_pipeline.engine.restitution_sweep import constant_restitution_sweep

    m = Material(1e9, 0.3, 2500.0, 1e-3)
    df = constant_restitution_sweep(IN_BINARY, m, 0.9, [0.05, 0.5, 5.0], tmp_path)
    assert df["spread"].abs().max() <= 1e-5
    assert df["eps_liggghts"].mean() == pytest.approx(0.9, rel=1e-4)
    on_a_step = run_binary(IN_BINARY, m, 0.5, tmp_path / "on_a_step", epsilon=0.9)[0]
    assert on_a_step > 0.9 * (1 + 4e-4)


@pytest.mark.liggghts
def test_liggghts_oblique_impacts_converge_to_the_theorys_finite_duration_collision(tmp_path):
    # theory.collision.oblique_restitution (the turning normal's centrifugal push) is the integrated
    # force law's dt -> 0 limit: at 800 steps per collision LIGGGHTS gives it to 1e-4 (measured: 4e-5
    # head-on, 8e-5 at b = 0.8); at the studies' 50 steps it is 1e-3 off (the per-contact time-step bias)
    m = _material()
    for b in (0.5, 0.8):
        found = run_binary(IN_BINARY, m, 1.0, tmp_path / f"b{b}", offset=b, steps_per_collision=800)[0]
        expected = oblique_restitution(1.0, b / math.sqrt(1 - b * b), m)
        assert found == pytest.approx(expected, rel=1e-4)
        assert expected > epsilon_exact(1.0, m) * (1 + 5e-4)  # the effect (8e-4 at b = 0.5) is 5-30 times that


@pytest.mark.liggghts
def test_liggghts_constant_restitution_impacts_converge_to_the_theorys_finite_duration_collision(tmp_path):
    # theory.collision.oblique_restitution with epsilon (model hertz's Tsuji damping and the turning normal)
    # is LIGGGHTS's dt -> 0 limit: at 800 steps per collision, measured 3.0e-5 (0.9) and -1.4e-5 (0.7) off
    # head-on, 6e-6 and 1.3e-5 at b = 0.5 and 0.8; at the studies' 50 steps head-on 6.1e-4 and 3.4e-3 above
    m = Material(1e9, 0.3, 2500.0, 1e-3)
    for e in (0.9, 0.7):
        found = run_binary(IN_BINARY, m, 1.0, tmp_path / f"e{e}", steps_per_collision=800, epsilon=e)[0]
        assert found == pytest.approx(e, rel=5e-5)
    for b in (0.5, 0.8):
        found = run_binary(IN_BINARY, m, 1.0, tmp_path / f"b{b}", offset=b, steps_per_collision=800, epsilon=0.9)[0]
        expected = oblique_restitution(1.0, b / math.sqrt(1 - b * b), m, epsilon=0.9)
        assert found == pytest.approx(expected, rel=5e-5)
        assert expected > 0.9 * (1 + 2.5e-4)  # the effect (2.8e-4 at b = 0.5, 1.5e-3 at 0.8) beyond the tolerance
