"""DSMC of the homogeneous Boltzmann equation: exact bookkeeping, known limits, step and N independence."""

import math

import numba
import numpy as np
import pytest

from theory import dsmc
from theory.collision_quadrature import MomentTable
from theory.dsmc_kernels import poisson
from theory.hcs import _moment_ode
from theory.laws import ConstantLaw, ExactLaw, SeriesLaw


def _vne(eps, dim):
    # van Noije & Ernst (1998), first Sonine approximation of the HCS a2 for constant restitution
    return 16 * (1 - eps) * (1 - 2 * eps**2) / (9 + 24 * dim - eps * (41 - 8 * dim) + 30 * eps**2 * (1 - eps))


def _second_sonine(eps, s, dim):
    """T/T0, a2 of the moment equations with a2 and a3 and the exact constant-eps moments."""
    table = MomentTable(ConstantLaw(eps), 0.0, orders=(2, 4, 6), dim=dim)
    theta, a = _moment_ode(0.0, s, [0.0, 0.0], dim, lambda dp, a: table.moments(dp, *a))
    return theta, a[0]


def test_collision_rule_conserves_momentum_and_removes_the_normal_energy():
    e = np.array([0.6, 0.0, 0.8])
    v1, v2 = np.array([0.3, -1.0, -0.9]), np.array([-0.2, 0.5, 0.4])
    g = -(v1 - v2) @ e
    w1, w2 = dsmc.collide(v1, v2, e, 0.7)
    assert w1 + w2 == pytest.approx(v1 + v2, abs=1e-15)
    assert (w1 - w2) @ e == pytest.approx(0.7 * g, rel=1e-14)  # normal relative speed reversed, times eps
    loss = 0.5 * (v1 @ v1 + v2 @ v2 - w1 @ w1 - w2 @ w2)
    assert loss == pytest.approx(0.25 * (1 - 0.7**2) * g**2, rel=1e-13)  # (m/4)(1 - eps^2) g^2
    with pytest.raises(ValueError, match="not approaching"):
        dsmc.collide(v2, v1, e, 0.7)


@pytest.mark.parametrize("law", [ExactLaw(), SeriesLaw(), ConstantLaw(0.8)])
def test_energy_bookkeeping_is_exact(law):
    r = dsmc.run(0.3, 5.0, 5000, 3, law)
    assert r.energy_removed == pytest.approx(r.energy_lost, rel=1e-10)
    assert r.samples["momentum"].max() < 1e-12
    assert r.exceedances == 0 and r.clipped == 0 and r.max_acceptance < 1


@pytest.mark.parametrize("dim", [2, 3])
def test_elastic_gas_collision_frequency_and_maxwellian(dim):
    # a Maxwell gas at T0 collides once per tau_c(0) per particle (Eq. tau0 in 3D, its 2D analogue)
    r = dsmc.run(0.0, 20.0, 20000, 1, ConstantLaw(1.0), dim=dim)
    rate = r.samples["collisions_per_particle"].iloc[-1] / 20.0
    assert abs(rate - 1) < 4 / math.sqrt(r.collisions)
    assert np.allclose(r.samples["T_over_T0"], 1.0, rtol=1e-12)
    # a2 of 20000 velocities scatters by about sqrt(8/(d(d+2)N)) around 0
    assert np.max(np.abs(r.samples["a2"])) < 5 * math.sqrt(8 / (dim * (dim + 2) * 20000))


def test_elastic_relaxation_of_a2():
    r = dsmc.run(0.0, 6.0, 20000, 2, ConstantLaw(1.0), a2_0=0.3)
    a2 = r.samples.set_index("t_over_tauc0")["a2"]
    assert a2.iloc[0] == pytest.approx(0.3, abs=0.05)
    assert abs(a2.loc[6.0]) < 0.03


