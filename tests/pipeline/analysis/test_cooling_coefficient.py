"""The cooling coefficient from counted collisions (hcs_pipeline.analysis.cooling_coefficient): its windows, its
estimators on the DSMC (which counts every loss exactly), and the table's theory columns."""

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.cooling_coefficient import cooling_table, counted_zeta, windows, zeta_from_temperature
from hcs_pipeline.config.restitution import Restitution
from theory import delta_prime_reduced, dsmc
from theory.laws import ConstantLaw, ExactLaw
from theory.statistics import standard_error
from theory.transport import reduced_coefficient
from theory.transport_quadrature import first_sonine_zeta_at


def test_windows_end_at_the_last_sample_and_a_short_run_has_one():
    assert windows(60.0, 10.0)[-1] == (50.0, 60.0) and len(windows(60.0, 10.0)) == 6
    # a run's last sample a rounding short of t_max closes the last window; 1 % short of a window does not
    assert windows(59.986, 10.0)[-1] == (50.0, 59.986)
    assert windows(58.0, 10.0)[-1] == (40.0, 50.0)
    assert windows(3.0, 10.0) == [(0.0, 3.0)]


def _dsmc_samples(delta, seed, particles=20000, t_max=20.0):
    return dsmc.run(delta, t_max, particles, seed, ExactLaw()).samples.assign(flow=0.0)


def test_on_the_dsmc_the_counted_losses_give_the_cooling_of_its_temperature():
    # the DSMC removes exactly the energy it counts: the two estimators differ by the sample interval's
    # trapezoids alone (measured 0.5e-4 to 1.7e-4 at 0.25 tau_c); energy held in flow changes the counted one
    samples = _dsmc_samples(0.3, 0)
    for start, end in windows(20.0, 10.0):
        counted = counted_zeta(samples, 20000, 3, start, end)
        assert counted == pytest.approx(zeta_from_temperature(samples, 3, start, end), rel=5e-4)
    flowing = samples.assign(flow=0.02)  # 2 % of the kinetic energy collective: the thermal T is lower
    assert counted_zeta(flowing, 20000, 3, 0.0, 10.0) / counted_zeta(samples, 20000, 3, 0.0, 10.0) == pytest.approx(
        0.98**-1.5, rel=1e-9
    )


def test_the_dsmcs_counted_cooling_is_the_first_sonine_value_at_its_own_a2():
    # the cooling study finds the first Sonine approximation at the measured a2 within 0.1 % of the DSMC at
    # delta = 0.3; here 4 seeds of 20,000 particles over 0-10 tau_c: -1.13, -0.65, -0.04, -0.28 % (-2.2 sigma);
    # with delta' 3 % too small, +6.1 sigma
    gaps = []
    for seed in range(4):
        samples = _dsmc_samples(0.3, seed)
        window = samples[samples["t_over_tauc0"] <= 10.0]
        delta_prime = float(delta_prime_reduced(0.3, window["T_over_T0"].mean()))
        sonine = first_sonine_zeta_at(delta_prime, window["a2"].mean(), ExactLaw(), 3)
        gaps.append(counted_zeta(samples, 20000, 3, 0.0, 10.0) / sonine - 1)
    assert abs(np.mean(gaps)) < 3 * standard_error(np.array(gaps)), gaps


def _haff_run(zeta0, dim, particles, t_max=20.0, interval=0.25):
    # a gas cooling at zeta tau_c(0) = zeta0 sqrt(theta), which removes exactly the energy it counts
    t = np.arange(0.0, t_max + interval / 2, interval)
    theta = (1 + zeta0 * t / 2) ** -2
    removed = np.concatenate([[0.0], particles * dim / 4 * -np.diff(theta)])
    return pd.DataFrame({"t_over_tauc0": t, "T_over_T0": theta, "a2": -0.01, "flow": 0.0, "energy_removed": removed})


class _Setup:
    def __init__(self, delta, dim, restitution, particles=1000):
        self.delta, self.dimension, self.restitution, self.particles = delta, dim, restitution, particles


@pytest.mark.parametrize("dim", [3, 2])
def test_the_table_holds_each_window_against_table_I_first_sonine_and_the_dsmc(dim):
    runs = [_haff_run(0.2 * (1 + 0.01 * k), dim, 1000) for k in range(3)]
    reference = _haff_run(0.2, dim, 1000)
    table = cooling_table("visco", runs, reference, _Setup(0.3, dim, Restitution()), ExactLaw(), 10.0)
    assert list(zip(table["t_start"], table["t_end"], strict=True)) == [(0.0, 10.0), (10.0, 20.0)]
    first = table.iloc[0]
    haff = 0.2 * (dim + 2) / 4  # zeta tau_c(T) (d + 2)/4
    assert first["from_temperature"] == pytest.approx(haff * 1.01, rel=1e-12)
    assert first["dsmc"] == pytest.approx(haff, rel=1e-12)
    assert first["counted"] == pytest.approx(haff * 1.01, rel=2e-3)
    assert first["counted_err"] == pytest.approx(haff * 0.01 / np.sqrt(3), rel=2e-3)
    assert first["table_I"] == pytest.approx(float(reduced_coefficient("zeta", first["delta_prime"], dim)))
    sonine = first_sonine_zeta_at(first["delta_prime"], -0.01, ExactLaw(), dim)
    assert first["first_sonine_measured_a2"] == pytest.approx(sonine)
    assert first["dsmc_z"] == pytest.approx((first["dsmc"] - first["counted"]) / first["counted_err"])
    assert (table["seeds"] == 3).all() and (table["dimension"] == dim).all()


def test_the_control_has_no_table_I_and_its_first_sonine_is_its_restitutions():
    runs = [_haff_run(0.08 * (1 + 0.01 * k), 3, 1000) for k in range(2)]
    law = ConstantLaw(0.9)
    table = cooling_table("control", runs, _haff_run(0.08, 3, 1000), _Setup(0.0, 3, Restitution(0.9)), law, 10.0)
    assert table["table_I"].isna().all() and table["table_I_z"].isna().all() and (table["delta_prime"] == 0).all()
    # Haff's law in the first Sonine approximation: zeta eta0/(nT) = 5/12 (1 - eps^2)(1 + 3 a2/16)
    assert table["first_sonine_measured_a2"].iloc[0] == pytest.approx(5 / 12 * 0.19 * (1 - 3 * 0.01 / 16), rel=1e-6)


def test_the_windows_end_where_the_runs_and_the_dsmc_all_have_samples():
    # a DEM run's last sample may fall a rounding beyond t_max, its DSMC's at it (found through SLURM: 6.00015
    # against 6.0)
    runs = [_haff_run(0.2, 3, 1000, t_max=6.0).assign(t_over_tauc0=lambda r: r["t_over_tauc0"] * (1 + 2.5e-5))]
    table = cooling_table(
        "visco", runs * 2, _haff_run(0.2, 3, 1000, t_max=6.0), _Setup(0.3, 3, Restitution()), ExactLaw(), 10.0
    )
    assert list(zip(table["t_start"], table["t_end"], strict=True)) == [(0.0, 6.0)]


def test_a_window_beyond_the_reference_is_refused():
    with pytest.raises(ValueError, match="outside the table's times"):
        zeta_from_temperature(_haff_run(0.2, 3, 1000, t_max=10.0), 3, 0.0, 20.0)
