# The default study (config/config.yaml) in LAMMPS, cross-checked against LIGGGHTS: every case runs in LAMMPS
# (pair granular, hertz/material with damping viscoelastic; the control with damping tsuji at LIGGGHTS's damping)
# and again in LIGGGHTS from the same initial states and seeds (cross_check: auto), compared seed by seed
# (results/engines/).  The same as snakemake --config engine=lammps.
engine: lammps
