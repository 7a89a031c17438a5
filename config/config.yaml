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
  - {name: delta03, delta: 0.3, packing_fraction: 0.05, particles: 2000, seeds: [1, 2, 3, 4], t_max: 60}
  # quasi-2D: the same spheres confined to a plane (paper, Section VI); area fraction 0.1
  # the control: constant restitution (LIGGGHTS model hertz), Haff's law with the van Noije-Ernst a2
  - {name: constant09, restitution: constant, epsilon: 0.9, packing_fraction: 0.05, particles: 2000, seeds: [1, 2, 3, 4], t_max: 60}
  - {name: delta01_2d, delta: 0.1, packing_fraction: 0.1, particles: 2000, seeds: [1, 2, 3, 4], t_max: 60, dimension: 2}
sampling_interval: 0.25     # tau_c(0)
steps_per_collision: 50
mpi_ranks: 1
