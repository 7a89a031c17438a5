"""Rule compare_cooling_coefficient: Table I's zeta row against the DEM's counted collisions, the first Sonine
approximation and the homogeneous DSMC, per case and window (zeta.csv)."""

import pandas as pd

from hcs_pipeline.analysis.cooling_coefficient import cooling_table
from hcs_pipeline.config.settings import case_input, setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import realised_epsilon
from hcs_pipeline.rundata.tables import case_runs, case_table, write_table

start(snakemake.log[0])
inp = snakemake.input
tables = []
for name, settings in snakemake.params.settings.items():
    case = settings["case"]
    setup = setup_of(settings)
    runs = case_runs({seed: case_input(inp, "runs", f"{name}/{seed}") for seed in case["seeds"]}, settings, case)
    epsilon = realised_epsilon(case_input(inp, "control_sweep", name)) if setup.restitution.constant else None
    dsmc = case_table(case_input(inp, "dsmc", name), settings)
    frames = [frame for frame, _ in runs.values()]
    tables.append(cooling_table(name, frames, dsmc, setup, setup.restitution.law(epsilon), snakemake.params.window))
write_table(pd.concat(tables, ignore_index=True), snakemake.output.table, inp)
