"""Rule compare_theory: deviations of the simulations from each theory and DSMC, per case and window."""

import sys

import pandas as pd

from hcs_pipeline.compare import compare, compare_limit, with_dsmc
from hcs_pipeline.config import case_ensemble
from hcs_pipeline.homogeneity import homogeneous_until

sys.stderr = open(snakemake.log[0], "w")
windows = snakemake.params.comparison
families = dict(zip(snakemake.params.families, snakemake.input.families, strict=True))
tables = []
cases = snakemake.params.cases  # {case: case_settings}, in the order of the inputs
for settings, ensemble, theory in zip(cases.values(), snakemake.input.ensembles, snakemake.input.theories, strict=True):
    case = settings["case"]
    dsmc = {law: pd.read_csv(path) for law, path in snakemake.params.dsmc[case["name"]].items()}
    reference = with_dsmc(pd.read_csv(theory), dsmc)
    ens = case_ensemble(ensemble, settings, case)
    until = homogeneous_until(ens, case["dimension"])
    tables.append(compare(case["name"], ens, reference, windows["early_window"], windows["late_window_start"], until))
    if case["name"] in families:  # the family's DEM extrapolated to the theory's limit
        limit = pd.read_csv(families[case["name"]])
        tables.append(compare_limit(case["name"], limit, reference, len(case["seeds"])))
pd.concat(tables, ignore_index=True).to_csv(snakemake.output[0], index=False)
