"""Rule sweep_restitution: head-on LIGGGHTS collisions over the impact speeds at one n_dt."""

import tempfile
from pathlib import Path

from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import sweep
from hcs_pipeline.rundata.tables import write_table

start(snakemake.log[0])
ndt, dim = float(snakemake.wildcards.ndt), int(snakemake.wildcards.dim)
output = Path(snakemake.output.table)
with tempfile.TemporaryDirectory(prefix="sweep_", dir=output.parent) as scratch:
    df = sweep(snakemake.input.deck[0], snakemake.params.material, snakemake.params.speeds, scratch, ndt, dim)
df.insert(0, "steps_per_collision", ndt)
df.insert(0, "dimension", dim)
write_table(df, output, snakemake.input)
