# snakemake --executor slurm --workflow-profile profiles/slurm [--configfile config/full.yaml]
# (needs snakemake-executor-plugin-slurm, pinned in pyproject.toml; tested on the one-node cluster of
# tools/slurm/local-cluster.sh by tests/end_to_end/test_slurm.py). Every rule is a SLURM job.
executor: slurm
jobs: 100
rerun-incomplete: true
retries: 1          # a run killed at its time limit is resubmitted and resumes from its checkpoint
latency-wait: 30    # a shared file system may show a job's outputs late
slurm-init-seconds-before-status-checks: 10
default-resources:
  runtime: 30       # minutes
  mem_mb: 2000
  # slurm_partition: compute
  # slurm_account: my_project
# run_hcs: runtime and mem_mb from the run's predicted cost (the rule); with mpi_ranks > 1 it asks for
# that many tasks and runs LIGGGHTS with srun inside the allocation (workflow/rules/common.smk)
set-threads:
  run_hcs: 1        # one CPU per MPI rank
