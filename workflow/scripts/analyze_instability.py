"""Rule analyze_instability: each box's growth against linear hydrodynamics (hcs_pipeline.instability.growth)
and its coarse-grained flow (hcs_pipeline.instability.flow_field)."""

from hcs_pipeline.config.wave_box import instability_wave
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.shear_wave_run import read_runs
from hcs_pipeline.instability.flow_field import with_flow
from hcs_pipeline.instability.growth import study_tables
from hcs_pipeline.rundata.tables import write_table

start(snakemake.log[0])
settings = snakemake.params.settings
boxes = {name: (s["instability"]["boxes"][0], instability_wave(s, name)) for name, s in settings.items()}
runs = {name: read_runs(snakemake.input[name], snakemake.params.seeds) for name in settings}
fields = {name: read_runs(snakemake.input[f"field_{name}"], snakemake.params.seeds) for name in settings}
growth, summary = study_tables(boxes, runs)
summary = with_flow(summary, fields, runs, boxes)
write_table(growth, snakemake.output.growth, snakemake.input)
write_table(summary, snakemake.output.summary, snakemake.input)
