# A medium study between the default and config/full.yaml: four delta values, a second packing
# fraction and two non-Maxwellian starts, N = 5000 and 4 seeds (standard error of a2 about 0.005 per sample).
# snakemake --configfile config/medium.yaml  (runtime: see README)
material:
  youngs_modulus: 1.0e+9  # Pa
  poisson_ratio: 0.3
  density: 2500.0         # kg/m^3
  diameter: 1.0e-3        # m
initial_thermal_speed: 1.0
cases:
  - {name: d005, delta: 0.05, packing_fraction: 0.05, particles: 5000, seeds: [1, 2, 3, 4], t_max: 50}
  - {name: d01, delta: 0.1, packing_fraction: 0.05, particles: 5000, seeds: [1, 2, 3, 4], t_max: 50}
  - {name: d02, delta: 0.2, packing_fraction: 0.05, particles: 5000, seeds: [1, 2, 3, 4], t_max: 50}
  - {name: d03, delta: 0.3, packing_fraction: 0.05, particles: 5000, seeds: [1, 2, 3, 4], t_max: 50}
  - {name: d01_phi02, delta: 0.1, packing_fraction: 0.02, particles: 5000, seeds: [1, 2, 3, 4], t_max: 50}
  # the paper's Fig. 3: relaxation from a2(0) = +0.1 and -0.1 (initial states with a3(0) = 0, theory.sonine)
  - {name: d01_a2plus, delta: 0.1, packing_fraction: 0.05, particles: 5000, seeds: [1, 2, 3, 4], t_max: 20, a2_initial: 0.1}
  - {name: d01_a2minus, delta: 0.1, packing_fraction: 0.05, particles: 5000, seeds: [1, 2, 3, 4], t_max: 20, a2_initial: -0.1}
sampling_interval: 0.25
steps_per_collision: 50
