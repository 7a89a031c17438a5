# The transport study (issue: the paper's Table I measured): run it beside the default study with
#   snakemake --configfile config/transport.yaml            (the default cases, this study, one report)
#   snakemake transport --configfile config/transport.yaml  (this study alone; the target before --configfile)
# Space-resolved DSMC of the Boltzmann equation (theory.dsmc_space): elastic hard spheres, the anchors of
# the method (exact Boltzmann eta and kappa, mu = 0), and the viscoelastic gas along its cooling; the shear,
# heat (kappa - mu n/T) and density (kappa and mu each) modes, and the homogeneous gas's cooling (zeta, theory.dsmc).
transport:
  dimension: 3
  particles: 1000000
  seeds: 8
  amplitude: 0.25
  k_lambda: [0.1, 0.15, 0.2]
  t_max: 30
  start: 5
  window: 5
  cells_per_mfp: 8
  step: 0.1
  modes: [shear, heat, density, cooling]
  gases:
    - {name: elastic, delta: 0.0}
    - {name: delta01, delta: 0.1}
    - {name: delta03, delta: 0.3}
  # The shear wave in LIGGGHTS: the main configuration's spheres at phi = 0.05 in a box one wavelength long
  # (hcs_pipeline.shear_wave); eta from the wave's decay, over Enskog's factor, beside the DSMC at k lambda 0.2
  dem:
    gases: [elastic, delta03]
    packing_fraction: 0.05
    particles: 8000
    seeds: 12
    amplitude: 0.4
    k_lambda: [0.2]
    t_max: 20
    start: 4
    window: 16
