# The quasi-2D case of the engine cross-check (config/engines.yaml) with 16 seeds instead of 4: there the late
# window's T(LAMMPS)/T(LIGGGHTS) - 1 was +1.46 +- 0.52 % (t = 2.8, 4 seeds), the one case whose engines
# differ by more than 2 sigma.  Every seed runs in LAMMPS and again in LIGGGHTS from the same initial state.
engine: lammps
cases:
  - {name: delta01_2d, delta: 0.1, packing_fraction: 0.03, particles: 600, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], t_max: 60, dimension: 2}
