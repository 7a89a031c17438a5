"""The contact's physics the set-up depends on: the time step chosen from the Hertz collision time,
LIGGGHTS's Rayleigh guard, the overlap and the elastic energy of a contact."""

from math import pi, sqrt

from theory import Material, hertz_contact_time

#: The time step must resolve a collision with at least this many steps (dt <= t_col/10).
MIN_STEPS_PER_COLLISION = 10

#: LIGGGHTS's own guard (fix check/timestep/gran in contact_model.in, every 1000 steps) stops a run
#: whose dt exceeds these fractions of the Rayleigh time and of its Hertz-time estimate.
RAYLEIGH_FRACTION = 0.2

HERTZ_FRACTION = 0.1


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
