"""Rule attribute_differences: DEM - paper split into its parts, per case and time (attribution.csv)."""
import sys

import pandas as pd

from hcs_pipeline.attribution import attribution

sys.stderr = open(snakemake.log[0], "w")
inp = snakemake.input
tables = [attribution(case, *(pd.read_csv(p) for p in paths))
          for case, *paths in zip(snakemake.params.cases, inp.ensembles, inp.theories, inp.dsmc_exact, inp.dsmc_series)]
pd.concat(tables, ignore_index=True).to_csv(snakemake.output[0], index=False)
