"""Rule plot_transport: results/transport/transport.png."""

from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import read_table
from hcs_pipeline.transport.study import plot

start(snakemake.log[0])
plot(read_table(snakemake.input[0]), snakemake.output[0])
