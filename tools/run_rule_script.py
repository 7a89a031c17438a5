"""Run the script of the job that makes one file, by hand, in this process (for a debugger or a REPL).

    python tools/run_rule_script.py results/hcs/beyond.csv [--configfile config/remainder.yaml]
    python -m pdb tools/run_rule_script.py results/hcs/delta03/seed1/timeseries.csv
    python tools/run_rule_script.py results/hcs/delta03/theory.csv --show

Snakemake builds the job from the workflow and configuration as a run would (its input, output,
params, wildcards and log), on the results already in the working directory, and the script runs
with that ``snakemake`` object, so it rewrites the job's outputs exactly as the rule does.  The
job's inputs must exist; nothing upstream is run.  In the spirit of PyPSA-Eur's ``mock_snakemake``.
"""

import argparse
import runpy
import sys
from pathlib import Path

from snakemake.api import ConfigSettings, DAGSettings, OutputSettings, ResourceSettings, SnakemakeApi, StorageSettings
from snakemake.exceptions import MissingRuleException
from snakemake.script import Snakemake

ROOT = Path(__file__).resolve().parents[1]


def _job(workflow, target):
    workflow._prepare_dag(forceall=False, ignore_incomplete=True, lock_warn_only=True, nolock=True)
    try:
        workflow._build_dag()
    except MissingRuleException:
        jobs = []
    else:
        jobs = [job for job in workflow.dag.jobs if target in job.output]
    if not jobs:
        raise SystemExit(f"{target}: no job of this workflow and configuration makes it")
    return jobs[0]


def _script_globals(job, workflow):
    """The ``snakemake`` object a rule's script sees (snakemake.script.Snakemake)."""
    script = Path(job.rule.basedir) / str(job.rule.script) if job.rule.script else None
    if script is None:
        raise SystemExit(f"rule {job.rule.name} runs no script")
    for path in (*job.output, *job.log):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    missing = [path for path in job.input if not Path(path).exists()]
    if missing:
        raise SystemExit(f"rule {job.rule.name}: inputs missing (run the workflow first): {', '.join(missing)}")
    smk = Snakemake(
        job.input,
        job.output,
        job.params,
        job.wildcards,
        job.threads,
        job.resources,
        job.log,
        workflow.config,
        job.rule.name,
        None,
        scriptdir=script.parent,
    )
    return script, smk


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("target", help="a file the workflow makes, relative to the working directory")
    parser.add_argument("--configfile", action="append", type=Path, default=[], help="as for snakemake")
    parser.add_argument("--directory", type=Path, default=Path.cwd(), help="the working directory (results/)")
    parser.add_argument("--snakefile", type=Path, default=ROOT / "Snakefile")
    parser.add_argument("--show", action="store_true", help="print the job's rule, input, output and params")
    args = parser.parse_args(argv)
    with SnakemakeApi(OutputSettings(quiet={"progress", "rules"})) as api:
        workflow_api = api.workflow(
            resource_settings=ResourceSettings(cores=1),
            config_settings=ConfigSettings(configfiles=[p.resolve() for p in args.configfile]),
            storage_settings=StorageSettings(),
            snakefile=args.snakefile.resolve(),
            workdir=args.directory.resolve(),
        )
        workflow_api.dag(DAGSettings(targets={args.target}, forcetargets=True))
        workflow = workflow_api._workflow
        job = _job(workflow, args.target)
        if args.show:
            for name, items in (("input", job.input), ("output", job.output), ("log", job.log)):
                print(f"{name}:", *items)
            print("rule:", job.rule.name, "\nparams:", dict(job.params.items()))
            return
        script, smk = _script_globals(job, workflow)
        try:
            runpy.run_path(str(script), init_globals={"snakemake": smk}, run_name="__main__")
        finally:
            if sys.stderr is not sys.__stderr__:  # the scripts send stderr to their log
                sys.stderr.close()
                sys.stderr = sys.__stderr__


if __name__ == "__main__":
    main()
