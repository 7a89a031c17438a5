"""Rule compare_engines: every cross-checked case's runs in LAMMPS against its runs in LIGGGHTS, seed by seed
(hcs_pipeline.analysis.engine_check), with each engine's cost; the timeseries' stamps and the runs' seals
checked first."""

import pandas as pd

from hcs_pipeline.analysis.engine_check import costs, paired, summary
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.provenance import verify_run
from hcs_pipeline.rundata.tables import case_origin, case_timeseries, write_table

start(snakemake.log[0])
inp = snakemake.input
windows = {name: tuple(window) for name, window in snakemake.params.windows.items()}
series, summaries = [], []
for name, by_engine in snakemake.params.settings.items():
    case = by_engine["liggghts"]["case"]
    runs, stats, jobs = {}, {}, {}
    for engine, settings in by_engine.items():
        runs[engine] = [
            case_timeseries(inp[f"timeseries_{engine}/{name}/{seed}"], settings, settings["case"], seed)[0]
            for seed in case["seeds"]
        ]
        stats[engine] = [
            verify_run(inp[f"stats_{engine}/{name}/{seed}"], case_origin(settings, settings["case"], seed))
            for seed in case["seeds"]
        ]
        jobs[engine] = [
            float(pd.read_csv(inp[f"job_{engine}/{name}/{seed}"], sep="\t")["s"].iloc[0]) for seed in case["seeds"]
        ]
    series.append(paired(runs["lammps"], runs["liggghts"]).assign(case=name))
    cost = costs(stats["lammps"], stats["liggghts"], jobs["lammps"], jobs["liggghts"])
    summaries.append(summary(runs["lammps"], runs["liggghts"], windows).assign(case=name, **cost))
first = ["case"]
for frames, output in ((series, snakemake.output.paired), (summaries, snakemake.output.summary)):
    table = pd.concat(frames)
    write_table(table[first + [c for c in table.columns if c not in first]], output, inp)
