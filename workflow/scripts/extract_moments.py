"""Rule extract_moments: T/T0, a2, a3 and the contact fraction of one run (moments.txt verified)."""

import json
import sys
from pathlib import Path

from hcs_pipeline.config import case_setup
from hcs_pipeline.moments import read_moments, timeseries

sys.stderr = open(snakemake.log[0], "w")
setup = case_setup(snakemake.params.settings, snakemake.params.settings["case"])
initial = json.loads(Path(snakemake.input.initial).read_text())
moments = read_moments(snakemake.input.moments, setup, initial)
timeseries(moments, initial, setup).to_csv(snakemake.output[0], index=False)
