"""Rule plot_attribution: DEM, DSMC and every theory variant of one case (T/T0 as a ratio to DSMC)."""

from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.report.plots import plot_attribution
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import case_ensemble, case_table, read_table

start(snakemake.log[0])
setup = setup_of(snakemake.params.settings)
inp = snakemake.input
settings = snakemake.params.settings
plot_attribution(
    case_ensemble(inp.ensemble, settings, settings["case"]),
    read_table(inp.theory),
    case_table(inp.dsmc_exact, settings),
    case_table(inp.dsmc_series, settings),
    f"{setup.name}: delta = {setup.delta:.3g}",
    snakemake.output.figure,
)
stamp_made(snakemake.output.figure, snakemake.input)
