import math
import os
import sys
from pathlib import Path

# Each checkout runs its own code: its theory/ and workflow/hcs_pipeline/ come before any installed
# copy, in this process and (through PYTHONPATH) in every job script Snakemake starts.
ROOT = Path(workflow.basedir)
_OWN_CODE = [str(ROOT), str(ROOT / "workflow")]
sys.path[:0] = _OWN_CODE
_INHERITED = [p for p in os.getenv("PYTHONPATH", "").split(os.pathsep) if p]  # optional: no envvars directive
os.environ.update(PYTHONPATH=os.pathsep.join(_OWN_CODE + _INHERITED))

from snakemake.exceptions import WorkflowError

from hcs_pipeline.analysis.dsmc_reference import size_reference
from hcs_pipeline.config.settings import ConfigError, base_material, binary_material, binary_speeds, case_setup
from hcs_pipeline.config.settings import engine_of, in_engine
from hcs_pipeline.config.settings import case_settings as settings_of_case
from hcs_pipeline.config.settings import run_settings as settings_of_run
from hcs_pipeline.config.config_file import check_config_file
from hcs_pipeline.engine.initial_state import SUMMARY_FORMAT
from hcs_pipeline.engine.interrupts import forward_interrupt_to_jobs
from hcs_pipeline.engine.engines import ENGINES, LIGGGHTS
from hcs_pipeline.config.cost_model import liggghts_bytes, runtime_minutes
from hcs_pipeline.config.config_file import duplicate_keys
from hcs_pipeline.config.preflight import preflight
from hcs_pipeline.rundata.provenance import code_version
from hcs_pipeline.config.restitution import Restitution
from hcs_pipeline.config.validation import validate_config

for _path in workflow.configfiles:
    try:
        check_config_file(_path)
    except ConfigError as err:
        raise WorkflowError(f"Invalid configuration: {err}")
    for _key in duplicate_keys(_path):
        logger.warning(f"config warning: {_path}: key {_key} appears twice; YAML keeps the last one")
try:
    CONFIG_WARNINGS = validate_config(config, refusals=not workflow.remote_exec)
except ConfigError as err:
    raise WorkflowError(f"Invalid configuration: {err}")
for _warning in CONFIG_WARNINGS:
    logger.warning(f"config warning: {_warning}")


onstart:
    try:
        preflight(config)
    except ConfigError as err:
        raise WorkflowError(f"Pre-flight check failed: {err}")
    forward_interrupt_to_jobs()


CASES = {case["name"]: case for case in config["cases"]}
FAMILIES = config["families"]  # {family: [member cases, the base first]}
NDT_DEFAULT = f"{float(config['steps_per_collision']):.12g}"
NDT_VALUES = sorted({f"{float(n):.12g}" for n in config["binary_collisions"]["timestep_study"]} | {NDT_DEFAULT}, key=float)


VISCOELASTIC_CASES = [name for name, case in CASES.items() if not Restitution.of_case(case).constant]
CONTROL_CASES = [name for name in CASES if name not in VISCOELASTIC_CASES]


def mpi_launcher(wildcards):
    """srun under the slurm executor (which submits) and inside a SLURM job (which re-evaluates the
    resources in its own Snakemake), mpirun elsewhere."""
    plugin = workflow.executor_plugin
    slurm = "SLURM_JOB_ID" in os.environ or (plugin is not None and plugin.name.startswith("slurm"))
    return "srun" if slurm else "mpirun"


# Snakemake's mpi resource only for runs on several ranks: the SLURM executor refuses it for one task
MPI_LAUNCHER = {"mpi": mpi_launcher} if config["mpi_ranks"] > 1 else {}


def run_setup(wildcards):
    return case_setup(config, CASES[wildcards.case])


def dsmc_laws(case):
    """DSMC laws of a case: exact and series for the viscoelastic gas, the constant law for a control."""
    return Restitution.of_case(CASES[case]).dsmc_laws


def dsmc_files(case):
    return [f"results/hcs/{case}/dsmc_{law}.csv" for law in dsmc_laws(case)]


def control_sweep_of(case, engine=None):
    """The binary-collision sweep that measures a control case's realised epsilon in ``engine`` (default: the
    case's; LIGGGHTS's in results/contact/, another's in results/contact/<engine>/; none for the others)."""
    restitution = Restitution.of_case(CASES[case])
    engine = engine or engine_of(CASES[case])
    folder = "" if engine == LIGGGHTS.name else f"{engine}/"
    return [f"results/contact/{folder}constant_eps{restitution.epsilon:.12g}.csv"] if restitution.constant else []


def control_sweep(wildcards):
    """Input function: :func:`control_sweep_of` the case of the job."""
    return control_sweep_of(wildcards.case)


# the cross-check of the engines (engines.smk): these cases run in the other engine too, from the same states
CROSS_CHECKED = (
    [name for name, case in CASES.items() if engine_of(case) != LIGGGHTS.name]
    if config["cross_check"] == "auto"
    else list(config["cross_check"])
)


def twin_engine(case):
    """The engine of a cross-checked case's twin runs: LAMMPS for a LIGGGHTS case, LIGGGHTS for a LAMMPS one."""
    return "lammps" if engine_of(CASES[case]) == LIGGGHTS.name else LIGGGHTS.name


