"""Rule predict_theory: every theory variant with the case's delta and the measured a2(0)."""

import sys

from hcs_pipeline.compare import predict
from hcs_pipeline.config import case_ensemble, case_setup

sys.stderr = open(snakemake.log[0], "w")
setup = case_setup(snakemake.params.settings, snakemake.params.settings["case"])
ensemble = case_ensemble(snakemake.input.ensemble, snakemake.params.settings, snakemake.params.settings["case"])
theory = predict(setup.delta, ensemble["t_over_tauc0"], ensemble["a2"].iloc[0], setup.dimension)
theory.to_csv(snakemake.output[0], index=False)
