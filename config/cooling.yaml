# Table I's fourth row (issue 32): the cooling coefficient zeta eta0/(nT) of the homogeneous viscoelastic gas,
# measured by the homogeneous DSMC of the Boltzmann equation (theory.dsmc: the exact law, molecular chaos,
# no Sonine truncation) along its cooling, in 3D and 2D, against Table I, the first-Sonine value without the
# delta' expansion, and that value at the DSMC's own a2 (what the a2 transient makes of the gap).
#   snakemake transport --configfile config/cooling.yaml
transport:
  particles: 1000000
  seeds: 8
  t_max: 100
  start: 5
  window: 10
  step: 0.5
  modes: [cooling]
  gases:
    - {name: delta01, delta: 0.1}
    - {name: delta03, delta: 0.3}
    - {name: delta01_2d, delta: 0.1, dimension: 2}
    - {name: delta03_2d, delta: 0.3, dimension: 2}
