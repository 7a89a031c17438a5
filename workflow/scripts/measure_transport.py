"""Rule measure_transport: results/transport/coefficients.csv from the DSMC run sets and the LIGGGHTS shear waves."""

from hcs_pipeline.config.wave_box import shear_wave
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.shear_wave_run import read_runs
from hcs_pipeline.rundata.tables import read_table, write_table
from hcs_pipeline.transport.study import coefficients, dem_rows, dem_seeds

start(snakemake.log[0])
transport = snakemake.params.transport
deltas = {g["name"]: g["delta"] for g in transport["gases"]}
samples = {tuple(s): read_table(snakemake.input[key]) for key, s in snakemake.params.sets.items()}
rows = []
for key, (gas, kl, amp) in snakemake.params.dem_sets.items():
    wave = shear_wave(snakemake.params.dem_settings, gas, deltas[gas], kl, amp)
    runs = read_runs(snakemake.input[key], dem_seeds(transport["dem"], amp))
    rows += dem_rows(runs, wave, gas, deltas[gas], transport["dem"])
write_table(coefficients(samples, transport, rows), snakemake.output.table, snakemake.input)
