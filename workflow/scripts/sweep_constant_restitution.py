"""Rule sweep_constant_restitution: the control contact at every impact speed; its realised epsilon."""

import sys
import tempfile
from pathlib import Path

from hcs_pipeline.engine.restitution_sweep import constant_restitution_sweep

sys.stderr = open(snakemake.log[0], "w")
output = Path(snakemake.output[0])
with tempfile.TemporaryDirectory(prefix="sweep_", dir=output.parent) as scratch:
    df = constant_restitution_sweep(
        snakemake.input.liggghts[0],
        snakemake.params.material,
        float(snakemake.wildcards.eps),
        snakemake.params.speeds,
        scratch,
        float(snakemake.params.ndt),
        sys.stderr,
    )
df.to_csv(output, index=False)
