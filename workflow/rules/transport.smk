# The transport study (config key transport, config/transport.yaml): decaying modes in the space-resolved
# DSMC (theory.dsmc_space), the coefficients along the cooling against Table I.
from hcs_pipeline.config.wave_box import dem_settings
from hcs_pipeline.transport.study import dem_run_name, dem_run_sets, dem_seeds, run_set_name, run_sets, run_settings

TRANSPORT = config.get("transport")
TRANSPORT_SETS = {run_set_name(*s): s for s in run_sets(TRANSPORT)} if TRANSPORT else {}
TRANSPORT_DELTA = {g["name"]: g["delta"] for g in TRANSPORT["gases"]} if TRANSPORT else {}
TRANSPORT_OUTPUTS = ["results/transport/coefficients.csv", "results/transport/transport.png"] if TRANSPORT else []
# the LIGGGHTS shear waves (transport.dem): {name: (gas, k lambda, amplitude)}, each with its seeds' runs
DEM = TRANSPORT.get("dem") if TRANSPORT else None
DEM_SETS = {dem_run_name(*s): s for s in dem_run_sets(TRANSPORT)} if DEM else {}
DEM_SETTINGS = dem_settings(config) if DEM else {}


rule run_transport_dsmc:
    output:
        table="results/transport/{gas}/{mode}_k{kl}_U{amp}.csv.gz",
        stamp=stamp_of("results/transport/{gas}/{mode}_k{kl}_U{amp}.csv.gz"),
    wildcard_constraints:
        gas="|".join(TRANSPORT_DELTA) or "no_transport_study",
        mode="shear|heat|density|cooling",
        kl=r"\d+(\.\d+)?",
        amp=r"\d+(\.\d+)?",
    params:
        settings=lambda wc: run_settings(TRANSPORT, wc.gas),
        delta=lambda wc: TRANSPORT_DELTA[wc.gas],
        code=code_of("run_transport_dsmc.py"),
    log:
        "logs/run_transport_dsmc/{gas}_{mode}_k{kl}_U{amp}.log",
    benchmark:
        "results/benchmarks/run_transport_dsmc/{gas}_{mode}_k{kl}_U{amp}.tsv"
    conda:
        "../envs/pipeline.yaml"
    script:
        "../scripts/run_transport_dsmc.py"


rule run_shear_wave_dem:
    input:
        deck=engine_input("in.shear_wave"),
    output:
        table="results/transport/dem/{gas}/shear_k{kl}_U{amp}/seed{seed}.csv",
        stamp=stamp_of("results/transport/dem/{gas}/shear_k{kl}_U{amp}/seed{seed}.csv"),
    wildcard_constraints:
        gas="|".join(DEM["gases"]) if DEM else "no_dem_runs",
        kl=r"\d+(\.\d+)?",
        amp=r"\d+(\.\d+)?",
        seed=r"\d+",
    params:
        settings=DEM_SETTINGS,
        delta=lambda wc: TRANSPORT_DELTA[wc.gas],
        code=code_of("run_shear_wave_dem.py"),
    log:
        "logs/run_shear_wave_dem/{gas}_k{kl}_U{amp}_seed{seed}.log",
    benchmark:
        "results/benchmarks/run_shear_wave_dem/{gas}_k{kl}_U{amp}_seed{seed}.tsv"
    conda:
        "../envs/pipeline.yaml"
    script:
        "../scripts/run_shear_wave_dem.py"


rule measure_transport:
    input:
        **{f"set{i}": f"results/transport/{name}.csv.gz" for i, name in enumerate(TRANSPORT_SETS)},
        **{
            f"dem{i}": [f"results/transport/{name}/seed{seed}.csv" for seed in dem_seeds(DEM, s[2])]
            for i, (name, s) in enumerate(DEM_SETS.items())
        },
    output:
        table="results/transport/coefficients.csv",
        stamp=stamp_of("results/transport/coefficients.csv"),
    params:
        sets={f"set{i}": s for i, s in enumerate(TRANSPORT_SETS.values())},
        dem_sets={f"dem{i}": s for i, s in enumerate(DEM_SETS.values())},
        dem_settings=DEM_SETTINGS,
        transport=TRANSPORT,
    log:
        "logs/measure_transport/coefficients.log",
    conda:
        "../envs/pipeline.yaml"
    script:
        "../scripts/measure_transport.py"


rule plot_transport:
    input:
        "results/transport/coefficients.csv",
    output:
        figure=report("results/transport/transport.png", caption="../report/transport.rst", category="Transport"),
        stamp=stamp_of("results/transport/transport.png"),
    log:
        "logs/plot_transport/transport.log",
    conda:
        "../envs/pipeline.yaml"
    script:
        "../scripts/plot_transport.py"


rule transport:
    input:
        TRANSPORT_OUTPUTS,
