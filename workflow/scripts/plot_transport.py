"""Rule plot_transport: results/transport/transport.png."""

import sys

import pandas as pd

from hcs_pipeline.transport.study import plot

sys.stderr = open(snakemake.log[0], "w")
plot(pd.read_csv(snakemake.input[0]), snakemake.output[0])
