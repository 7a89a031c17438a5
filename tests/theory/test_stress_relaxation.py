"""The homogeneous DSMC's own viscosity (theory.stress_relaxation): an imposed stress relaxes by collisions alone,
and its integral is the exact Boltzmann viscosity of elastic hard spheres and disks, not the first Sonine one."""

import numpy as np
import pytest

from theory.chapman_enskog import exact_elastic
from theory.stress_relaxation import viscosity


@pytest.mark.slow
@pytest.mark.parametrize("dim", [3, 2])
def test_the_kernels_stress_relaxes_to_the_exact_boltzmann_viscosity(dim):
    # 8 seeds of 5e5 particles, epsilon 0.2: 3D 1.0169 +- 0.0031 (exact 1.01603), 2D 1.0274 +- 0.0029 (exact
    # 1.02197); with 1e6 particles at epsilon 0.1, 1.0146 +- 0.0031 and 1.0236 +- 0.0045. The first Sonine
    # value 1 lies 5-9 standard errors below, so the test tells the exact viscosity from it.
    values = [viscosity(dim, 500_000, seed, epsilon=0.2) for seed in range(1, 9)]
    mean, error = np.mean(values), np.std(values, ddof=1) / np.sqrt(len(values))
    assert abs(mean - exact_elastic("eta", dim)) < 3 * error, (mean, error)
    assert mean - 1.0 > 4 * error, (mean, error)
