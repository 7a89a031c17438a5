# Part (iv)'s remainder at delta = 0.3 (issue 19): the default study's delta03 case (N = 1200, phi = 0.05,
# 60 tau_c(0)) with 16 seeds instead of 4, so that the remainder's standard error is below 0.3 points.
#   snakemake --configfile config/remainder.yaml      (about 10 minutes on 2 cores)
# The material and every other setting are config/config.yaml's.
cases:
  - {name: delta03, delta: 0.3, packing_fraction: 0.05, particles: 1200, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], t_max: 60}
