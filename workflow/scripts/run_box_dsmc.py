"""Rule run_box_dsmc: the Boltzmann gas in the case's own periodic box (theory.dsmc_box), per seed and sample:
its Fourier shells' excess and its flow share at the DEM's N (analysis.fluctuations.run_box_dsmc)."""

import logging

from hcs_pipeline.analysis.fluctuations import run_box_dsmc
from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import realised_epsilon
from hcs_pipeline.rundata.provenance import stamp
from hcs_pipeline.rundata.tables import case_origin, case_table
from theory.laws import restitution_law

start(snakemake.log[0])
settings = snakemake.params.settings
setup = setup_of(settings)
box = snakemake.params.box
epsilon = realised_epsilon(snakemake.input.restitution[0]) if snakemake.input.restitution else None
out = run_box_dsmc(
    setup,
    settings["case"]["t_max"],
    restitution_law(snakemake.params.law, epsilon),
    range(1, box["seeds"] + 1),
    settings["sampling_interval"],
    box,
    case_table(snakemake.input.reference, settings),
)
logging.getLogger(__name__).info(
    f"box DSMC {setup.name}: L / l0 = {out.attrs['box']:.4g}, {out.attrs['cells']}^{setup.dimension} cells, "
    f"N' = {out.attrs['simulated']} for the DEM's N = {setup.particles}, seeds 1-{box['seeds']}"
)
out.to_csv(snakemake.output.table, index=False)
stamp(snakemake.output.table, case_origin(settings, settings["case"]))
