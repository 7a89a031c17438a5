"""Rule plot_summary: the report's first figure, the attribution and the shares of (iv) of every case."""

from hcs_pipeline.analysis.attribution import PARTS
from hcs_pipeline.analysis.beyond import SHARES
from hcs_pipeline.engine.job import start
from hcs_pipeline.report.plots import plot_summary
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import read_table

start(snakemake.log[0])
plot_summary(
    read_table(snakemake.input.attribution),
    read_table(snakemake.input.beyond),
    list(PARTS),
    list(SHARES),
    snakemake.output.figure,
)
stamp_made(snakemake.output.figure, snakemake.input)
