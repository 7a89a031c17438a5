"""Rule sweep_constant_restitution: the control contact at every impact speed; its realised epsilon."""

import tempfile
from pathlib import Path

from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import constant_restitution_sweep

start(snakemake.log[0])
output = Path(snakemake.output[0])
with tempfile.TemporaryDirectory(prefix="sweep_", dir=output.parent) as scratch:
    df = constant_restitution_sweep(
        snakemake.input.liggghts[0],
        snakemake.params.material,
        float(snakemake.wildcards.eps),
        snakemake.params.speeds,
        scratch,
        float(snakemake.params.ndt),
    )
df.to_csv(output, index=False)
