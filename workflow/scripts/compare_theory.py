"""Rule compare_theory: deviations of the simulations from each theory and DSMC, per case and window."""

import pandas as pd

from hcs_pipeline.analysis.compare import compare, compare_limit, with_dsmc
from hcs_pipeline.config.settings import case_input
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.homogeneity import homogeneous_until
from hcs_pipeline.rundata.tables import case_ensemble, case_table, read_table, write_table

start(snakemake.log[0])
inp, params = snakemake.input, snakemake.params
windows = params.comparison
tables = []
for name, settings in params.cases.items():
    case = settings["case"]
    dsmc = {law: case_table(case_input(inp, f"dsmc_{law}", name), settings) for law in params.dsmc_laws[name]}
    reference = with_dsmc(read_table(case_input(inp, "theory", name)), dsmc)
    ens = case_ensemble(case_input(inp, "ensemble", name), settings, case)
    until = homogeneous_until(ens, case["dimension"])
    tables.append(compare(name, ens, reference, windows["early_window"], windows["late_window_start"], until))
    if name in params.families:  # the family's DEM extrapolated to the theory's limit
        limit = read_table(case_input(inp, "family", name))
        tables.append(compare_limit(name, limit, reference, len(case["seeds"])))
write_table(pd.concat(tables, ignore_index=True), snakemake.output.table, inp)
