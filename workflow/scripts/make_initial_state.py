"""Rule make_initial_state: non-overlapping spheres and Maxwell/Sonine velocities for one seed."""

import sys

from hcs_pipeline.config import case_setup
from hcs_pipeline.cooling import make_initial_state

sys.stderr = open(snakemake.log[0], "w")
setup = case_setup(snakemake.params.settings, snakemake.params.settings["case"])
make_initial_state(setup, int(snakemake.wildcards.seed), snakemake.output.data, snakemake.output.summary)
