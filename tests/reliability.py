"""The reliability tally: how many cases of each kind of bad input or fault the test run tried, and how
many the pipeline met as it should (the test passed).  A test joins a kind with ``@pytest.mark.fault(kind)``;
each parametrized case counts once.  conftest.py writes the tally of a run to
test-artifacts/reliability.json, and tools/results_document.py puts it into docs/results.md."""

import json
import subprocess
from collections import Counter
from datetime import UTC, datetime

#: The kinds, in the order of the table.
KINDS = {
    "configuration": "bad configurations: wrong types, ranges, keys, YAML forms and files",
    "pre-flight": "a machine that cannot run the study: no LIGGGHTS, too few cores, paths, clocks",
    "run data": "run data changed, cut, copied from another case or seed, or linked",
    "interruptions": "killed, interrupted and resumed runs, damaged checkpoints, a full disk",
    "slurm": "jobs on a SLURM cluster: time limits, cancellation",
    "theory input": "bad arguments to the theory package and its command line",
}


def tally(outcomes):
    """{kind: {"tried", "met", "failed", "skipped"}} from (kind, outcome) pairs, outcome one of pytest's
    'passed', 'failed', 'skipped'."""
    counts = {kind: Counter() for kind in KINDS}
    for kind, outcome in outcomes:
        if kind not in KINDS:
            raise ValueError(f"fault kind {kind!r} is not one of {list(KINDS)}")
        counts[kind][outcome] += 1
    return {
        kind: {"tried": c["passed"] + c["failed"], "met": c["passed"], "failed": c["failed"], "skipped": c["skipped"]}
        for kind, c in counts.items()
    }


def write_tally(path, outcomes, args, root):
    """The tally with the test run's commit, date and command-line arguments, as JSON at ``path``."""

    def git(*args):
        return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True).stdout.strip()

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    changed = git("status", "--porcelain", "--untracked-files=no")
    record = {
        "commit": commit + (" with uncommitted changes" if changed else ""),
        "date": f"{datetime.now(UTC):%Y-%m-%d %H:%M UTC}",
        "pytest_args": list(args),
        "kinds": tally(outcomes),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(record, indent=2))
