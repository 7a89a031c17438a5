"""The contact lines for a user's own simulation: A from one measured restitution, and the printed LIGGGHTS and
LAMMPS lines run for one head-on binary collision, which must give the exact law's epsilon (and each other's)."""

import math
import shutil
import subprocess

import pytest

from theory.cli import main
from theory.collision import Material, epsilon_exact, hertz_contact_time
from theory.contact_lines import (
    TSUJI,
    contact_constants,
    dissipation_for_restitution,
    lammps_lines,
    liggghts_lines,
    tsuji_argument,
)

MATERIAL = Material(1e9, 0.3, 2500.0, 1e-3)
SPEED = 1.0  # m/s
#: Steps per collision of the binary runs.  The engines' epsilon minus the exact law's, measured with these
#: decks: -2.9e-6 at 1000 steps, -2.3e-6 at 2000, -1.1e-6 at 4000 (the contact's onset and end fall between
#: steps, an error of O(dt) that jitters with where they fall); so 4000 steps and a tolerance of 2e-6.  The two
#: engines, the same integrator with the same force, agree to 2e-16.
STEPS = 4000
TOLERANCE = 2e-6


def test_a_measured_restitution_gives_the_A_that_reproduces_it():
    A = dissipation_for_restitution(MATERIAL, 0.9, SPEED)
    assert float(epsilon_exact(SPEED, MATERIAL.with_A(A))) == pytest.approx(0.9, abs=1e-12)
    with pytest.raises(ValueError, match="below what the viscoelastic model reaches"):
        dissipation_for_restitution(MATERIAL, 1e-6, SPEED)
    with pytest.raises(ValueError, match="epsilon"):
        dissipation_for_restitution(MATERIAL, 1.2, SPEED)


def test_the_constants_are_the_papers_force_law():
    kn, gamma = contact_constants(MATERIAL.with_A(1e-7))
    assert kn * MATERIAL.effective_radius**0.5 == pytest.approx(MATERIAL.rho_hertz, rel=1e-12)
    assert gamma * MATERIAL.effective_mass == pytest.approx(1.5 * 1e-7 * kn, rel=1e-12)


def test_the_command_line_prints_both_engines_lines_in_one_call(capsys):
    argv = ["contact", "--youngs", "1e9", "--poisson", "0.3", "--density", "2500", "--diameter", "1e-3"]
    assert main([*argv, "--epsilon", "0.9", "--speed", "1"]) == 0
    out = capsys.readouterr().out
    assert "pair_style gran model hertz/stiffness" in out and "damping viscoelastic" in out
    assert "g = 1 m/s: epsilon = 0.900000" in out
    assert main([*argv, "--epsilon", "0.9"]) == 2
    assert "--epsilon and --speed go together" in capsys.readouterr().err
    assert main([*argv, "--A", "1e-7", "--delta", "0.1"]) == 2


#: One head-on collision; each engine's own first lines (its atom style and what its granular pair styles need).
_DECK = """units si
{header}
boundary f f f
region box block -0.004 0.004 -0.004 0.004 -0.004 0.004 units box
create_box 1 box
neighbor 1.0e-4 bin
neigh_modify delay 0
include contact.in
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 1 single {x} 0.0 0.0 units box
set atom * diameter {d} density {rho}
velocity all set 0.0 0.0 0.0 units box
set atom 2 vx -{g}
fix integrate all nve/sphere
timestep {dt}
run {steps}
variable u1 equal vx[1]
variable u2 equal vx[2]
print "${{u1}} ${{u2}}" file result.txt screen no
"""
_LIGGGHTS_HEADER = "atom_style granular\natom_modify map array\nnewton off\ncommunicate single vel yes"
_LAMMPS_HEADER = "atom_style sphere\natom_modify map array\ncomm_modify vel yes"


def _binary(command, header, lines, tmp_path):
    """epsilon of one head-on collision at SPEED run with the printed ``lines`` (15 printed digits)."""
    material = MATERIAL.with_A(dissipation_for_restitution(MATERIAL, 0.9, SPEED))
    dt = hertz_contact_time(SPEED, material) / STEPS
    gap = 1e-6
    steps = int(2 * STEPS + 2 * gap / (SPEED * dt))  # the approach across the gap, the contact, and as long again
    (tmp_path / "contact.in").write_text("\n".join(lines(material)) + "\n")
    (tmp_path / "in.binary").write_text(
        _DECK.format(
            header=header,
            x=repr(material.diameter + gap),
            d=repr(material.diameter),
            rho=repr(material.density),
            g=repr(SPEED),
            dt=repr(dt),
            steps=steps,
        )  # fmt: skip
    )
    done = subprocess.run([*command, "-in", "in.binary"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    u1, u2 = map(float, (tmp_path / "result.txt").read_text().split())
    return (u2 - u1) / SPEED, float(epsilon_exact(SPEED, material))


@pytest.mark.liggghts
def test_the_printed_liggghts_lines_give_the_exact_restitution(tmp_path):
    measured, exact = _binary(["liggghts", "-echo", "none", "-log", "none"], _LIGGGHTS_HEADER, liggghts_lines, tmp_path)
    assert measured == pytest.approx(exact, abs=TOLERANCE)


@pytest.mark.liggghts
@pytest.mark.lammps
def test_the_printed_lammps_lines_give_the_exact_restitution_and_liggghts_epsilon(tmp_path):
    if shutil.which("lmp") is None:
        pytest.fail("LAMMPS (lmp) is not installed: .ci/install installs the Debian package lammps")
    measured, exact = _binary(
        ["lmp", "-echo", "none", "-log", "none"], _LAMMPS_HEADER, lammps_lines, _folder(tmp_path / "lmp")
    )
    assert measured == pytest.approx(exact, abs=TOLERANCE)
    liggghts, _ = _binary(["liggghts", "-echo", "none", "-log", "none"], _LIGGGHTS_HEADER, liggghts_lines, tmp_path)
    assert measured == pytest.approx(liggghts, abs=1e-10)


def _folder(path):
    path.mkdir()
    return path


def test_the_tsuji_argument_gives_liggghts_hertz_damping():
    # alpha(c) = sqrt(5) |beta(e)|: LAMMPS's tsuji damping equals LIGGGHTS's model hertz at restitution e
    for e in (0.3, 0.7, 0.9, 0.99):
        c = tsuji_argument(e)
        beta = math.log(e) / math.hypot(math.log(e), math.pi)
        assert sum(a * c**k for k, a in enumerate(TSUJI)) == pytest.approx(math.sqrt(5) * abs(beta), rel=1e-12)
        assert 0 < c < 1
    with pytest.raises(ValueError, match="epsilon = 0.01"):
        tsuji_argument(0.01)  # stronger damping than alpha(0) = 1.27 can give
