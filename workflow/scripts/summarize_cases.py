"""Rule summarize_cases: the first screen's numbers per case (results/hcs/summary.csv)."""

import pandas as pd

from hcs_pipeline.analysis.summary import case_summary
from hcs_pipeline.config.settings import case_input
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import case_ensemble

start(snakemake.log[0])
inp, settings = snakemake.input, snakemake.params.settings
controls = {
    name: (
        case_ensemble(case_input(inp, "ensemble", name), settings[name], settings[name]["case"]),
        pd.read_csv(case_input(inp, "theory", name)),
    )
    for name in snakemake.params.controls
}
summary = case_summary(list(settings), pd.read_csv(inp.attribution), pd.read_csv(inp.beyond), controls)
summary.to_csv(snakemake.output[0], index=False)
