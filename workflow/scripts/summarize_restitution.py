"""Rule summarize_restitution: restitution.csv and .png at the default n_dt, timestep.csv over n_dt."""

from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import timestep_summary
from hcs_pipeline.report.plots import plot_restitution
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import read_table, write_table

start(snakemake.log[0])
default = read_table(snakemake.input.default)
columns = ["g", "eps_liggghts", "eps_exact", "eps_series", "rel_err"]
write_table(default[columns], snakemake.output.table, snakemake.input)
plot_restitution(default, snakemake.output.figure)
stamp_made(snakemake.output.figure, snakemake.input)
study = timestep_summary([read_table(p) for p in snakemake.input.study])
write_table(study, snakemake.output.timestep, snakemake.input)
