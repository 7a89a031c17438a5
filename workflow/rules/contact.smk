rule sweep_restitution:
    input:
        deck=engine_input("in.binary"),
    output:
        table="results/contact/sweep{dim}d_ndt{ndt}.csv",
        stamp=stamp_of("results/contact/sweep{dim}d_ndt{ndt}.csv"),
    params:
        material=binary_material(config),
        speeds=[float(g) for g in binary_speeds(config)],
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/sweep_restitution/{dim}d_ndt{ndt}.log",
    benchmark:
        "results/benchmarks/sweep_restitution/{dim}d_ndt{ndt}.tsv"
    script:
        "../scripts/sweep_restitution.py"


rule sweep_constant_restitution:
    input:
        deck=engine_input("in.binary"),
    output:
        table="results/contact/constant_eps{eps}.csv",
        stamp=stamp_of("results/contact/constant_eps{eps}.csv"),
    params:
        material=base_material(config),
        speeds=[float(g) for g in binary_speeds(config)],
        ndt=NDT_DEFAULT,
        engine="liggghts",
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/sweep_constant_restitution/eps{eps}.log",
    script:
        "../scripts/sweep_constant_restitution.py"


use rule sweep_constant_restitution as sweep_constant_restitution_lammps with:
    input:
        deck=engine_input("in.binary", "lammps"),
    output:
        table="results/contact/lammps/constant_eps{eps}.csv",
        stamp=stamp_of("results/contact/lammps/constant_eps{eps}.csv"),
    params:
        material=base_material(config),
        speeds=[float(g) for g in binary_speeds(config)],
        ndt=NDT_DEFAULT,
        engine="lammps",
    log:
        "logs/sweep_constant_restitution/lammps_eps{eps}.log",


rule summarize_restitution:
    input:
        default=f"results/contact/sweep3d_ndt{NDT_DEFAULT}.csv",
        study=restitution_study(),
    output:
        table=report("results/contact/restitution.csv", caption="../report/restitution_table.rst",
                     category="Contact model"),
        figure=report("results/contact/restitution.png", caption="../report/restitution.rst",
                      category="Contact model"),
        figure_stamp=stamp_of("results/contact/restitution.png"),
        timestep=report("results/contact/timestep.csv", caption="../report/timestep.rst",
                        category="Contact model"),
        table_stamp=stamp_of("results/contact/restitution.csv"),
        timestep_stamp=stamp_of("results/contact/timestep.csv"),
    params:
        ndt=NDT_VALUES,
    conda:
        "../envs/pipeline.yaml"
    log:
        "logs/summarize_restitution/summary.log",
    script:
        "../scripts/summarize_restitution.py"
