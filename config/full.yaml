# The real study: delta from 0.05 to 0.3 (initial restitution at the thermal speed 0.94 .. 0.70),
# three packing fractions at delta = 0.1 for the dilute limit, and two non-Maxwellian starts
# (the paper's Fig. 3). N = 10^4 and 8 seeds give a standard error of a2 of about 0.0026 per
# sample. Two cases are families, so that DEM is extrapolated to the hard-sphere, dilute limit the
# theory describes: one stiffer member (4 GPa), lower and higher packing fractions and N = 5000 at
# delta = 0.1, a lower packing fraction at delta = 0.3 (denser or larger boxes would come near the
# critical size of the shear mode). Estimated, with the measured speed and the measured saving of the
# adaptive step: about 6.7 h on 2 cores (README, "Performance").
material:
  youngs_modulus: 1.0e+9  # Pa
  poisson_ratio: 0.3
  density: 2500.0         # kg/m^3
  diameter: 1.0e-3        # m
initial_thermal_speed: 1.0
cases:
  - {name: d005_phi03, delta: 0.05, packing_fraction: 0.03, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 200}
  - {name: d01_phi03, delta: 0.1, packing_fraction: 0.03, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 200,
     family: {youngs_modulus: [4.0e+9], packing_fraction: [0.015, 0.035], particles: [5000]}}
  - {name: d02_phi03, delta: 0.2, packing_fraction: 0.03, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 100}
  - {name: d03_phi03, delta: 0.3, packing_fraction: 0.03, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 100,
     family: {youngs_modulus: [4.0e+9], packing_fraction: [0.015]}}
  - {name: d01_phi01, delta: 0.1, packing_fraction: 0.01, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 100}
  - {name: d01_phi08, delta: 0.1, packing_fraction: 0.08, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 200}
  - {name: d01_a2plus, delta: 0.1, packing_fraction: 0.03, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 50, a2_initial: 0.1}
  - {name: d01_a2minus, delta: 0.1, packing_fraction: 0.03, particles: 10000, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 50, a2_initial: -0.1}
sampling_interval: 0.25
steps_per_collision: 50
mpi_ranks: 1
comparison: {early_window: 5.0, late_window_start: 20.0}
