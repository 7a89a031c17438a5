"""LIGGGHTS parameters of the viscoelastic contact and the time step chosen from the contact physics.

``hertz/stiffness`` computes F_n = kn sqrt(R* xi) xi - gamman M* sqrt(R* xi) dxi/dt.  It equals the
paper's viscoelastic force rho_H (xi^{3/2} + (3/2) A xi^{1/2} dxi/dt), rho_H = (2/3) Y sqrt(R*)/(1-nu^2),
when kn = (2/3) Y/(1-nu^2) and gamman = (3/2) A kn / M*.
"""

from dataclasses import dataclass
from math import pi, sqrt

from theory import Material, hertz_contact_time

from .restitution import VISCOELASTIC

__all__ = [
    "ContactParameters",
    "contact_parameters",
    "time_step",
    "rayleigh_time",
    "liggghts_density",
    "dimension_variables",
    "contact_variables",
    "elastic_energy",
    "head_on_overlap",
    "MIN_STEPS_PER_COLLISION",
    "RAYLEIGH_FRACTION",
    "HERTZ_FRACTION",
]

#: The time step must resolve a collision with at least this many steps (dt <= t_col/10).
MIN_STEPS_PER_COLLISION = 10
#: LIGGGHTS's own guard (fix check/timestep/gran in contact_model.in, every 1000 steps) stops a run
#: whose dt exceeds these fractions of the Rayleigh time and of its Hertz-time estimate.
RAYLEIGH_FRACTION = 0.2
HERTZ_FRACTION = 0.1


@dataclass(frozen=True)
class ContactParameters:
    kn: float  # [Pa]
    gamman: float  # [1/(m s)]
    youngs: float  # [Pa]
    poisson: float

    def liggghts_variables(self):
        return {"kn": self.kn, "gamman": self.gamman, "youngs": self.youngs, "poisson": self.poisson}


def contact_parameters(material: Material) -> ContactParameters:
    """kn and gamman of ``hertz/stiffness`` that reproduce the viscoelastic force law of ``material``."""
    kn = 2 / 3 * material.youngs_modulus / (1 - material.poisson_ratio**2)
    gamman = 1.5 * material.A * kn / material.effective_mass
    return ContactParameters(kn, gamman, material.youngs_modulus, material.poisson_ratio)


def time_step(material: Material, g_max, steps_per_collision=50):
    """dt = t_col(g_max) / steps_per_collision, t_col the Hertz time at the fastest expected impact [s].

    Refuses fewer than ``MIN_STEPS_PER_COLLISION`` steps per collision.
    """
    if (
        isinstance(steps_per_collision, bool)
        or not isinstance(steps_per_collision, (int, float))
        or not steps_per_collision >= MIN_STEPS_PER_COLLISION
    ):
        raise ValueError(
            f"steps_per_collision (n_dt) must be a number >= {MIN_STEPS_PER_COLLISION}, got {steps_per_collision!r}"
        )
    return hertz_contact_time(g_max, material) / steps_per_collision


def head_on_overlap(material: Material, g):
    """Largest overlap of an elastic head-on impact at speed ``g`` [m]: (5 M* g^2 / (4 rho_H))^(2/5),
    where the impact's kinetic energy M* g^2 / 2 is all in :func:`elastic_energy`."""
    return (1.25 * material.effective_mass * g**2 / material.rho_hertz) ** 0.4


def elastic_energy(material: Material, overlap_moment):
    """Elastic energy of contacts whose overlaps xi give ``overlap_moment`` = sum xi^{5/2} [J].

    Both contact models have the elastic force rho_H xi^{3/2} (hertz/stiffness: kn sqrt(R*) xi^{3/2};
    model hertz: (4/3) Y* sqrt(R*) xi^{3/2}, the same for equal spheres), whose potential is
    (2/5) rho_H xi^{5/2}.
    """
    return 0.4 * material.rho_hertz * overlap_moment


def rayleigh_time(material: Material):
    """Rayleigh time as LIGGGHTS's fix check/timestep/gran computes it [s].

    pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)).  With dt = t_col(g_max)/n_dt
    the guard needs n_dt >= t_col(g_max) / (RAYLEIGH_FRACTION t_R): 13.5 for the default material
    (checked against LIGGGHTS: n_dt = 13 stops at 20.8 % of the Rayleigh time, 14 runs).
    """
    shear = material.youngs_modulus / (2 * (1 + material.poisson_ratio))
    return pi * material.radius * sqrt(material.density / shear) / (0.1631 * material.poisson_ratio + 0.8766)


def contact_variables(material: Material, dim=3, restitution=VISCOELASTIC):
    """Every -var of the contact in ``dim`` dimensions: the viscoelastic law (contact_model.in) or the
    constant-restitution control (contact_constant.in), as ``restitution`` says."""
    return {
        **contact_parameters(material).liggghts_variables(),
        **dimension_variables(material, dim),
        **restitution.liggghts_variables(),
    }


def liggghts_density(material: Material, dim=3):
    """The per-atom density to give LIGGGHTS [kg/m^3]: in 2D it takes a particle's mass as density x pi r^2,
    so the quasi-2D spheres of the paper (spheres confined to a plane) need (4/3) r rho."""
    return material.density if dim == 3 else 4 / 3 * material.radius * material.density


def dimension_variables(material: Material, dim=3):
    """-var values for the dimension, and the guard's limits for LIGGGHTS's density convention.

    fix check/timestep/gran estimates the Rayleigh time ~ sqrt(density) and the Hertz time
    ~ mass^(2/5) from the per-atom density; with the 2D density of :func:`liggghts_density` its limits
    are rescaled by the same factors, so that the guard tests the physical sphere.
    """
    ratio = material.density / liggghts_density(material, dim)
    return {
        "dimension": dim,
        "rayleigh_fraction": RAYLEIGH_FRACTION * sqrt(ratio),
        "hertz_fraction": HERTZ_FRACTION * ratio**0.4,
    }
