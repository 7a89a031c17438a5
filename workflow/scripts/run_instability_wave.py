"""Rule run_instability_wave: one LIGGGHTS run of an instability box's seeded shear mode (config.wave_box)."""

from hcs_pipeline.config.wave_box import instability_wave
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.shear_wave_run import run_wave
from hcs_pipeline.rundata.provenance import stamp_made

start(snakemake.log[0])
wc = snakemake.wildcards
wave = instability_wave(snakemake.params.settings, wc.box)
run_wave(snakemake.input.deck[0], wave, int(wc.seed), snakemake.output.table, field=snakemake.output.field)
stamp_made(snakemake.output.table, snakemake.input)
stamp_made(snakemake.output.field, snakemake.input)
