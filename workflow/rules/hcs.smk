rule make_initial_state:
    output:
        data="results/hcs/{case}/seed{seed}/initial.data",
        summary="results/hcs/{case}/seed{seed}/initial.json",
    params:
        settings=case_settings,
        summary_format=SUMMARY_FORMAT,  # a new format remakes the summaries of older checkouts
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/make_initial_state/{case}_seed{seed}.log",
    script:
        "../scripts/make_initial_state.py"


rule run_hcs:
    input:
        data="results/hcs/{case}/seed{seed}/initial.data",
        initial="results/hcs/{case}/seed{seed}/initial.json",
        deck=case_deck("in.hcs"),
    output:
        moments="results/hcs/{case}/seed{seed}/moments.txt",
        log="results/hcs/{case}/seed{seed}/engine.log",
        stats="results/hcs/{case}/seed{seed}/run.json",
        collisions="results/hcs/{case}/seed{seed}/collisions.csv.gz",
        pairs="results/hcs/{case}/seed{seed}/pair_distances.csv",
    params:
        settings=run_settings,
        vtk_every=config["vtk_every"],
        checkpoint_minutes=config["checkpoint_minutes"],
    threads: config["mpi_ranks"]
    resources:
        tasks=config["mpi_ranks"],
        **MPI_LAUNCHER,
        runtime=lambda wildcards, attempt: runtime_minutes(run_setup(wildcards), config["mpi_ranks"], attempt),
        mem_mb=lambda wildcards: math.ceil(liggghts_bytes(run_setup(wildcards)) / 2**20),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/run_hcs/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/run_hcs/{case}_seed{seed}.tsv"
    script:
        "../scripts/run_hcs.py"


rule extract_moments:
    input:
        moments="results/hcs/{case}/seed{seed}/moments.txt",
        initial="results/hcs/{case}/seed{seed}/initial.json",
        collisions="results/hcs/{case}/seed{seed}/collisions.csv.gz",
        pairs="results/hcs/{case}/seed{seed}/pair_distances.csv",
        stats="results/hcs/{case}/seed{seed}/run.json",
        restitution=control_sweep,
    output:
        timeseries="results/hcs/{case}/seed{seed}/timeseries.csv",
        stamp="results/hcs/{case}/seed{seed}/timeseries.csv.origin.json",
    params:
        settings=run_settings,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/extract_moments/{case}_seed{seed}.log",
    script:
        "../scripts/extract_moments.py"


rule average_seeds:
    input:
        runs_of("results/hcs/{case}/seed{seed}/timeseries.csv"),
    output:
        ensemble="results/hcs/{case}/ensemble.csv",
        stamp="results/hcs/{case}/ensemble.csv.origin.json",
    params:
        settings=case_settings,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/average_seeds/{case}.log",
    script:
        "../scripts/average_seeds.py"


rule run_dsmc:
    input:
        restitution=control_sweep,
    output:
        table="results/hcs/{case}/dsmc_{law}.csv",
        stamp="results/hcs/{case}/dsmc_{law}.csv.origin.json",
    params:
        settings=case_settings,
        dsmc=config["dsmc"],
        law=lambda wildcards: wildcards.law,
        diagnosed=False,
        code=code_of("run_dsmc.py"),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/run_dsmc/{case}_{law}.log",
    benchmark:
        "results/benchmarks/run_dsmc/{case}_{law}.tsv"
    script:
        "../scripts/run_dsmc.py"


rule run_dsmc_at_size:
    input:
        restitution=control_sweep,
    output:
        table="results/hcs/{case}/dsmc_size.csv",
        stamp="results/hcs/{case}/dsmc_size.csv.origin.json",
    params:
        settings=case_settings,
        dsmc=lambda wildcards: size_reference(config["dsmc"], CASES[wildcards.case]["particles"], len(seeds_of(wildcards.case))),
        law=lambda wildcards: dsmc_laws(wildcards.case)[0],
        # the DEM's collision diagnostics, for the same N: what the DEM's shares are measured against
        diagnosed=True,
        code=code_of("run_dsmc.py"),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/run_dsmc_at_size/{case}.log",
    benchmark:
        "results/benchmarks/run_dsmc_at_size/{case}.tsv"
    script:
        "../scripts/run_dsmc.py"


rule run_box_dsmc:
    input:
        restitution=control_sweep,
        reference=lambda wildcards: dsmc_files(wildcards.case)[0],
    output:
        table="results/hcs/{case}/box_dsmc.csv",
        stamp="results/hcs/{case}/box_dsmc.csv.origin.json",
    params:
        settings=case_settings,
        box=config["box_dsmc"],
        law=lambda wildcards: dsmc_laws(wildcards.case)[0],
        code=code_of("run_box_dsmc.py"),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/run_box_dsmc/{case}.log",
    benchmark:
        "results/benchmarks/run_box_dsmc/{case}.tsv"
    script:
        "../scripts/run_box_dsmc.py"


