"""Rule attribute_differences: DEM - paper split into its parts, per case and time (attribution.csv)."""

import sys

import pandas as pd

from hcs_pipeline.attribution import attribution
from hcs_pipeline.config import case_ensemble

sys.stderr = open(snakemake.log[0], "w")
cases = snakemake.params.cases  # {case: case_settings} of the viscoelastic cases, in the order of the inputs
inp = snakemake.input
families = dict(zip(snakemake.params.families, map(pd.read_csv, inp.families), strict=True))  # base: its fit
beyond = pd.read_csv(inp.beyond)
tables = [
    attribution(
        name,
        case_ensemble(ensemble, settings, settings["case"]),
        *(pd.read_csv(p) for p in others),
        family=families.get(name),
        beyond=beyond[beyond["case"] == name],
    )
    for (name, settings), ensemble, *others in zip(
        cases.items(), inp.ensembles, inp.theories, inp.dsmc_exact, inp.dsmc_series, strict=True
    )
]
pd.concat(tables, ignore_index=True).to_csv(snakemake.output[0], index=False)
