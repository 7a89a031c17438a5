"""Rule compare_theory: deviations of the simulations from each theory and DSMC, per case and window."""

import sys

import pandas as pd

from hcs_pipeline.compare import compare, with_dsmc
from hcs_pipeline.config import case_ensemble

sys.stderr = open(snakemake.log[0], "w")
config = snakemake.params.config
windows = config["comparison"]
inp = snakemake.input
tables = []
for case, ensemble, theory, exact, series in zip(
    config["cases"], inp.ensembles, inp.theories, inp.dsmc_exact, inp.dsmc_series, strict=True
):
    reference = with_dsmc(pd.read_csv(theory), {"exact": pd.read_csv(exact), "series": pd.read_csv(series)})
    tables.append(
        compare(
            case["name"],
            case_ensemble(ensemble, config, case),
            reference,
            windows["early_window"],
            windows["late_window_start"],
        )
    )
pd.concat(tables, ignore_index=True).to_csv(snakemake.output[0], index=False)
