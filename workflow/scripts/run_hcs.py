"""Rules run_hcs and run_twin: one homogeneous-cooling run in the case's engine (through MPI when tasks > 1),
checkpointed."""

import json
from pathlib import Path

from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.hcs_run import run_hcs
from hcs_pipeline.engine.initial_state import read_summary
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.provenance import seal_run
from hcs_pipeline.rundata.tables import case_origin

start(snakemake.log[0])
settings = snakemake.params.settings
seed = int(snakemake.wildcards.seed)
setup = setup_of(settings)
initial = read_summary(snakemake.input.initial, seed)
stats = run_hcs(
    snakemake.input.deck[0],
    setup,
    snakemake.input.data,
    initial,
    snakemake.output.moments,
    snakemake.output.log,
    mpi=getattr(snakemake.resources, "mpi", None),  # only for runs on several ranks
    tasks=snakemake.resources.tasks,
    vtk_every=snakemake.params.vtk_every,
    checkpoint_minutes=snakemake.params.checkpoint_minutes,
    collisions_path=snakemake.output.collisions,
    pairs_path=snakemake.output.pairs,
)
stats.update(case=setup.name, seed=seed, dt=setup.dt, collision_to_free_time=setup.collision_to_free_time)
stats = seal_run(stats, Path(snakemake.output.moments).parent, case_origin(settings, settings["case"], seed))
with open(snakemake.output.stats, "w") as fh:
    json.dump(stats, fh, indent=2)
