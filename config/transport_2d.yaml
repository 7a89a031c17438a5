# Table I's 2D column (issue 32): the transport study of config/transport.yaml for hard disks, in the
# space-resolved DSMC of the 2D Boltzmann equation (theory.dsmc_space, dim 2): elastic disks (the anchors:
# the exact Boltzmann eta and kappa of hard disks, mu = 0) and the viscoelastic gas along its cooling; the
# shear, heat and density modes and the homogeneous gas's cooling (zeta).
#   snakemake transport --configfile config/transport_2d.yaml
transport:
  dimension: 2
  particles: 1000000
  seeds: 8
  amplitude: 0.25
  k_lambda: [0.05, 0.1, 0.15, 0.2]
  t_max: 30
  start: 5
  window: 5
  cells_per_mfp: 8
  step: 0.1
  modes: [shear, heat, density, cooling]
  gases:
    - {name: elastic_2d, delta: 0.0}
    - {name: delta01_2d, delta: 0.1}
    - {name: delta03_2d, delta: 0.3}
