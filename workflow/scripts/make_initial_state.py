"""Rule make_initial_state: non-overlapping spheres and Maxwell/Sonine velocities for one seed."""

from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.engine.job import start

start(snakemake.log[0])
setup = setup_of(snakemake.params.settings)
make_initial_state(setup, int(snakemake.wildcards.seed), snakemake.output.data, snakemake.output.summary)
