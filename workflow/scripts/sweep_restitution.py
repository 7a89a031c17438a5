"""Rule sweep_restitution: head-on LIGGGHTS collisions over the impact speeds at one n_dt."""
import sys

from pipeline.config import binary_material, binary_speeds
from pipeline.binary import sweep

sys.stderr = open(snakemake.log[0], "w")
config = {"material": snakemake.params.material, "binary_collisions": snakemake.params.binary,
          "initial_thermal_speed": snakemake.params.thermal_speed}
ndt = float(snakemake.wildcards.ndt)
workdir = snakemake.output[0].replace(".csv", "_runs")
df = sweep(binary_material(config), binary_speeds(config), workdir, ndt, log=sys.stderr)
df.insert(0, "steps_per_collision", ndt)
df.to_csv(snakemake.output[0], index=False)
