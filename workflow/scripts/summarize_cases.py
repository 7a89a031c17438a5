"""Rule summarize_cases: the first screen's numbers per case (results/hcs/summary.csv)."""

from hcs_pipeline.analysis.summary import case_summary
from hcs_pipeline.config.settings import case_input
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import case_ensemble, read_table, write_table

start(snakemake.log[0])
inp, settings = snakemake.input, snakemake.params.settings
controls = {
    name: (
        case_ensemble(case_input(inp, "ensemble", name), settings[name], settings[name]["case"]),
        read_table(case_input(inp, "theory", name)),
    )
    for name in snakemake.params.controls
}
summary = case_summary(list(settings), read_table(inp.attribution), read_table(inp.beyond), controls)
write_table(summary, snakemake.output.table, inp)
