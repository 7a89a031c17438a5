"""Rule render_report: results/report/index.html, one self-contained file."""

import sys
from pathlib import Path

import pandas as pd

from hcs_pipeline.config.settings import case_input
from hcs_pipeline.report.builder import (
    build_report,
    case_table,
    contact_energy_table,
    git_commit,
    liggghts_version,
    run_statistics,
)
from hcs_pipeline.rundata.tables import case_ensemble, case_origin

sys.stderr = open(snakemake.log[0], "w")
config = snakemake.params.config
inp = snakemake.input
params = snakemake.params
names = [c["name"] for c in config["cases"]]
ensembles = [case_ensemble(case_input(inp, "ensemble", c["name"]), config, c) for c in config["cases"]]
figures = {name: [(case_input(inp, "evolution_figure", name), "T/T0, a2, a3 against time")] for name in names}
for name in params.viscoelastic:
    figures[name].append(
        (
            case_input(inp, "attribution_figure", name),
            "T over the Boltzmann solution (DSMC), a2 and a3 with every theory variant",
        )
    )
for name in names:
    figures[name].append((case_input(inp, "collision_figure", name), "the collisions against molecular chaos"))
runs = [(case, seed, f"{case['name']}/{seed}") for case in config["cases"] for seed in case["seeds"]]
html_text = build_report(
    config=config,
    warnings=params.warnings,
    cases=case_table(config, ensembles),
    contact_energy=contact_energy_table(config, ensembles),
    comparison=pd.read_csv(inp.comparison),
    case_figures=figures,
    summary_figure=inp.summary_figure,
    restitution=pd.read_csv(inp.restitution),
    restitution_png=inp.restitution_png,
    timestep=pd.read_csv(inp.timestep),
    runs=run_statistics(
        [case_input(inp, "stats", run) for _, _, run in runs],
        [case_input(inp, "benchmark", run) for _, _, run in runs],
        [case_origin(config, case, seed) for case, seed, _ in runs],
    ),
    liggghts=liggghts_version(Path(case_input(inp, "log", runs[0][2])).read_text(errors="replace")),
    commit=git_commit(Path(snakemake.scriptdir)),
    attribution=pd.read_csv(inp.attribution),
    beyond=pd.read_csv(inp.beyond),
    controls={
        name: (ensemble, pd.read_csv(case_input(inp, "theory", name)))
        for name, ensemble in zip(names, ensembles, strict=True)
        if name in params.controls
    },
    claims=pd.read_csv(inp.claims),
    extrapolation=pd.read_csv(inp.extrapolation),
    extrapolation_figures={name: case_input(inp, "extrapolation_figure", name) for name in params.families},
    control_sweeps={name: pd.read_csv(case_input(inp, "control_sweep", name)) for name in params.controls},
    transport=pd.read_csv(inp.transport[0]) if inp.transport else None,
    transport_figure=inp.transport[1] if inp.transport else None,
)
Path(snakemake.output[0]).write_text(html_text)