@pytest.mark.parametrize("dim, eps", [(3, 0.5), (2, 0.5), (3, 0.8)])
def test_constant_restitution_haff_law_and_a2_plateau(dim, eps):
    s = np.linspace(0.0, 20.0, 81)
    ens = dsmc.ensemble(0.0, 20.0, 50000, [1, 2, 3, 4], ConstantLaw(eps), dim=dim)
    theta2, a2_2 = _second_sonine(eps, s, dim)
    # Haff's law with the a2 correction: T/T0 = (1 + k mu2 s / d)^-2 with mu2 = sqrt(2 pi)(1-eps^2)(1 + 3a2/16)
    # in 3D and sqrt(pi/2)(1-eps^2)(1 + 3a2/16) in 2D (van Noije & Ernst 1998), at the VNE a2
    a_vne = _vne(eps, dim)
    k = math.sqrt(2 * math.pi) / (2 * math.pi ** (dim / 2) / math.gamma(dim / 2))
    mu2 = math.sqrt(2 * math.pi) * (1 - eps**2) * (1 + 3 * a_vne / 16) * (1 if dim == 3 else 0.5)
    haff = (1 + s * k * mu2 / dim) ** -2
    late = s >= 5
    T, T_err = ens["T_over_T0"].to_numpy(), ens["T_over_T0_err"].to_numpy()
    assert np.max(np.abs(T[late] / theta2[late] - 1)) < 0.003 + 4 * np.max(T_err[late] / T[late])
    assert np.max(np.abs(T[late] / haff[late] - 1)) < 0.01
    plateau = ens.loc[ens["t_over_tauc0"] >= 10, "a2"].mean()
    err = ens.loc[ens["t_over_tauc0"] >= 10, "a2_err"].mean()
    assert abs(plateau - a2_2[-1]) < 0.05 * abs(a2_2[-1]) + 4 * err  # second Sonine: a few %
    assert abs(plateau - a_vne) < 0.15 * abs(a_vne) + 4 * err  # first Sonine: up to ~10 %


def test_result_does_not_depend_on_the_step():
    # the scheme uniformises the N-particle jump process: exact for any step h; the error against h
    # is flat within the statistical error
    values = {}
    for h in (0.5, 0.05, 0.005):
        ens = dsmc.ensemble(0.2, 10.0, 20000, [1, 2, 3], ExactLaw(), sample_interval=10.0, step=h)
        values[h] = ens.iloc[-1]
    ref = values[0.005]
    for h in (0.5, 0.05):
        err = math.hypot(values[h]["T_over_T0_err"], ref["T_over_T0_err"])
        assert abs(values[h]["T_over_T0"] - ref["T_over_T0"]) < 4 * err


def test_finite_n_converges():
    # the N-particle process approaches the Boltzmann equation with O(1/N) corrections: at N = 200 the
    # gap to N = 20000 is visible, and it is small
    s = 10.0
    small = dsmc.ensemble(0.2, s, 200, range(1, 41), ExactLaw(), sample_interval=s).iloc[-1]
    large = dsmc.ensemble(0.2, s, 20000, range(1, 5), ExactLaw(), sample_interval=s).iloc[-1]
    assert abs(small["T_over_T0"] / large["T_over_T0"] - 1) < 0.02


def test_reproducible_from_seed_and_n():
    a = dsmc.run(0.1, 2.0, 1000, 7, ExactLaw()).samples
    b = dsmc.run(0.1, 2.0, 1000, 7, ExactLaw()).samples
    c = dsmc.run(0.1, 2.0, 1000, 8, ExactLaw()).samples
    assert a.equals(b) and not a.equals(c)


@pytest.mark.fault("theory input")
@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(particles=1), "particles must be an integer >= 2"),
        (dict(particles=2.5), "particles must be an integer >= 2"),
        (dict(t_max=-1.0), "t_max must be > 0"),
        (dict(delta=float("nan")), "delta must be finite"),
        (dict(law="exact"), "law must be a theory.laws law"),
        (dict(dim=4), "dim must be 2 or 3"),
        (dict(a2_0=0.9), "a2_initial must lie in"),
    ],
)
def test_bad_arguments(kwargs, message):
    args = dict(delta=0.1, t_max=1.0, particles=100, seed=1, law=ExactLaw())
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        dsmc.run(**args)


def _poisson_cumulants_hold(k, mean):
    """The first three cumulants of the samples ``k`` against Poisson's, all equal to ``mean``, within 4
    sigma (the third central moment's spread over n samples is sqrt((mean + 15 mean^3) / n))."""
    n = len(k)
    c1, c2, c3 = k.mean(), k.var(), np.mean((k - k.mean()) ** 3)
    return (
        abs(c1 - mean) < 4 * math.sqrt(mean / n)
        and abs(c2 / mean - 1) < 4 * math.sqrt(2 / n)
        and abs(c3 - mean) < 4 * math.sqrt((mean + 15 * mean**3) / n)
    )


@pytest.mark.parametrize("mean", [3.0, 500.0, 1234.5])
def test_the_number_of_candidates_is_poisson_at_every_mean(mean):
    # 4e5 draws resolve the third cumulant at these means: a rounded normal (what the sampler was above a
    # mean of 500), whose third cumulant is 0, fails the same check
    draw = numba.njit(lambda m, s, n: [poisson(m, s) for _ in range(n)])
    k = np.array(draw(mean, np.array([1, 2, 3, 4], dtype=np.uint64), 400_000), dtype=float)
    assert _poisson_cumulants_hold(k, mean)
    rounded_normal = np.rint(np.random.default_rng(1).normal(mean, math.sqrt(mean), 400_000))
    assert mean < 500 or not _poisson_cumulants_hold(rounded_normal, mean)
