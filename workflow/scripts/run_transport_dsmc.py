"""Rule run_transport_dsmc: every seed of one run set of the transport study (theory.dsmc_space)."""

from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import write_table
from hcs_pipeline.transport.study import run_set

start(snakemake.log[0])
wc = snakemake.wildcards
samples = run_set(snakemake.params.settings, snakemake.params.delta, wc.mode, float(wc.kl), float(wc.amp))
write_table(samples, snakemake.output.table, snakemake.input)
