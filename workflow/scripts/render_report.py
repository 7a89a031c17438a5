"""Rule render_report: results/report/index.html, one self-contained file."""
import sys
from pathlib import Path

import pandas as pd

from hcs_pipeline.config import case_ensemble, case_setup
from hcs_pipeline.report import build_report, git_commit, liggghts_version, run_statistics

sys.stderr = open(snakemake.log[0], "w")
config = snakemake.params.config
inp = snakemake.input
rows = []
for case, ensemble_path in zip(config["cases"], inp.ensembles):
    setup = case_setup(config, case)
    ensemble = case_ensemble(ensemble_path, config, case)
    rows.append({"case": setup.name, "delta": setup.delta, "A [s]": setup.material.A,
                 "packing fraction": setup.packing_fraction, "g2": setup.g2, "N": setup.particles,
                 "seeds": len(case["seeds"]), "t_max [tau_c(0)]": case["t_max"], "dt [s]": setup.dt,
                 "steps": setup.steps, "eps(v_T(0))": setup.initial_restitution,
                 "collision / free time": setup.collision_to_free_time,
                 "contact fraction": ensemble["contact_fraction"].mean(),
                 "a2(0) measured": ensemble["a2"].iloc[0], "T/T0 at end": ensemble["T_over_T0"].iloc[-1]})
figures = {c["name"]: f for c, f in zip(config["cases"], inp.figures)}
attribution_figures = {c["name"]: f for c, f in zip(config["cases"], inp.attribution_figures)}
html_text = build_report(
    config=config, warnings=snakemake.params.warnings, cases=pd.DataFrame(rows),
    comparison=pd.read_csv(inp.comparison), figures=figures,
    restitution=pd.read_csv(inp.restitution), restitution_png=inp.restitution_png,
    timestep=pd.read_csv(inp.timestep), runs=run_statistics(inp.stats, inp.benchmarks),
    liggghts=liggghts_version(Path(inp.logs[0]).read_text(errors="replace")),
    commit=git_commit(Path(snakemake.scriptdir)), attribution=pd.read_csv(inp.attribution),
    attribution_figures=attribution_figures)
Path(snakemake.output[0]).write_text(html_text)
