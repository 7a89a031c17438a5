"""Rule average_seeds: seed average and standard error of the mean per time point."""
import sys

import pandas as pd

from hcs_pipeline.moments import ensemble

sys.stderr = open(snakemake.log[0], "w")
ensemble([pd.read_csv(p) for p in snakemake.input]).to_csv(snakemake.output[0], index=False)
