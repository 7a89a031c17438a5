"""Rule plot_instability: results/instability/growth.png."""

import pandas as pd

from hcs_pipeline.engine.job import start
from hcs_pipeline.instability.plot import plot_growth

start(snakemake.log[0])
plot_growth(pd.read_csv(snakemake.input.growth), pd.read_csv(snakemake.input.summary), snakemake.output[0])
