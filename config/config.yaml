# Small default study: runs in a few minutes on 2 cores (snakemake --cores 2).
# Glass-like spheres softened to Y = 1 GPa so that the time step stays large; a collision at the
# thermal speed lasts 0.9% of the initial mean free time at packing fraction 0.05.
material:
  youngs_modulus: 1.0e+9  # Pa
  poisson_ratio: 0.3
  density: 2500.0         # kg/m^3
  diameter: 1.0e-3        # m
initial_thermal_speed: 1.0  # m/s
cases:
  - {name: delta01, delta: 0.1, packing_fraction: 0.05, particles: 2000, seeds: [1, 2, 3, 4], t_max: 60}
  # N = 1200: a box within 75 % of the critical size of the shear mode at delta = 0.3 (2000 is at 86 %)
  - {name: delta03, delta: 0.3, packing_fraction: 0.05, particles: 1200, seeds: [1, 2, 3, 4], t_max: 60}
  # the control: constant restitution (LIGGGHTS model hertz), Haff's law with the van Noije-Ernst a2
  - {name: constant09, restitution: constant, epsilon: 0.9, packing_fraction: 0.05, particles: 2000, seeds: [1, 2, 3, 4], t_max: 60}
  # quasi-2D: the same spheres confined to a plane (paper, Section VI); area fraction 0.03 and N = 600
  # keep the box within 75 % of the critical size (2000 at 0.1, 239 % of it, left the homogeneous state
  # at 19 tau_c(0); tests/pipeline/rundata/test_homogeneity.py keeps an unstable case)
  - {name: delta01_2d, delta: 0.1, packing_fraction: 0.03, particles: 600, seeds: [1, 2, 3, 4], t_max: 60, dimension: 2}
sampling_interval: 0.25     # tau_c(0)
steps_per_collision: 50
mpi_ranks: 1
