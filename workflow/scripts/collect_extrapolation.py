"""Rule collect_extrapolation: the families' tables in one, results/hcs/extrapolation.csv (a header only
when the configuration has no family)."""

import pandas as pd

from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import read_table, write_table

start(snakemake.log[0])
tables = [read_table(path) for path in snakemake.input.families]
write_table(pd.concat(tables) if tables else pd.DataFrame(columns=["family"]), snakemake.output.table, snakemake.input)
