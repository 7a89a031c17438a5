# The delta = 0.3 case of the engine cross-check (config/engines.yaml) with 16 seeds instead of 4: there the
# late window's realised-restitution share of part (iv) differed between the engines by +0.013 +- 0.004 points
# (t = 3.3, 4 seeds), the one share of the 72 windows beyond the critical t.  LIGGGHTS's contact dump needs a
# correction of the ghost spheres' velocities (issue 29), LAMMPS's does not: a real difference would show here.
engine: lammps
cases:
  - {name: delta03, delta: 0.3, packing_fraction: 0.05, particles: 1200, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], t_max: 60}
