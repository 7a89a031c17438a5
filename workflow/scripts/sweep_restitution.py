"""Rule sweep_restitution: head-on LIGGGHTS collisions over the impact speeds at one n_dt."""

import sys
import tempfile
from pathlib import Path

from hcs_pipeline.engine.restitution_sweep import sweep

sys.stderr = open(snakemake.log[0], "w")
ndt, dim = float(snakemake.wildcards.ndt), int(snakemake.wildcards.dim)
output = Path(snakemake.output[0])
with tempfile.TemporaryDirectory(prefix="sweep_", dir=output.parent) as scratch:
    df = sweep(
        snakemake.input.liggghts[0], snakemake.params.material, snakemake.params.speeds, scratch, ndt, sys.stderr, dim
    )
df.insert(0, "steps_per_collision", ndt)
df.insert(0, "dimension", dim)
df.to_csv(output, index=False)
