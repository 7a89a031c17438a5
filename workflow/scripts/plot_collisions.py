"""Rule plot_collisions: the collision frequency and impact moments of one case against molecular chaos."""

from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.report.plots import plot_collisions
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import case_ensemble

start(snakemake.log[0])
settings = snakemake.params.settings
setup = setup_of(settings)
plot_collisions(
    case_ensemble(snakemake.input.ensemble, settings, settings["case"]),
    f"{setup.name}: the collisions against molecular chaos (phi = {setup.packing_fraction:g}, N = {setup.particles})",
    snakemake.output.figure,
)
stamp_made(snakemake.output.figure, snakemake.input)
