"""Rule attribute_differences: DEM - paper split into its parts, per case and time (attribution.csv)."""

import pandas as pd

from hcs_pipeline.analysis.attribution import attribution
from hcs_pipeline.config.settings import case_input
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import case_ensemble, case_table, read_table, write_table

start(snakemake.log[0])
inp, params = snakemake.input, snakemake.params
beyond = read_table(inp.beyond)
tables = [
    attribution(
        name,
        case_ensemble(case_input(inp, "ensemble", name), settings, settings["case"]),
        read_table(case_input(inp, "theory", name)),
        *(case_table(case_input(inp, kind, name), settings) for kind in ("dsmc_exact", "dsmc_series")),
        family=read_table(case_input(inp, "family", name)) if name in params.families else None,  # base: its fit
        beyond=beyond[beyond["case"] == name],
    )
    for name, settings in params.cases.items()  # the viscoelastic cases
]
write_table(pd.concat(tables, ignore_index=True), snakemake.output.table, inp)
