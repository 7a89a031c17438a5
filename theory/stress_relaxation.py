r"""The homogeneous DSMC's own viscosity, measured without space: the regression of an imposed stress.

An elastic gas sheared in velocity space, :math:`v_x \to c_x + \epsilon c_y`, :math:`v_y \to c_y + \epsilon c_x`
(then scaled back to its energy), carries :math:`f_M(1 + 2\epsilon c_xc_y\,m/T)` to first order: the state
from which a Green–Kubo integral starts.  Collisions alone relax its stress :math:`P_{xy}(t)`, and by
Onsager's regression

.. math:: \int_0^\infty \frac{P_{xy}(t)}{P_{xy}(0)}\,dt = \frac{\eta}{nT},

η of the linearised Boltzmann equation: the Chapman–Enskog exact value (:mod:`theory.chapman_enskog`), not the
first Sonine :math:`\eta_0`, which is the initial decay rate alone (:math:`-d\ln P_{xy}/dt = nT/\eta_0` at
t = 0).  So the check of the collision kernel against the exact viscosity needs no shear wave, no cells and no
streaming step (the homogeneous scheme is exact for any step, :mod:`theory.dsmc`).  Two runs from the same
sample, at +ε and −ε, are differenced: the sample's own thermal stress and the even orders in ε cancel.

Units of :mod:`theory.dsmc` (m = 1, :math:`v_T(0) = 1`, :math:`T_0 = 1/2`, time in :math:`\tau_c(0)`):
:math:`\eta/(nmv_T^2\tau_c) = \frac12\int P/P_0\,dt`, over :func:`theory.transport.elastic_units`'s
:math:`\eta_0` it is η/η0.
"""

import numpy as np

from ._checks import dimension, positive
from .dsmc import _advance, _reduce
from .dsmc_kernels import law_arguments, pair_rate_constant
from .laws import ConstantLaw
from .sonine import velocities
from .transport import elastic_units

__all__ = ["relaxation", "viscosity"]

#: The relaxation is followed this long (tau_c(0)): P_xy(t)/P_xy(0) has fallen below 1e-3 by then.
T_MAX = 8.0


def relaxation(dim, particles, seed, epsilon=0.1, t_max=T_MAX, sample=0.05):
    r"""The antisymmetric part of the stress, :math:`(P_{xy}^{+\epsilon} - P_{xy}^{-\epsilon})/2`, of an
    elastic gas sheared by ±ε in velocity space (module docstring), over its value at t = 0, every ``sample``
    :math:`\tau_c(0)` from 0 to ``t_max``.  Returns (t, ratio)."""
    dim = dimension(dim)
    epsilon, t_max, sample = (positive(n, x) for n, x in (("epsilon", epsilon), ("t_max", t_max), ("sample", sample)))
    rng = np.random.default_rng(seed)
    base = velocities(int(particles), 1.0, 0.5, rng, 0.0, dim)
    state = rng.integers(1, 2**63, size=4, dtype=np.uint64)
    code, eps_const, cheb = law_arguments(ConstantLaw(1.0))
    steps = int(round(t_max / sample))
    stresses = []
    for sign in (1.0, -1.0):
        v = base.copy()
        v[:, 0] += sign * epsilon * base[:, 1]
        v[:, 1] += sign * epsilon * base[:, 0]
        v *= np.sqrt((base**2).sum() / (v**2).sum())
        s = state.copy()  # the same stream for both: their noises part only as their collisions do
        counters = np.zeros(9)
        P = [float(v[:, 0] @ v[:, 1])]
        for _ in range(steps):
            _advance(v, sample, sample, pair_rate_constant(dim), _reduce(v)[4], code, eps_const, 0.0, cheb, counters, s)
            P.append(float(v[:, 0] @ v[:, 1]))
        stresses.append(np.array(P))
    P = 0.5 * (stresses[0] - stresses[1])
    return sample * np.arange(steps + 1), P / P[0]


def viscosity(dim, particles, seed, epsilon=0.1, t_max=T_MAX, sample=0.05):
    r"""η/η0 of one seed: the trapezoid integral of :func:`relaxation` times :math:`T_0/(m v_T(0)^2)` = 1/2, over
    the elastic first-Sonine :math:`\eta_0` (:func:`theory.transport.elastic_units`)."""
    t, ratio = relaxation(dim, particles, seed, epsilon, t_max, sample)
    return 0.5 * float(np.trapezoid(ratio, t)) / elastic_units(dim)[0]
