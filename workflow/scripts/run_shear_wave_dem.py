"""Rule run_shear_wave_dem: one LIGGGHTS run of the shear wave (hcs_pipeline.shear_wave)."""

from hcs_pipeline.config.wave_box import shear_wave
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.shear_wave_run import run_wave
from hcs_pipeline.rundata.provenance import stamp_made

start(snakemake.log[0])
wc = snakemake.wildcards
wave = shear_wave(snakemake.params.settings, wc.gas, snakemake.params.delta, float(wc.kl), float(wc.amp))
run_wave(snakemake.input.deck[0], wave, int(wc.seed), snakemake.output.table)
stamp_made(snakemake.output.table, snakemake.input)
