"""Rule compare_fluctuations: each Fourier shell's excess per velocity component in the DEM, the box DSMC and
linear fluctuating hydrodynamics, per time window (fluctuations.csv), and its figure."""

from hcs_pipeline.analysis.fluctuations import fluctuation_windows, predicted_excess
from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.report.plots import plot_fluctuations
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import case_runs, case_table, write_table

start(snakemake.log[0])
settings = snakemake.params.settings
case = settings["case"]
setup = setup_of(settings)
runs = case_runs(dict(zip(case["seeds"], snakemake.input.runs, strict=True)), settings, case)
dem = [frame for frame, _ in runs.values()]
box = case_table(snakemake.input.box, settings)
t = dem[0]["t_over_tauc0"].to_numpy()
coefficients = ("table_I",) if setup.restitution.constant else ("table_I", "first_sonine")
predictions = {name: predicted_excess(setup, t, name) for name in coefficients}
silent = predicted_excess(setup, t, "table_I", noise=0.0)
table = fluctuation_windows(case["name"], dem, box, predictions, case["t_max"], silent)
write_table(table, snakemake.output.table, snakemake.input)
plot_fluctuations(case["name"], dem, box, predictions, snakemake.output.figure)
stamp_made(snakemake.output.figure, snakemake.input)