rule compare_fluctuations:
    input:
        runs=runs_of("results/hcs/{case}/seed{seed}/timeseries.csv"),
        box="results/hcs/{case}/box_dsmc.csv",
    output:
        table="results/hcs/{case}/fluctuations.csv",
        stamp=stamp_of("results/hcs/{case}/fluctuations.csv"),
        figure="results/hcs/{case}/fluctuations.png",
        figure_stamp=stamp_of("results/hcs/{case}/fluctuations.png"),
    params:
        settings=case_settings,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/compare_fluctuations/{case}.log",
    script:
        "../scripts/compare_fluctuations.py"


rule collide_isolated_pairs:
    input:
        deck=case_deck("in.hcs"),
        reference=lambda wildcards: dsmc_files(wildcards.case)[0],
    output:
        table="results/hcs/{case}/isolated_collisions.csv",
        stamp=stamp_of("results/hcs/{case}/isolated_collisions.csv"),
    params:
        settings=run_settings,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/collide_isolated_pairs/{case}.log",
    benchmark:
        "results/benchmarks/collide_isolated_pairs/{case}.tsv"
    script:
        "../scripts/collide_isolated_pairs.py"


rule analyze_beyond_boltzmann:
    input:
        unpack(by_run(runs="results/hcs/{case}/seed{seed}/timeseries.csv")),
        unpack(
            by_case(
                CASES,
                ensemble="results/hcs/{case}/ensemble.csv",
                dsmc=lambda case: dsmc_files(case)[0],
                dsmc_size="results/hcs/{case}/dsmc_size.csv",
                box="results/hcs/{case}/box_dsmc.csv",
                pairs="results/hcs/{case}/isolated_collisions.csv",
            )
        ),
    output:
        beyond=report("results/hcs/beyond.csv", caption="../report/beyond.rst", category="Comparison"),
        limits="results/hcs/beyond_limits.csv",
        timestep="results/hcs/beyond_timestep.csv",
        beyond_stamp=stamp_of("results/hcs/beyond.csv"),
        limits_stamp=stamp_of("results/hcs/beyond_limits.csv"),
        timestep_stamp=stamp_of("results/hcs/beyond_timestep.csv"),
    params:
        settings=settings_by_case(CASES),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/analyze_beyond_boltzmann/beyond.log",
    script:
        "../scripts/analyze_beyond_boltzmann.py"


rule compare_cooling_coefficient:
    input:
        unpack(by_run(runs="results/hcs/{case}/seed{seed}/timeseries.csv")),
        unpack(by_case(CASES, dsmc=lambda case: dsmc_files(case)[0])),
        unpack(by_case(CONTROL_CASES, control_sweep=lambda case: control_sweep_of(case)[0])),
    output:
        table=report("results/hcs/zeta.csv", caption="../report/zeta.rst", category="Comparison"),
        stamp=stamp_of("results/hcs/zeta.csv"),
    params:
        settings=settings_by_case(CASES),
        window=config["comparison"]["cooling_window"],
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/compare_cooling_coefficient/zeta.log",
    script:
        "../scripts/compare_cooling_coefficient.py"


rule summarize_cases:
    input:
        unpack(by_case(CONTROL_CASES, ensemble="results/hcs/{case}/ensemble.csv", theory="results/hcs/{case}/theory.csv")),
        attribution="results/hcs/attribution.csv",
        beyond="results/hcs/beyond.csv",
    output:
        table="results/hcs/summary.csv",
        stamp=stamp_of("results/hcs/summary.csv"),
    params:
        settings=settings_by_case(CASES),
        controls=CONTROL_CASES,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/summarize_cases/summary.log",
    script:
        "../scripts/summarize_cases.py"


rule plot_collisions:
    input:
        ensemble="results/hcs/{case}/ensemble.csv",
    output:
        figure=report("results/hcs/{case}/collisions.png", caption="../report/collisions.rst",
                      category="Beyond Boltzmann", subcategory="{case}"),
        stamp=stamp_of("results/hcs/{case}/collisions.png"),
    params:
        settings=case_settings,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/plot_collisions/{case}.log",
    script:
        "../scripts/plot_collisions.py"


rule predict_theory:
    input:
        ensemble="results/hcs/{case}/ensemble.csv",
        restitution=control_sweep,
    output:
        table="results/hcs/{case}/theory.csv",
        stamp=stamp_of("results/hcs/{case}/theory.csv"),
    params:
        settings=case_settings,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/predict_theory/{case}.log",
    script:
        "../scripts/predict_theory.py"


