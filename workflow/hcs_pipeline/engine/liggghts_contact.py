"""LIGGGHTS parameters of the viscoelastic contact (the time step and the guard's limits: config.contact).

``hertz/stiffness`` computes F_n = kn sqrt(R* xi) xi - gamman M* sqrt(R* xi) dxi/dt.  It equals the
paper's viscoelastic force rho_H (xi^{3/2} + (3/2) A xi^{1/2} dxi/dt), rho_H = (2/3) Y sqrt(R*)/(1-nu^2),
when kn = (2/3) Y/(1-nu^2) and gamman = (3/2) A kn / M*.
"""

from dataclasses import dataclass
from math import sqrt

from theory import Material
from theory.contact_lines import contact_constants

from ..config.contact import HERTZ_FRACTION, RAYLEIGH_FRACTION
from ..config.restitution import VISCOELASTIC

__all__ = ["ContactParameters", "contact_parameters", "liggghts_density", "dimension_variables", "contact_variables"]


@dataclass(frozen=True)
class ContactParameters:
    kn: float  # [Pa]
    gamman: float  # [1/(m s)]
    youngs: float  # [Pa]
    poisson: float

    def engine_variables(self):
        """The -var values of the contact: LIGGGHTS's deck takes kn and gamman, LAMMPS's youngs, poisson and
        gamman (as eta_n0)."""
        return {"kn": self.kn, "gamman": self.gamman, "youngs": self.youngs, "poisson": self.poisson}


def contact_parameters(material: Material) -> ContactParameters:
    """kn and gamman of ``hertz/stiffness`` that reproduce the viscoelastic force law of ``material``
    (theory.contact_lines.contact_constants)."""
    kn, gamman = contact_constants(material)
    return ContactParameters(kn, gamman, material.youngs_modulus, material.poisson_ratio)


def contact_variables(material: Material, dim=3, restitution=VISCOELASTIC):
    """Every -var of the contact in ``dim`` dimensions: the viscoelastic law (contact_model.in) or the
    constant-restitution control (contact_constant.in), as ``restitution`` says."""
    return {
        **contact_parameters(material).engine_variables(),
        **dimension_variables(material, dim),
        **restitution.engine_variables(),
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
