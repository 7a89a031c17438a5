"""Kinetic theory of granular gases of viscoelastic particles.

An implementation of N. V. Brilliantov and T. Pöschel, "Hydrodynamics and
transport coefficients for granular gases", Phys. Rev. E 67, 061304 (2003),
doi:10.1103/PhysRevE.67.061304: the impact-speed dependent restitution
coefficient, the homogeneous cooling state (numerical, adiabatic and linear
theory) and the Navier-Stokes transport coefficients in 3D and 2D; and, beyond
the paper, the same moment equations without the expansion in delta' and a DSMC
of the Boltzmann equation, to say which approximation fails where.

Equation labels (``Eq. label``) refer to the paper's LaTeX source;
``theory/EQUATIONS.md`` lists each label with its number in the paper and the
functions that use it.

Modules
-------
collision     material constants, restitution coefficient, collision times, delta
coefficients  C1, omega0, omega1, omega2, q0, a21, a22 and Table I, from closed forms
moments       collision moments mu2, mu4 (Eqs. mu2A, eq:A)
structure     contact value of the pair correlation, packing fraction, mean free time
hcs           homogeneous cooling state T(t), a2(t) (and a3), every variant (REGISTRY)
transport     eta, kappa, mu, zeta; Enskog's viscosity factor of a dense gas
printed       the paper's printed decimals, for comparison
derivation    every coefficient re-derived from its defining integrals (needs sympy)
laws          restitution laws (exact, series, constant) of x = delta' g^(1/5)
collision_quadrature  mu2, mu4, mu6 by quadrature, without the delta' expansion
transport_quadrature  first-Sonine eta, kappa, mu for any restitution law, without the delta' expansion
chapman_enskog  the exact Boltzmann eta, kappa of elastic hard spheres and disks (Sonine expansion converged)
sonine        Sonine coefficients from moments, velocity samples with a given a2
dsmc          DSMC of the homogeneous Boltzmann-Enskog equation
dsmc_kernels  the numba kernels both DSMCs share (random stream, candidates, collisions)
dsmc_space    DSMC resolved in one space dimension: transport coefficients from decaying modes
stress_relaxation  the homogeneous DSMC's viscosity from the regression of an imposed stress (no space)
dsmc_box      DSMC in a periodic box: the hydrodynamic fluctuations of a cooling Boltzmann gas
fourier_shells  the Fourier shells of a periodic box's momentum, and their excess over equipartition
hydrodynamics linear fluctuating hydrodynamics of the cooling gas: stability, critical sizes, fluctuations
contact_lines the viscoelastic contact's LIGGGHTS and LAMMPS lines for a user's own simulation
statistics    standard error of a seed mean, weighted least squares

The discrepancies found in the paper are listed in ``theory/ERRATA.md``.
All quantities are SI; temperature is an energy (k_B = 1).
"""

from .coefficients import table
from .collision import (
    Material,
    collision_duration_exact,
    delta,
    delta_prime,
    delta_prime_reduced,
    dissipation_for_delta,
    epsilon_exact,
    epsilon_series,
    hertz_contact_time,
    temperature_from_thermal_speed,
    thermal_speed,
)
from .hcs import a2_adiabatic, hcs_reduced, homogeneous_cooling, tau0
from .moments import mu2, mu4
from .structure import contact_value, mean_free_time
from .transport import cooling_coefficient, eta0, kappa0, mu_coefficient, thermal_conductivity, viscosity

__all__ = [
    "table",
    "Material",
    "collision_duration_exact",
    "delta",
    "delta_prime",
    "delta_prime_reduced",
    "dissipation_for_delta",
    "epsilon_exact",
    "epsilon_series",
    "hertz_contact_time",
    "temperature_from_thermal_speed",
    "thermal_speed",
    "a2_adiabatic",
    "mean_free_time",
    "contact_value",
    "homogeneous_cooling",
    "hcs_reduced",
    "tau0",
    "mu2",
    "mu4",
    "cooling_coefficient",
    "eta0",
    "kappa0",
    "mu_coefficient",
    "thermal_conductivity",
    "viscosity",
]
