"""Rule plot_case: T/T0 and a2 of one case, simulation against the theories."""

from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.report.plots import plot_case
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import case_ensemble, read_table

start(snakemake.log[0])
setup = setup_of(snakemake.params.settings)
title = f"{setup.name}: delta = {setup.delta:.3g}, packing fraction {setup.packing_fraction:g}, N = {setup.particles}"
settings = snakemake.params.settings
plot_case(
    case_ensemble(snakemake.input.ensemble, settings, settings["case"]),
    read_table(snakemake.input.theory),
    title,
    snakemake.params.short_window,
    snakemake.output.figure,
)
stamp_made(snakemake.output.figure, snakemake.input)
