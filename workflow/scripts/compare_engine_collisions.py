"""Rule compare_engine_collisions: the same binary collisions (head-on and oblique, the viscoelastic contact and
each control's) in LIGGGHTS and in LAMMPS; their restitution coefficients and the largest difference."""

import tempfile
from pathlib import Path

import pandas as pd

from hcs_pipeline.engine.engines import LAMMPS, LIGGGHTS
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import engine_pairs
from hcs_pipeline.rundata.tables import write_table

start(snakemake.log[0])
output = Path(snakemake.output.table)
scripts = {LIGGGHTS: snakemake.input.liggghts[0], LAMMPS: snakemake.input.lammps[0]}
p = snakemake.params
with tempfile.TemporaryDirectory(prefix="engines_", dir=output.parent) as scratch:
    tables = [
        engine_pairs(scripts, p.material, p.speeds, Path(scratch) / "viscoelastic", float(p.ndt)).assign(
            contact="viscoelastic"
        )
    ]
    for epsilon in p.epsilon:
        pairs = engine_pairs(scripts, p.material, p.speeds, Path(scratch) / f"eps{epsilon}", float(p.ndt), epsilon)
        tables.append(pairs.assign(contact=f"constant {epsilon:g}"))
write_table(pd.concat(tables), output, snakemake.input)
