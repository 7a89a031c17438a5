r"""The viscoelastic contact for a user's own DEM simulation: the lines of LIGGGHTS and of LAMMPS.

The paper's force between two spheres, :math:`F = \rho_H(\xi^{3/2} + \tfrac32 A\xi^{1/2}\dot\xi)` with
:math:`\rho_H = \frac23\frac{Y}{1-\nu^2}\sqrt{R^*}` (Brilliantov et al., Phys. Rev. E 53, 5382 (1996); its
restitution is the paper's Eq. ``epsilon``), is in both engines a Hertz spring
:math:`k_n\sqrt{R^*\xi}\,\xi` and a damping :math:`\gamma\,M^*\sqrt{R^*\xi}\,\dot\xi`, with

.. math:: k_n = \frac23\frac{Y}{1-\nu^2}, \qquad \gamma = \frac{3}{2}\frac{A k_n}{M^*}:

LIGGGHTS's ``model hertz/stiffness`` takes :math:`k_n` and ``gamman`` = :math:`\gamma`; LAMMPS's
``pair_style granular`` with ``hertz/material`` takes Y and ν (its stiffness :math:`\frac43 E^*`,
:math:`E^* = Y/(2(1-\nu^2))` for equal spheres, is :math:`k_n`) and, with ``damping viscoelastic``, the
damping :math:`\eta_{n0} = \gamma` (LAMMPS multiplies it by the contact radius :math:`\sqrt{R^*\xi}` and
:math:`M^*`).  No tangential force: the theory is for smooth spheres.

A follows from the material and one of: A itself, the paper's δ at a thermal speed (Eq. ``deltaprime``),
or one restitution coefficient measured at one impact speed (the exact law, :func:`dissipation_for_restitution`).
"""

import math

import scipy  # its submodules load when first used: SciPy costs only the jobs that need it

from ._checks import open_interval, positive
from .collision import B_MAX, epsilon_exact, hertz_contact_time

__all__ = [
    "contact_constants",
    "tsuji_argument",
    "dissipation_for_restitution",
    "liggghts_lines",
    "lammps_lines",
    "time_step",
    "describe",
]


def contact_constants(material):
    """(k_n [Pa], gamma [1/(m s)]) of the module docstring: LIGGGHTS's kn and gamman, LAMMPS's eta_n0."""
    kn = 2 / 3 * material.youngs_modulus / (1 - material.poisson_ratio**2)
    return kn, 1.5 * material.A * kn / material.effective_mass


#: LAMMPS's ``damping tsuji`` turns its restitution argument c into the damping prefactor
#: alpha(c) = sum_k TSUJI[k] c^k (pair_granular.cpp; Tsuji et al., Powder Technol. 71, 239 (1992)).
TSUJI = (1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218)


def tsuji_argument(epsilon):
    """The argument c of LAMMPS's ``hertz/material ... damping tsuji`` that gives LIGGGHTS's ``model hertz`` at
    restitution ``epsilon`` (the project's constant-restitution control) the same damping force.

    LIGGGHTS damps with 2 sqrt(5/6) |beta| sqrt(2 E* a M*), beta = ln e / sqrt(ln^2 e + pi^2), a = sqrt(R* xi);
    LAMMPS with alpha(c) sqrt((4/3) E* a M*).  They are equal when alpha(c) = sqrt(5) |beta|.  alpha falls
    monotonically from 1.27 at c = 0 to 3e-4 at c = 1, so c is its root there."""
    epsilon = open_interval("epsilon", epsilon, 0.0, 1.0)
    wanted = math.sqrt(5) * abs(math.log(epsilon)) / math.hypot(math.log(epsilon), math.pi)

    def alpha(c):
        return sum(a * c**k for k, a in enumerate(TSUJI))

    if not alpha(1.0) < wanted < alpha(0.0):
        raise ValueError(f"epsilon = {epsilon!r}: LAMMPS's tsuji damping cannot give LIGGGHTS's damping")
    return scipy.optimize.brentq(lambda c: alpha(c) - wanted, 0.0, 1.0, xtol=1e-15)


