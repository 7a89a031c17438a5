"""Rule plot_transport: results/transport/transport.png."""

from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import read_table
from hcs_pipeline.transport.study import plot

start(snakemake.log[0])
plot(read_table(snakemake.input[0]), snakemake.output.figure)
stamp_made(snakemake.output.figure, snakemake.input)
