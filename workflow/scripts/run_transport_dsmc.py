"""Rule run_transport_dsmc: every seed of one run set of the transport study (theory.dsmc_space)."""

import sys

from hcs_pipeline.transport.study import run_set

sys.stderr = open(snakemake.log[0], "w")
wc = snakemake.wildcards
samples = run_set(snakemake.params.settings, snakemake.params.delta, wc.mode, float(wc.kl), float(wc.amp))
samples.to_csv(snakemake.output[0], index=False)
