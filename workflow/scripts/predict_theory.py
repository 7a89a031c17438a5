"""Rule predict_theory: ODE, adiabatic and linear theory with the case's delta and the measured a2(0)."""
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from hcs_pipeline.compare import predict
from hcs_pipeline.config import case_setup

sys.stderr = open(snakemake.log[0], "w")
setup = case_setup(snakemake.params.settings, snakemake.params.settings["case"])
a2_0 = float(np.mean([json.loads(Path(p).read_text())["a2"] for p in snakemake.input.initial]))
grid = pd.read_csv(snakemake.input.ensemble)["t_over_tauc0"]
predict(setup.delta, grid, a2_0).to_csv(snakemake.output[0], index=False)
