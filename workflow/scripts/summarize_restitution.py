"""Rule summarize_restitution: restitution.csv and .png at the default n_dt, timestep.csv over n_dt."""
import sys

import pandas as pd

from hcs_pipeline.plots import plot_restitution

sys.stderr = open(snakemake.log[0], "w")
default = pd.read_csv(snakemake.input.default)
default[["g", "eps_liggghts", "eps_exact", "eps_series", "rel_err"]].to_csv(snakemake.output.table, index=False)
plot_restitution(default, snakemake.output.figure)
study = pd.concat([pd.read_csv(p) for p in snakemake.input.study])
summary = (study.assign(abs_rel_err=study["rel_err"].abs())
           .groupby("steps_per_collision", as_index=False)
           .agg(max_abs_rel_err=("abs_rel_err", "max"), liggghts_wall_s=("wall_s", "sum"), runs=("g", "size")))
summary.to_csv(snakemake.output.timestep, index=False)
