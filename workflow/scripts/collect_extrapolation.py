"""Rule collect_extrapolation: the families' tables in one, results/hcs/extrapolation.csv (a header only
when the configuration has no family)."""

import pandas as pd

from hcs_pipeline.engine.job import start

start(snakemake.log[0])
tables = [pd.read_csv(path) for path in snakemake.input]
(pd.concat(tables) if tables else pd.DataFrame(columns=["family"])).to_csv(snakemake.output[0], index=False)
