"""Rule plot_instability: results/instability/growth.png and flow.png."""

from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.shear_wave_run import read_runs
from hcs_pipeline.instability.plot import plot_flow, plot_growth
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import read_table

start(snakemake.log[0])
summary = read_table(snakemake.input.summary)
plot_growth(read_table(snakemake.input.growth), summary, snakemake.output.figure)
stamp_made(snakemake.output.figure, snakemake.input)
runs = {name: read_runs([snakemake.input[f"run_{name}"]], [1]) for name in summary["box"]}
fields = {name: read_runs([snakemake.input[f"field_{name}"]], [1]) for name in summary["box"]}
plot_flow(fields, runs, summary, snakemake.output.flow)
stamp_made(snakemake.output.flow, snakemake.input)