def dissipation_for_restitution(material, epsilon, speed):
    """The constant A [s] with which the exact viscoelastic law gives restitution ``epsilon`` at the normal
    impact speed ``speed`` [m/s] (the A in ``material`` is ignored)."""
    epsilon = open_interval("epsilon", epsilon, 0.0, 1.0)
    speed = positive("speed", speed)
    unit = (material.rho_hertz / material.effective_mass) ** 0.4 * speed**0.2  # reduced damping per unit A
    b_max = B_MAX * 0.999
    if float(epsilon_exact(speed, material.with_A(b_max / unit))) > epsilon:
        raise ValueError(f"epsilon = {epsilon!r} at {speed!r} m/s is below what the viscoelastic model reaches (2e-4)")
    x = scipy.optimize.brentq(
        lambda b: float(epsilon_exact(speed, material.with_A(b / unit))) - epsilon, 1e-12, b_max, xtol=1e-15
    )
    return x / unit


def time_step(material, speed_max, steps_per_collision=50):
    """The project's time step: the Hertz contact time at the fastest expected impact over the steps per
    collision (config.contact.time_step uses the same)."""
    return hertz_contact_time(positive("speed_max", speed_max), material) / positive(
        "steps_per_collision", steps_per_collision
    )


def _number(x):
    return repr(float(x))


def liggghts_lines(material):
    """LIGGGHTS-PUBLIC 3.8 commands of the contact (after the box exists; one atom type; atom_style granular,
    ``communicate single vel yes`` and ``newton off`` as LIGGGHTS's granular styles need)."""
    kn, gamma = contact_constants(material)
    return [
        f"fix m_kn all property/global kn peratomtypepair 1 {_number(kn)}",
        "fix m_kt all property/global kt peratomtypepair 1 0.0",
        f"fix m_gn all property/global gamman peratomtypepair 1 {_number(gamma)}",
        "fix m_gt all property/global gammat peratomtypepair 1 0.0",
        f"fix m_Y all property/global youngsModulus peratomtype {_number(material.youngs_modulus)}",
        f"fix m_nu all property/global poissonsRatio peratomtype {_number(material.poisson_ratio)}",
        "fix m_mu all property/global coefficientFriction peratomtypepair 1 0.0",
        "pair_style gran model hertz/stiffness tangential no_history limitForce off tangential_damping off",
        "pair_coeff * *",
    ]


def lammps_lines(material):
    """LAMMPS commands of the contact (atom_style sphere and ``comm_modify vel yes``, as pair granular needs)."""
    _, gamma = contact_constants(material)
    normal = f"hertz/material {_number(material.youngs_modulus)} {_number(gamma)} {_number(material.poisson_ratio)}"
    return ["pair_style granular", f"pair_coeff * * {normal} tangential linear_nohistory 0.0 0.0 damping viscoelastic"]


def describe(material, speeds, speed_max, steps_per_collision=50):
    """The lines of both engines, the time step and epsilon(g) at ``speeds``, as text."""
    rows = [f"  g = {g:.4g} m/s: epsilon = {float(epsilon_exact(g, material)):.6f}" for g in speeds]
    dt = time_step(material, speed_max, steps_per_collision)
    return "\n".join(
        [
            f"# viscoelastic contact: Y = {material.youngs_modulus:.6g} Pa, nu = {material.poisson_ratio:.6g}, "
            f"density = {material.density:.6g} kg/m^3, diameter = {material.diameter:.6g} m, A = {material.A:.6g} s",
            "# LIGGGHTS-PUBLIC 3.8 (atom_style granular, communicate single vel yes, newton off):",
            *liggghts_lines(material),
            "# LAMMPS (atom_style sphere, comm_modify vel yes):",
            *lammps_lines(material),
            f"# time step: {dt:.6g} s = the contact time at {speed_max:.6g} m/s / {steps_per_collision:g}",
            "# restitution (exact law):",
            *(f"#{row}" for row in rows),
        ]
    )
