"""Rule analyze_beyond_boltzmann: part (iv) of every case split into its measured shares (beyond.csv), their
hard-sphere, dilute limits over the cases that differ only in packing fraction and stiffness, and their
extrapolation to dt -> 0 over the cases that differ only in the time step."""

import pandas as pd

from hcs_pipeline.analysis.attribution import attribution_times
from hcs_pipeline.analysis.beyond import beyond_boltzmann, beyond_limits, timestep_series
from hcs_pipeline.config.settings import case_input, setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import case_ensemble, case_runs, case_table, write_table

start(snakemake.log[0])
inp = snakemake.input
tables = []
for name, settings in snakemake.params.settings.items():
    seeds = settings["case"]["seeds"]
    runs = case_runs({seed: case_input(inp, "runs", f"{name}/{seed}") for seed in seeds}, settings, settings["case"])
    tables.append(
        beyond_boltzmann(
            name,
            case_ensemble(case_input(inp, "ensemble", name), settings, settings["case"]),
            case_table(case_input(inp, "dsmc", name), settings),
            case_table(case_input(inp, "dsmc_size", name), settings),
            attribution_times(settings["case"]["t_max"]),
            case_table(case_input(inp, "box", name), settings),
            setup=setup_of(settings),
            pairs=case_table(case_input(inp, "pairs", name), settings),
            runs=[frame for frame, _ in runs.values()],
        )
    )
beyond = pd.concat(tables, ignore_index=True)
write_table(beyond, snakemake.output.beyond, inp)
write_table(beyond_limits(beyond, snakemake.params.settings), snakemake.output.limits, inp)
write_table(timestep_series(beyond, snakemake.params.settings), snakemake.output.timestep, inp)
