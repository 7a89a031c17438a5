"""Rule analyze_instability: each box's growth against linear hydrodynamics (hcs_pipeline.instability.growth)."""

from hcs_pipeline.config.wave_box import instability_wave
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.shear_wave_run import read_runs
from hcs_pipeline.instability.growth import study_tables

start(snakemake.log[0])
settings = snakemake.params.settings
boxes = {name: (s["instability"]["boxes"][0], instability_wave(s, name)) for name, s in settings.items()}
runs = {name: read_runs(snakemake.input[name], snakemake.params.seeds) for name in settings}
growth, summary = study_tables(boxes, runs)
growth.to_csv(snakemake.output.growth, index=False)
summary.to_csv(snakemake.output.summary, index=False)
