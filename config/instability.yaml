# The instability study (issue 31): cubic periodic boxes just above the critical size L_c(0) of the shear
# mode, declared unstable on purpose, each seeded with its longest shear mode; the mode's amplitude over the
# thermal speed grows while L > L_c(t) and, for the viscoelastic gas, decays once L_c(t) has outgrown L
# (theory.hydrodynamics.restabilisation).  A constant restitution's L_c does not move: its mode grows on.
#   snakemake --configfile config/instability.yaml               (the default cases, this study, one report)
#   snakemake instability --configfile config/instability.yaml   (this study alone)
# The material and every other setting are config/config.yaml's; time: docs/results.md.
# delta = 0.3 at 1.05 and 1.10 L_c(0): Table I's coefficients restabilise the boxes at T/T0 = 0.027 and
# 0.0047, the first-Sonine ones without the delta' expansion at 0.0053 and 0.0016 (theory.hydrodynamics),
# so the runs tell the two apart; delta03_110_half is delta03_110 at U/2 (linearity); delta = 0.1 at 1.10 L_c(0)
# restabilises at T/T0 = 0.10 (Table I) or 0.084 (first Sonine), after a growth of only 0.1 e-folds.
instability:
  packing_fraction: 0.1
  seeds: 8
  amplitude: 0.25
  boxes:
    - {name: delta03_105, delta: 0.3, size: 1.05, t_max: 300}
    - {name: delta03_110, delta: 0.3, size: 1.10, t_max: 400}
    - {name: delta03_110_half, delta: 0.3, size: 1.10, t_max: 400, amplitude: 0.125}
    - {name: delta01_110, delta: 0.1, size: 1.10, t_max: 200}
    - {name: constant09_110, restitution: constant, epsilon: 0.9, size: 1.10, t_max: 100}
