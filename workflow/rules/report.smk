rule plot_summary:
    input:
        attribution="results/hcs/attribution.csv",
        beyond="results/hcs/beyond.csv",
    output:
        figure=report("results/report/summary.png", caption="../report/summary.rst", category="Summary"),
        stamp=stamp_of("results/report/summary.png"),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/plot_summary/summary.log",
    script:
        "../scripts/plot_summary.py"


rule render_report:
    input:
        unpack(
            by_case(
                CASES,
                ensemble="results/hcs/{case}/ensemble.csv",
                theory="results/hcs/{case}/theory.csv",
                evolution_figure="results/hcs/{case}/evolution.png",
                collision_figure="results/hcs/{case}/collisions.png",
                fluctuations="results/hcs/{case}/fluctuations.csv",
                fluctuation_figure="results/hcs/{case}/fluctuations.png",
            )
        ),
        unpack(by_case(VISCOELASTIC_CASES, attribution_figure="results/hcs/{case}/attribution.png")),
        unpack(by_case(FAMILIES, extrapolation_figure="results/hcs/{case}/extrapolation.png")),
        unpack(by_case(CONTROL_CASES, control_sweep=lambda case: control_sweep_of(case)[0])),
        unpack(
            by_run(
                stats="results/hcs/{case}/seed{seed}/run.json",
                log="results/hcs/{case}/seed{seed}/engine.log",
                benchmark="results/benchmarks/run_hcs/{case}_seed{seed}.tsv",
            )
        ),
        restitution="results/contact/restitution.csv",
        restitution_png="results/contact/restitution.png",
        timestep="results/contact/timestep.csv",
        comparison="results/hcs/comparison.csv",
        attribution="results/hcs/attribution.csv",
        beyond="results/hcs/beyond.csv",
        beyond_limits="results/hcs/beyond_limits.csv",
        beyond_timestep="results/hcs/beyond_timestep.csv",
        zeta="results/hcs/zeta.csv",
        summary="results/hcs/summary.csv",
        summary_figure="results/report/summary.png",
        templates=[str(ROOT / "workflow/templates" / name) for name in ("report.html.j2", "macros.html.j2")],
        claims="results/hcs/claims.csv",
        extrapolation="results/hcs/extrapolation.csv",
        transport=TRANSPORT_OUTPUTS,
        instability=INSTABILITY_OUTPUTS,
        engines=ENGINE_OUTPUTS,
    output:
        "results/report/index.html",
    params:
        config=config,
        viscoelastic=VISCOELASTIC_CASES,
        controls=CONTROL_CASES,
        families=list(FAMILIES),
        warnings=CONFIG_WARNINGS,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/render_report/index.log",
    script:
        "../scripts/render_report.py"
