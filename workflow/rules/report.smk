rule plot_summary:
    input:
        attribution="results/hcs/attribution.csv",
        beyond="results/hcs/beyond.csv",
    output:
        report("results/report/summary.png", caption="../report/summary.rst", category="Summary"),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/plot_summary/summary.log",
    script:
        "../scripts/plot_summary.py"


rule render_report:
    input:
        restitution="results/contact/restitution.csv",
        restitution_png="results/contact/restitution.png",
        timestep="results/contact/timestep.csv",
        comparison="results/hcs/comparison.csv",
        attribution="results/hcs/attribution.csv",
        beyond="results/hcs/beyond.csv",
        summary_figure="results/report/summary.png",
        theories=expand("results/hcs/{case}/theory.csv", case=CASES),
        templates=[str(ROOT / "workflow/templates" / name) for name in ("report.html.j2", "macros.html.j2")],
        collision_figures=expand("results/hcs/{case}/collisions.png", case=CASES),
        claims="results/hcs/claims.csv",
        extrapolation="results/hcs/extrapolation.csv",
        extrapolation_figures=expand("results/hcs/{family}/extrapolation.png", family=FAMILIES),
        attribution_figures=expand("results/hcs/{case}/attribution.png", case=VISCOELASTIC_CASES),
        control_sweeps=[path for case in CASES for path in control_sweep_of(case)],
        figures=expand("results/hcs/{case}/evolution.png", case=CASES),
        ensembles=expand("results/hcs/{case}/ensemble.csv", case=CASES),
        stats=[f"results/hcs/{c}/seed{s}/run.json" for c in CASES for s in seeds_of(c)],
        logs=[f"results/hcs/{c}/seed{s}/log.liggghts" for c in CASES for s in seeds_of(c)],
        benchmarks=[f"results/benchmarks/run_hcs/{c}_seed{s}.tsv" for c in CASES for s in seeds_of(c)],
        initial=[f"results/hcs/{c}/seed{s}/initial.json" for c in CASES for s in seeds_of(c)],
        transport=TRANSPORT_OUTPUTS,
    output:
        "results/report/index.html",
    params:
        config=config,
        viscoelastic=VISCOELASTIC_CASES,
        controls=[c for c in CASES if is_control(c)],
        families=list(FAMILIES),
        warnings=CONFIG_WARNINGS,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/render_report/index.log",
    script:
        "../scripts/render_report.py"
