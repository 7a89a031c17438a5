"""Rule compare_theory: deviations of the simulations from each theory, per case and window."""
import sys

import pandas as pd

from hcs_pipeline.compare import compare

sys.stderr = open(snakemake.log[0], "w")
windows = snakemake.params.comparison
tables = [compare(case, pd.read_csv(e), pd.read_csv(t), windows["early_window"], windows["late_window_start"])
          for case, e, t in zip(snakemake.params.cases, snakemake.input.ensembles, snakemake.input.theories)]
pd.concat(tables, ignore_index=True).to_csv(snakemake.output[0], index=False)
