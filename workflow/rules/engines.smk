# The cross-check of the two DEM engines (hcs_pipeline.analysis.engine_check): the cases of CROSS_CHECKED
# (common.smk) run again in the other engine from the same initial states, their timeseries compared seed
# by seed; and the same binary collisions in both engines.
ENGINE_OUTPUTS = (
    ["results/engines/paired.csv", "results/engines/summary.csv", "results/engines/collisions.csv"]
    if CROSS_CHECKED
    else []
)


use rule run_hcs as run_twin with:
    input:
        data="results/hcs/{case}/seed{seed}/initial.data",
        initial="results/hcs/{case}/seed{seed}/initial.json",
        deck=twin_deck("in.hcs"),
    output:
        moments="results/engines/{case}/seed{seed}/moments.txt",
        log="results/engines/{case}/seed{seed}/engine.log",
        stats="results/engines/{case}/seed{seed}/run.json",
        collisions="results/engines/{case}/seed{seed}/collisions.csv.gz",
        pairs="results/engines/{case}/seed{seed}/pair_distances.csv",
    params:
        settings=twin_settings,
        vtk_every=0,
        checkpoint_minutes=config["checkpoint_minutes"],
    log:
        "logs/run_twin/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/run_twin/{case}_seed{seed}.tsv"


use rule extract_moments as extract_twin_moments with:
    input:
        moments="results/engines/{case}/seed{seed}/moments.txt",
        initial="results/hcs/{case}/seed{seed}/initial.json",
        collisions="results/engines/{case}/seed{seed}/collisions.csv.gz",
        pairs="results/engines/{case}/seed{seed}/pair_distances.csv",
        stats="results/engines/{case}/seed{seed}/run.json",
        restitution=lambda wildcards: control_sweep_of(wildcards.case, twin_engine(wildcards.case)),
    output:
        timeseries="results/engines/{case}/seed{seed}/timeseries.csv",
        stamp="results/engines/{case}/seed{seed}/timeseries.csv.origin.json",
    params:
        settings=twin_settings,
    log:
        "logs/extract_twin_moments/{case}_seed{seed}.log",


rule compare_engines:
    input:
        **engine_run_files(),
    output:
        paired="results/engines/paired.csv",
        summary="results/engines/summary.csv",
        paired_stamp=stamp_of("results/engines/paired.csv"),
        summary_stamp=stamp_of("results/engines/summary.csv"),
    params:
        settings={
            case: {engine: settings_of_run(config, in_engine(CASES[case], engine)) for engine in engine_runs(case)}
            for case in CROSS_CHECKED
        },
        windows={
            "early": [0.0, config["comparison"]["early_window"]],
            "late": [config["comparison"]["late_window_start"], float("inf")],
        },
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/compare_engines/engines.log",
    script:
        "../scripts/compare_engines.py"


rule compare_engine_collisions:
    input:
        liggghts=engine_input("in.binary", "liggghts"),
        lammps=engine_input("in.binary", "lammps"),
    output:
        table="results/engines/collisions.csv",
        stamp=stamp_of("results/engines/collisions.csv"),
    params:
        material=binary_material(config),
        speeds=[float(g) for g in binary_speeds(config)],
        ndt=NDT_DEFAULT,
        epsilon=sorted({Restitution.of_case(CASES[case]).epsilon for case in CONTROL_CASES}),
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/compare_engine_collisions/collisions.log",
    script:
        "../scripts/compare_engine_collisions.py"
