"""Rule run_shear_wave_dem: one LIGGGHTS run of the shear wave (hcs_pipeline.shear_wave)."""

import sys

from hcs_pipeline.config.wave_box import shear_wave
from hcs_pipeline.engine.interrupts import exit_on_sigterm, stop_when_orphaned
from hcs_pipeline.engine.shear_wave_run import run_wave

sys.stderr = open(snakemake.log[0], "w")
exit_on_sigterm()
stop_when_orphaned()
wc = snakemake.wildcards
wave = shear_wave(snakemake.params.settings, wc.gas, snakemake.params.delta, float(wc.kl), float(wc.amp))
run_wave(snakemake.input.liggghts[0], wave, int(wc.seed), snakemake.output[0], log=sys.stderr)
