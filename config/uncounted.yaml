# Part (iv)'s uncounted loss against the density (issue 29): the share isolated collisions predict
# (beyond.csv's uncounted_loss_predicted) leaves a rest in the default study's delta = 0.3 gas; a rest made by
# contacts with a third sphere grows as the packing fraction does, one made per collision does not.  The
# default study's delta = 0.3 gas at packing fractions 0.0125, 0.025 and 0.05, N = 1200, 8 seeds, to 20 tau_c(0).
#   snakemake --configfile config/uncounted.yaml      (time: docs/results.md)
# The material and every other setting are config/config.yaml's.
cases:
  - {name: delta03_phi0125, delta: 0.3, packing_fraction: 0.0125, particles: 1200, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 20}
  - {name: delta03_phi025, delta: 0.3, packing_fraction: 0.025, particles: 1200, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 20}
  - {name: delta03_phi05, delta: 0.3, packing_fraction: 0.05, particles: 1200, seeds: [1, 2, 3, 4, 5, 6, 7, 8], t_max: 20}
