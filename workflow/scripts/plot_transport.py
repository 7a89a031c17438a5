"""Rule plot_transport: results/transport/transport.png."""

import pandas as pd

from hcs_pipeline.engine.job import start
from hcs_pipeline.transport.study import plot

start(snakemake.log[0])
plot(pd.read_csv(snakemake.input[0]), snakemake.output[0])
