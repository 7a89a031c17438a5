"""Rule summarize_restitution: restitution.csv and .png at the default n_dt, timestep.csv over n_dt."""

import pandas as pd

from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import timestep_summary
from hcs_pipeline.report.plots import plot_restitution

start(snakemake.log[0])
default = pd.read_csv(snakemake.input.default)
default[["g", "eps_liggghts", "eps_exact", "eps_series", "rel_err"]].to_csv(snakemake.output.table, index=False)
plot_restitution(default, snakemake.output.figure)
timestep_summary([pd.read_csv(p) for p in snakemake.input.study]).to_csv(snakemake.output.timestep, index=False)
