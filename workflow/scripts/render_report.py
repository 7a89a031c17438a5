"""Rule render_report: results/report/index.html, one self-contained file.

Each template variable is one section, made by its builder in hcs_pipeline.report.builder from the tables
the analysis wrote; a new section is a builder there, a block in workflow/templates/report.html.j2, and a
line here."""

from pathlib import Path

from hcs_pipeline.config.settings import case_input
from hcs_pipeline.engine.job import start
from hcs_pipeline.report import builder as b
from hcs_pipeline.rundata.provenance import verify_made
from hcs_pipeline.rundata.tables import case_ensemble, case_origin, read_table

start(snakemake.log[0])
config = snakemake.params.config
inp = snakemake.input
params = snakemake.params
names = [c["name"] for c in config["cases"]]
for figure in (path for path in inp if path.endswith(".png")):  # every figure checked, as every table
    verify_made(figure)
beyond, comparison = read_table(inp.beyond), read_table(inp.comparison)  # each read (and verified) once
ensembles = [case_ensemble(case_input(inp, "ensemble", c["name"]), config, c) for c in config["cases"]]
cases = b.case_table(config, ensembles)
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
run_table = b.run_statistics(
    [case_input(inp, "stats", run) for _, _, run in runs],
    [case_input(inp, "benchmark", run) for _, _, run in runs],
    [case_origin(config, case, seed) for case, seed, _ in runs],
)
sections = {
    "commit": b.git_commit(Path(snakemake.scriptdir)),
    "engine_versions": b.engine_versions(
        Path(case_input(inp, "log", run)).read_text(errors="replace") for _, _, run in runs
    ),
    "warnings": [*params.warnings, *b.homogeneity_warnings(cases)],
    "summary": b.summary_table(read_table(inp.summary)),
    "summary_figure": b.embedded_figure(inp.summary_figure),
    "case_figures": b.case_figures_section(figures),
    "why": b.why_section(read_table(inp.attribution), dict(zip(names, cases["delta"], strict=True))),
    "beyond": b.beyond_section(beyond, read_table(inp.beyond_limits), read_table(inp.beyond_timestep)),
    "fluctuations": b.fluctuations_section(
        {name: read_table(case_input(inp, "fluctuations", name)) for name in names},
        {name: case_input(inp, "fluctuation_figure", name) for name in names},
        beyond,
    ),
    "control": b.control_section(
        comparison, {name: read_table(case_input(inp, "control_sweep", name)) for name in params.controls}
    ),
    "extrapolation": b.extrapolation_section(
        read_table(inp.extrapolation), {name: case_input(inp, "extrapolation_figure", name) for name in params.families}
    ),
    "claims": b.table(read_table(inp.claims), 3),
    "contact_energy": b.contact_energy_section(b.contact_energy_table(config, ensembles)),
    "cooling": b.cooling_section(read_table(inp.zeta)),
    "transport": b.transport_section(read_table(inp.transport[0]), inp.transport[1]) if inp.transport else None,
    "instability": (
        b.instability_section(read_table(inp.instability[1]), *inp.instability[2:4]) if inp.instability else None
    ),
    "engines": (b.engines_section(read_table(inp.engines[1]), read_table(inp.engines[2])) if inp.engines else None),
    "verdict": b.verdict_section(config["comparison"], comparison),
    "cases": b.cases_section(cases),
    "contact": b.contact_section(read_table(inp.restitution), inp.restitution_png, read_table(inp.timestep)),
    "coefficients": b.coefficients_section(),
    "provenance": b.provenance_section(run_table, config["adaptive_time_step"]),
    "config_yaml": b.config_section(config),
}
Path(snakemake.output[0]).write_text(b.render(sections))
