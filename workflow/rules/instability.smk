# The instability study (config key instability, config/instability.yaml): the seeded longest shear mode of
# cubic boxes just above the critical size, in LIGGGHTS, against linear hydrodynamics (theory.hydrodynamics).
from hcs_pipeline.config.wave_box import instability_settings

INSTABILITY = config.get("instability")
INSTABILITY_BOXES = [b["name"] for b in INSTABILITY["boxes"]] if INSTABILITY else []
INSTABILITY_SEEDS = list(range(1, INSTABILITY["seeds"] + 1)) if INSTABILITY else []
INSTABILITY_OUTPUTS = (
    [
        "results/instability/growth.csv",
        "results/instability/summary.csv",
        "results/instability/growth.png",
        "results/instability/flow.png",
    ]
    if INSTABILITY
    else []
)


rule run_instability_wave:
    input:
        deck=engine_input("in.shear_wave"),
    output:
        table="results/instability/{box}/seed{seed}.csv",
        stamp=stamp_of("results/instability/{box}/seed{seed}.csv"),
        field="results/instability/{box}/field{seed}.csv",
        field_stamp=stamp_of("results/instability/{box}/field{seed}.csv"),
    wildcard_constraints:
        box="|".join(INSTABILITY_BOXES) or "no_instability_study",
        seed=r"\d+",
    params:
        settings=lambda wc: instability_settings(config, wc.box),
        code=code_of("run_instability_wave.py"),
    log:
        "logs/run_instability_wave/{box}_seed{seed}.log",
    benchmark:
        "results/benchmarks/run_instability_wave/{box}_seed{seed}.tsv"
    conda:
        "../envs/pipeline.yaml"
    script:
        "../scripts/run_instability_wave.py"


rule instability:
    input:
        INSTABILITY_OUTPUTS,


rule analyze_instability:
    input:
        **{
            box: [f"results/instability/{box}/seed{seed}.csv" for seed in INSTABILITY_SEEDS]
            for box in INSTABILITY_BOXES
        },
        **{
            f"field_{box}": [f"results/instability/{box}/field{seed}.csv" for seed in INSTABILITY_SEEDS]
            for box in INSTABILITY_BOXES
        },
    output:
        growth="results/instability/growth.csv",
        summary="results/instability/summary.csv",
        growth_stamp=stamp_of("results/instability/growth.csv"),
        summary_stamp=stamp_of("results/instability/summary.csv"),
    params:
        settings={box: instability_settings(config, box) for box in INSTABILITY_BOXES},
        seeds=INSTABILITY_SEEDS,
        code=code_of("analyze_instability.py"),
    log:
        "logs/analyze_instability/growth.log",
    conda:
        "../envs/pipeline.yaml"
    script:
        "../scripts/analyze_instability.py"


rule plot_instability:
    input:
        growth="results/instability/growth.csv",
        summary="results/instability/summary.csv",
        **{f"run_{box}": f"results/instability/{box}/seed1.csv" for box in INSTABILITY_BOXES},
        **{f"field_{box}": f"results/instability/{box}/field1.csv" for box in INSTABILITY_BOXES},
    output:
        figure=report("results/instability/growth.png", caption="../report/instability.rst", category="Instability"),
        stamp=stamp_of("results/instability/growth.png"),
        flow=report("results/instability/flow.png", caption="../report/instability_flow.rst", category="Instability"),
        flow_stamp=stamp_of("results/instability/flow.png"),
    log:
        "logs/plot_instability/growth.log",
    conda:
        "../envs/pipeline.yaml"
    script:
        "../scripts/plot_instability.py"
