"""Rule predict_theory: every theory variant with the case's delta and the measured a2(0)."""
import sys

import pandas as pd

from hcs_pipeline.compare import predict
from hcs_pipeline.config import case_setup

sys.stderr = open(snakemake.log[0], "w")
setup = case_setup(snakemake.params.settings, snakemake.params.settings["case"])
ensemble = pd.read_csv(snakemake.input.ensemble)
predict(setup.delta, ensemble["t_over_tauc0"], ensemble["a2"].iloc[0]).to_csv(snakemake.output[0], index=False)
