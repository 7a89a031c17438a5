"""Rule plot_instability: results/instability/growth.png."""

from hcs_pipeline.engine.job import start
from hcs_pipeline.instability.plot import plot_growth
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import read_table

start(snakemake.log[0])
plot_growth(read_table(snakemake.input.growth), read_table(snakemake.input.summary), snakemake.output.figure)
stamp_made(snakemake.output.figure, snakemake.input)
