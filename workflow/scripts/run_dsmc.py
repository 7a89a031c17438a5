"""Rules run_dsmc and run_dsmc_at_size: the Boltzmann-Enskog reference of one case with one restitution
law (theory.dsmc), at the reference N or at the case's own."""

from hcs_pipeline.analysis.dsmc_reference import run_dsmc
from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import realised_epsilon
from hcs_pipeline.rundata.provenance import stamp
from hcs_pipeline.rundata.tables import case_origin

start(snakemake.log[0])
settings = snakemake.params.settings
setup = setup_of(settings)
reference = snakemake.params.dsmc
out = run_dsmc(
    setup,
    settings["case"]["t_max"],
    snakemake.params.law,
    reference["particles"],
    range(1, reference["seeds"] + 1),
    settings["sampling_interval"],
    epsilon=realised_epsilon(snakemake.input.restitution[0]) if snakemake.input.restitution else None,
    diagnosed=snakemake.params.diagnosed,
)
out.to_csv(snakemake.output.table, index=False)
stamp(snakemake.output.table, case_origin(settings, settings["case"]))
