"""Rule predict_theory: every theory variant with the case's delta (or constant epsilon) and measured a2(0)."""

from hcs_pipeline.analysis.compare import predict
from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import realised_epsilon
from hcs_pipeline.rundata.tables import case_ensemble, write_table
from theory.hcs import constant_restitution_variants

start(snakemake.log[0])
settings = snakemake.params.settings
setup = setup_of(settings)
ensemble = case_ensemble(snakemake.input.ensemble, settings, settings["case"])
grid, a2_0 = ensemble["t_over_tauc0"], ensemble["a2"].iloc[0]
if setup.restitution.constant:  # the control gas, at the epsilon its contact realises
    theory = constant_restitution_variants(
        realised_epsilon(snakemake.input.restitution[0]), grid, a2_0, setup.dimension
    )
else:
    theory = predict(setup.delta, grid, a2_0, setup.dimension)
write_table(theory, snakemake.output.table, snakemake.input)
