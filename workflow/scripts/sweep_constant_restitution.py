"""Rules sweep_constant_restitution(_lammps): the control contact at every impact speed in one engine; its realised
epsilon."""

import tempfile
from pathlib import Path

from hcs_pipeline.engine.engines import engine_named
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import constant_restitution_sweep
from hcs_pipeline.rundata.tables import write_table

start(snakemake.log[0])
output = Path(snakemake.output.table)
with tempfile.TemporaryDirectory(prefix="sweep_", dir=output.parent) as scratch:
    df = constant_restitution_sweep(
        snakemake.input.deck[0],
        snakemake.params.material,
        float(snakemake.wildcards.eps),
        snakemake.params.speeds,
        scratch,
        float(snakemake.params.ndt),
        engine_named(snakemake.params.engine),
    )
write_table(df, output, snakemake.input)
