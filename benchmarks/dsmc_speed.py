"""Speed of the DSMC (theory.dsmc): collisions per second on one core, and the issue's reference case.

Run: python benchmarks/dsmc_speed.py   (the first call compiles the kernel; it is not timed)
"""

import time

from theory import dsmc
from theory.laws import ConstantLaw, ExactLaw


def _rate(delta, t_max, particles, law, sample_interval):
    start = time.perf_counter()
    r = dsmc.run(delta, t_max, particles, 1, law, sample_interval=sample_interval)
    wall = time.perf_counter() - start
    return r.collisions / wall, r.candidates / r.collisions, wall


def main():
    dsmc.run(0.3, 1.0, 1000, 1, ExactLaw())
    dsmc.run(0.0, 1.0, 1000, 1, ConstantLaw(1.0))
    # the kernel: an elastic gas (constant collision rate), about 1e7 collisions per measurement
    for particles in (10_000, 100_000, 1_000_000):
        t_max = 2e7 / particles
        rate, per_collision, wall = _rate(0.0, t_max, particles, ConstantLaw(1.0), t_max / 4)
        print(
            f"N = {particles:>9,}  elastic               {rate:.3g} collisions/s  "
            f"({per_collision:.2f} candidates per collision, {wall:.1f} s)"
        )
    # a cooling gas as the pipeline runs it (samples, and a renewed majorant, every 0.25 tau_c(0))
    for particles in (100_000, 1_000_000):
        rate, per_collision, wall = _rate(0.3, 20.0, particles, ExactLaw(), 0.25)
        print(
            f"N = {particles:>9,}  exact law, delta=0.3  {rate:.3g} collisions/s  "
            f"({per_collision:.2f} candidates per collision, {wall:.1f} s, with sampling)"
        )
    start = time.perf_counter()
    r = dsmc.run(0.3, 60.0, 1_000_000, 1, ExactLaw())
    print(
        f"delta = 0.3 to 60 tau_c(0), N = 1e6, exact law, one seed: {time.perf_counter() - start:.1f} s, "
        f"{r.collisions:.3g} collisions"
    )


if __name__ == "__main__":
    main()
