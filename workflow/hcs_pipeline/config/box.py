"""The periodic box of a case: its edge, the cells it must hold, and its critical size (the linear-stability
estimate beyond which the shear mode grows)."""

import math

import numpy as np

from theory.hcs import constant_restitution_variants, hcs_reduced
from theory.transport import eta0

#: Random sequential insertion jams at phi ~ 0.38; above 0.3 it slows down sharply.
MAX_PACKING_FRACTION = 0.3

#: The periodic box must hold at least this many diameters (neighbour cells of the insertion and of LIGGGHTS).
MIN_CELLS = 3


def box_length(n_particles, diameter, packing_fraction, dim=3):
    """Edge of the cube (square, in 2D) holding ``n_particles`` spheres at ``packing_fraction`` [m].

    In 2D the packing fraction is the area fraction of the spheres' cross-sections, n pi sigma^2 / 4.
    """
    volume = math.pi * diameter**3 / 6 if dim == 3 else math.pi * diameter**2 / 4
    return (n_particles * volume / packing_fraction) ** (1 / dim)


def check_packing_fraction(packing_fraction):
    if not 0 < packing_fraction <= MAX_PACKING_FRACTION:
        raise ValueError(
            f"packing_fraction must lie in (0, {MAX_PACKING_FRACTION}] (random insertion "
            f"cannot reach denser states), got {packing_fraction!r}"
        )


def critical_size(setup):
    """Linear-stability estimate of the box edge beyond which the shear mode of the homogeneous cooling
    state grows, at t = 0 (the viscoelastic gas becomes more elastic as it cools, so later it is stabler).

    A transverse velocity mode decays at the rate eta k^2 / rho while the thermal speed decays at zeta/2
    (dT/dt = -zeta T); the mode grows relative to it for k below k_c = sqrt(zeta rho / (2 eta)), so for
    boxes L > 2 pi / k_c.  eta: the dilute elastic viscosity (theory.transport.eta0; Enskog's density
    corrections raise it, so dense boxes are estimated on the unstable side); zeta(0) from the theory's
    T(t) (sonine_exact, or Haff for a constant-restitution gas) over the first 0.01 tau_c(0).
    """
    s = np.array([0.0, 0.01])
    if setup.restitution.constant:
        epsilon = setup.restitution.epsilon
        T = constant_restitution_variants(epsilon, s, dim=setup.dimension)["T_over_T0_haff"].to_numpy()
    else:
        T = hcs_reduced(setup.delta, s, "sonine_exact", dim=setup.dimension)["T_over_T0"].to_numpy()
    zeta = -math.log(T[1]) / (s[1] * setup.tauc0)
    if not zeta > 0:
        return math.inf  # a gas that does not cool has no instability of its cooling
    rho = setup.n * setup.material.mass
    return 2 * math.pi * math.sqrt(2 * float(eta0(setup.T0, setup.material, setup.dimension)) / (rho * zeta))