rule compare_theory:
    input:
        unpack(by_case(CASES, ensemble="results/hcs/{case}/ensemble.csv", theory="results/hcs/{case}/theory.csv")),
        unpack(dsmc_by_case(CASES)),
        unpack(by_case(FAMILIES, family="results/hcs/{case}/extrapolation.csv")),
    output:
        table=report("results/hcs/comparison.csv", caption="../report/comparison.rst", category="Comparison"),
        stamp=stamp_of("results/hcs/comparison.csv"),
    params:
        cases=settings_by_case(CASES),
        families=list(FAMILIES),
        dsmc_laws={case: dsmc_laws(case) for case in CASES},
        comparison=config["comparison"],
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/compare_theory/comparison.log",
    script:
        "../scripts/compare_theory.py"


rule plot_case:
    input:
        ensemble="results/hcs/{case}/ensemble.csv",
        theory="results/hcs/{case}/theory.csv",
    output:
        figure=report("results/hcs/{case}/evolution.png", caption="../report/evolution.rst",
                      category="Homogeneous cooling", subcategory="{case}"),
        stamp=stamp_of("results/hcs/{case}/evolution.png"),
    params:
        settings=case_settings,
        short_window=4 * config["comparison"]["early_window"],
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/plot_case/{case}.log",
    script:
        "../scripts/plot_case.py"


rule attribute_differences:
    input:
        unpack(
            by_case(
                VISCOELASTIC_CASES,
                ensemble="results/hcs/{case}/ensemble.csv",
                theory="results/hcs/{case}/theory.csv",
                dsmc_exact="results/hcs/{case}/dsmc_exact.csv",
                dsmc_series="results/hcs/{case}/dsmc_series.csv",
            )
        ),
        unpack(by_case(FAMILIES, family="results/hcs/{case}/extrapolation.csv")),
        beyond="results/hcs/beyond.csv",
    output:
        table=report("results/hcs/attribution.csv", caption="../report/attribution.rst", category="Comparison"),
        stamp=stamp_of("results/hcs/attribution.csv"),
    params:
        cases=settings_by_case(VISCOELASTIC_CASES),
        families=list(FAMILIES),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/attribute_differences/attribution.log",
    script:
        "../scripts/attribute_differences.py"


rule plot_attribution:
    input:
        ensemble="results/hcs/{case}/ensemble.csv",
        theory="results/hcs/{case}/theory.csv",
        dsmc_exact="results/hcs/{case}/dsmc_exact.csv",
        dsmc_series="results/hcs/{case}/dsmc_series.csv",
    output:
        figure=report("results/hcs/{case}/attribution.png", caption="../report/attribution_plot.rst",
                      category="Why theory and simulation differ", subcategory="{case}"),
        stamp=stamp_of("results/hcs/{case}/attribution.png"),
    params:
        settings=case_settings,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/plot_attribution/{case}.log",
    script:
        "../scripts/plot_attribution.py"


rule check_claims:
    input:
        unpack(
            by_case(VISCOELASTIC_CASES, theory="results/hcs/{case}/theory.csv", dsmc="results/hcs/{case}/dsmc_exact.csv")
        ),
        restitution="results/contact/restitution.csv",
    output:
        table=report("results/hcs/claims.csv", caption="../report/claims.rst", category="Comparison"),
        stamp=stamp_of("results/hcs/claims.csv"),
    params:
        cases=settings_by_case(VISCOELASTIC_CASES),
        binary_delta=config["binary_collisions"]["delta"],
        thermal_speed=config["initial_thermal_speed"],
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/check_claims/claims.log",
    script:
        "../scripts/check_claims.py"


rule extrapolate_family:
    input:
        runs=lambda wc: [f"results/hcs/{m}/seed{s}/timeseries.csv" for m in FAMILIES[wc.family] for s in seeds_of(m)],
        dsmc=lambda wc: dsmc_files(wc.family)[0],
    output:
        table="results/hcs/{family}/extrapolation.csv",
        stamp=stamp_of("results/hcs/{family}/extrapolation.csv"),
        plot="results/hcs/{family}/extrapolation.png",
        plot_stamp=stamp_of("results/hcs/{family}/extrapolation.png"),
    params:
        settings=lambda wc: {m: settings_of_case(config, CASES[m]) for m in FAMILIES[wc.family]},
    wildcard_constraints:
        family="|".join(FAMILIES) or "^$",
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/extrapolate_family/{family}.log",
    script:
        "../scripts/extrapolate_family.py"


rule collect_extrapolation:
    input:
        families=expand("results/hcs/{family}/extrapolation.csv", family=FAMILIES),
    output:
        table="results/hcs/extrapolation.csv",
        stamp=stamp_of("results/hcs/extrapolation.csv"),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/collect_extrapolation.log",
    script:
        "../scripts/collect_extrapolation.py"