def twin_settings(wildcards):
    """Params entry of the twin runs: the case's run settings in :func:`twin_engine`."""
    return settings_of_run(config, in_engine(CASES[wildcards.case], twin_engine(wildcards.case)))


def engine_runs(case):
    """{engine: (the folder of the case's runs in it, the job that made them)}: its own and its twin's."""
    return {
        engine_of(CASES[case]): (f"results/hcs/{case}", "run_hcs"),
        twin_engine(case): (f"results/engines/{case}", "run_twin"),
    }


def engine_run_files():
    """Named inputs "<kind>_<engine>/<case>/<seed>" of both engines' runs of every cross-checked case."""
    paths = {}
    for case in CROSS_CHECKED:
        for engine, (folder, made_by) in engine_runs(case).items():
            for seed in seeds_of(case):
                paths[f"timeseries_{engine}/{case}/{seed}"] = f"{folder}/seed{seed}/timeseries.csv"
                paths[f"stats_{engine}/{case}/{seed}"] = f"{folder}/seed{seed}/run.json"
                paths[f"job_{engine}/{case}/{seed}"] = f"results/benchmarks/{made_by}/{case}_seed{seed}.tsv"
    return paths


def case_deck(script):
    """Input function: the input ``script`` of the case's engine and its include files (the script first)."""
    return lambda wildcards: engine_input(script, engine_of(CASES[wildcards.case]))


def twin_deck(script):
    """Input function: :func:`case_deck` in the twin's engine."""
    return lambda wildcards: engine_input(script, twin_engine(wildcards.case))


def restitution_study():
    """The binary-collision sweeps: every n_dt in 3D, and the default n_dt in 2D when a case is 2D."""
    sweeps = [f"results/contact/sweep3d_ndt{ndt}.csv" for ndt in NDT_VALUES]
    if any(case["dimension"] == 2 for case in config["cases"]):
        sweeps.append(f"results/contact/sweep2d_ndt{NDT_DEFAULT}.csv")
    return sweeps


def engine_input(script, engine=LIGGGHTS.name):
    """The checkout's input script of ``engine`` and its include files (the script first): rule inputs, so
    that editing any of them reruns what depends on it."""
    return ENGINES[engine].inputs(ROOT, script)


def stamp_of(table):
    """The stamp a script writes beside ``table`` (hcs_pipeline.rundata.provenance): a declared output, so
    that a removed stamp makes its rule run again."""
    return f"{table}.origin.json"


def code_of(script):
    """The version of the code a rule's script runs (provenance.code_version): a param, so that a DSMC's
    results are remade when theory/ changes, not only when the script does.  A function of the wildcards, so
    that only the jobs in the DAG pay for it (a cluster job's Snakemake builds its own job alone)."""
    return lambda wildcards: code_version(ROOT / "workflow/scripts" / script, ROOT)


def seeds_of(case):
    return CASES[case]["seeds"]


def settings_by_case(names):
    """{case: case_settings}: what a rule over several cases depends on."""
    return {name: settings_of_case(config, CASES[name]) for name in names}


def by_case(names, **patterns):
    """Input function over several cases (or families), one named input "<kind>/<name>" per pattern
    and name (a pattern: a string with {case}, or a function of the name).  The script finds each
    case's file by name (hcs_pipeline.config.case_input), not by position."""
    paths = {
        f"{kind}/{name}": pattern(name) if callable(pattern) else pattern.format(case=name)
        for kind, pattern in patterns.items()
        for name in names
    }
    return lambda wildcards: paths


def by_run(**patterns):
    """Named inputs "<kind>/<case>/<seed>" of every run, patterns with {case} and {seed} (see by_case)."""
    paths = {
        f"{kind}/{case}/{seed}": pattern.format(case=case, seed=seed)
        for kind, pattern in patterns.items()
        for case in CASES
        for seed in seeds_of(case)
    }
    return lambda wildcards: paths


def dsmc_by_case(names):
    """Named inputs "dsmc_<law>/<case>" of every DSMC reference of the cases (see by_case)."""
    paths = {f"dsmc_{law}/{name}": path for name in names for law, path in zip(dsmc_laws(name), dsmc_files(name))}
    return lambda wildcards: paths


def case_settings(wildcards):
    """Params entry: the configuration one case depends on (hcs_pipeline.config.case_settings)."""
    return settings_of_case(config, CASES[wildcards.case])


def run_settings(wildcards):
    """Params entry of the rules that run LIGGGHTS or verify its output (hcs_pipeline.config.run_settings)."""
    return settings_of_run(config, CASES[wildcards.case])


def runs_of(pattern):
    """Input function: one path per seed of the case, from a pattern with {case} and {seed}."""
    return lambda wc: [pattern.format(case=wc.case, seed=s) for s in seeds_of(wc.case)]


def all_outputs():
    # the targets of the default rule: the report, the tables it is made from, and the transport study's
    # when the configuration has one (TRANSPORT_OUTPUTS, transport.smk)
    return ["results/report/index.html", "results/hcs/comparison.csv", "results/hcs/attribution.csv",
            "results/hcs/beyond.csv", "results/hcs/beyond_limits.csv", "results/hcs/summary.csv", "results/hcs/zeta.csv",
            "results/contact/restitution.csv", "results/contact/timestep.csv",
            *TRANSPORT_OUTPUTS, *INSTABILITY_OUTPUTS, *ENGINE_OUTPUTS]
