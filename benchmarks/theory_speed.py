"""Speed of the theory package: HCS ODE to 1000 tau_c(0), the quadrature variants to 100 tau_c(0),
transport coefficients for 1e6 temperatures.

Run: python benchmarks/theory_speed.py   (prints the best of several repeats)
"""

import timeit

import numpy as np

from theory import (
    Material,
    cooling_coefficient,
    hcs_reduced,
    mu_coefficient,
    temperature_from_thermal_speed,
    thermal_conductivity,
    viscosity,
)


def main():
    grid = np.linspace(0.0, 1000.0, 1001)
    for delta in (0.05, 0.2):
        t = min(timeit.repeat(lambda delta=delta: hcs_reduced(delta, grid), number=1, repeat=5))
        print(f"HCS ODE, delta={delta}, 0..1000 tau_c(0), 1001 outputs: {t * 1e3:.1f} ms")
    grid = np.linspace(0.0, 100.0, 401)
    for variant in ("sonine_exact", "sonine_series", "sonine3_exact"):
        t = min(timeit.repeat(lambda variant=variant: hcs_reduced(0.3, grid, variant), number=1, repeat=3))
        print(f"HCS {variant}, delta=0.3, 0..100 tau_c(0), 401 outputs (tables built each call): {t * 1e3:.0f} ms")
    material = Material(1e9, 0.3, 2500.0, 1e-3, 3e-7)
    temps = temperature_from_thermal_speed(1.0, material.mass) * np.geomspace(1e-4, 1.0, 1_000_000)

    def transport():
        viscosity(temps, material)
        thermal_conductivity(temps, material)
        mu_coefficient(temps, 1e7, material)
        cooling_coefficient(temps, 1e7, material)

    t = min(timeit.repeat(transport, number=1, repeat=5))
    print(f"eta, kappa, mu, zeta for 1e6 temperatures: {t * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
