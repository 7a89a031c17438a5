"""Rule extract_moments: T/T0, a2, a3 and the contact fraction of one run."""
import json
import sys

from hcs_pipeline.config import case_setup
from hcs_pipeline.moments import read_moments, timeseries

sys.stderr = open(snakemake.log[0], "w")
setup = case_setup(snakemake.params.settings, snakemake.params.settings["case"])
with open(snakemake.input.initial) as fh:
    initial = json.load(fh)
timeseries(read_moments(snakemake.input.moments), initial, setup).to_csv(snakemake.output[0], index=False)
