# snakemake --executor slurm --workflow-profile profiles/slurm --configfile config/full.yaml
# (needs snakemake-executor-plugin-slurm; not tested on this machine, which has no SLURM)
executor: slurm
jobs: 100
rerun-incomplete: true
default-resources:
  runtime: 30
  mem_mb: 2000
set-resources:
  run_hcs:
    mpi: "srun"
    runtime: 720
    mem_mb: 4000
set-threads:
  run_hcs: 1
