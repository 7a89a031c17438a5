"""The box DSMC: the DEM's shell estimator, the collision frequency, equipartition of the elastic gas, and the
1/N scaling of its fluctuation energies (each with its errors over independent seeds)."""

import numpy as np
import pytest

from theory import dsmc_box, hydrodynamics
from theory.fourier_shells import SHELLS, component_excess, shell_sums
from theory.laws import ConstantLaw, ExactLaw
from theory.statistics import standard_error

from cores import on_cores

BOX = hydrodynamics.box_edge(1200, 0.05, 3)  # the default study's delta03 box


def test_the_kernel_reduces_the_shells_as_the_dem_estimator_does():
    rng = np.random.default_rng(3)
    for dim in (3, 2):
        x, v = rng.uniform(0, BOX, (500, dim)), rng.normal(size=(500, dim))
        vectors, shell_of = dsmc_box._wave_vectors(dim, BOX)
        kernel = dsmc_box._shell_sums(x, v, vectors, shell_of, len(SHELLS))
        reference = shell_sums(x, v, BOX)
        for index, s in enumerate(SHELLS):
            assert kernel[index] == pytest.approx((reference[f"shell{s}_all"], reference[f"shell{s}_long"]), rel=1e-10)


def _excess(law, particles, seeds, t_max, delta=0.0, start=0.0, **kw):
    """Per seed, the time mean of each shell's excess per component after ``start``."""
    return on_cores(_excess_of_seed, [(law, particles, seed, t_max, delta, start, kw) for seed in seeds])


def _excess_of_seed(law, particles, seed, t_max, delta, start, kw):
    run = dsmc_box.run(BOX, particles, seed, law, t_max, delta=delta, **kw)
    x = component_excess(run.samples, particles, 3)
    return x[x["t_over_tauc0"] > start].drop(columns="t_over_tauc0").mean()


def test_the_elastic_gas_collides_once_per_particle_per_mean_free_time():
    run = dsmc_box.run(BOX, 20000, 99, ConstantLaw(1.0), 4.0, cells_per_mfp=1.5)
    assert run.collisions / (20000 * 4.0) == pytest.approx(0.5, rel=0.01)  # two partners per collision


@pytest.mark.slow
def test_the_elastic_gas_keeps_every_shell_at_equipartition():
    """Elastic spheres (L / l0 = 12.7, 17^3 cells, 4 particles per cell, 16 seeds over 20 tau_c): the eight
    shell excesses (transverse and longitudinal, shells 1-4), each a z-score over the seeds, have a sum of
    squares below the chi-square(8) quantile 0.999, 26.1: equipartition, every shell at once.  Measured: 9.45
    (the largest |z| 2.27, shell 1 transverse); with 8 seeds, 19.7."""
    rows = _excess(ConstantLaw(1.0), 20000, range(1, 17), 20.0, cells_per_mfp=1.5)
    z = {}
    for column in rows[0].index:
        values = np.array([row[column] for row in rows])
        z[column] = values.mean() / standard_error(values)
    assert sum(v * v for v in z.values()) < 26.1, z


@pytest.mark.slow
def test_the_cooling_gas_excess_per_component_does_not_depend_on_the_simulated_particles():
    """delta = 0.3 in the delta03 box: the shells' excess per component over 10-40 tau_c at N' = 20000 and
    40000 (8 seeds each) agree within 3 standard errors of their difference, so the fluctuation energies
    scale as 1/N' (dsmc_box.scaled_flow); and the excess is resolved (above 4 standard errors).  Measured:
    shell 1 0.88 +- 0.18 and 1.29 +- 0.16 (z = -1.7), shell 2 0.51 +- 0.10 and 0.50 +- 0.11 (z = +0.1); with
    16 seeds each, 1.35 +- 0.22 and 1.40 +- 0.20, 0.54 +- 0.06 and 0.57 +- 0.08 (shell 4: 0.21 +- 0.05 and
    0.37 +- 0.05, z = -2.2, so 4 particles per cell may bias the shortest waves)."""
    seeds = range(1, 9)
    small = _excess(ExactLaw(), 20000, seeds, 40.0, 0.3, start=10.0, cells_per_mfp=1.5)
    large = _excess(ExactLaw(), 40000, [s + 100 for s in seeds], 40.0, 0.3, start=10.0, cells_per_mfp=1.5)
    for column in ("x1_transverse", "x2_transverse"):
        a, b = np.array([r[column] for r in small]), np.array([r[column] for r in large])
        difference, error = a.mean() - b.mean(), np.hypot(standard_error(a), standard_error(b))
        assert abs(difference) < 3 * error, (column, a.mean(), b.mean(), error)
        assert a.mean() > 4 * standard_error(a)


def test_the_scaled_flow_is_the_shells_energy_times_the_particle_ratio():
    run = dsmc_box.run(BOX, 20000, 5, ExactLaw(), 2.0, delta=0.3, cells_per_mfp=1.5)
    flow = dsmc_box.scaled_flow(run.samples, 20000, 1200, 3)
    x = component_excess(run.samples, 20000, 3)
    # shell 1: 3 modes, 2 transverse components, over the kinetic energy 3 N / 2 (in units of T/m)
    assert flow["flow1_transverse"].to_numpy() == pytest.approx(2 / (3 * 1200) * 3 * 2 * x["x1_transverse"].to_numpy())


def test_too_few_particles_per_cell_are_refused_by_name():
    with pytest.raises(ValueError, match="at least 4 per cell"):
        dsmc_box.run(BOX, 1200, 1, ConstantLaw(1.0), 1.0)
    with pytest.raises(ValueError, match="box"):
        dsmc_box.run(-1.0, 1200, 1, ConstantLaw(1.0), 1.0)
