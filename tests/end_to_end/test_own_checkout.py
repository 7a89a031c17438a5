"""Each checkout runs its own code and LIGGGHTS inputs, whatever copy of the project is installed."""

import json
import os
import shutil
import subprocess
import sys

import pytest
import yaml

from paths import ROOT

TINY = {
    "material": {"youngs_modulus": 1e9, "poisson_ratio": 0.3, "density": 2500.0, "diameter": 1e-3},
    "cases": [{"name": "tiny", "delta": 0.1, "packing_fraction": 0.05, "particles": 200, "seeds": [1], "t_max": 1}],
}
TARGET = "results/hcs/tiny/seed1/run.json"


def _copy_checkout(dest):
    files = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    for name in files:
        if (ROOT / name).is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, dest / name)
    return dest


def _edit(path, old, new):
    text = path.read_text()
    assert old in text, f"{old!r} not in {path}"
    path.write_text(text.replace(old, new, 1))


def _decoy_install(folder):
    """Packages of the same names that fail on import, first on the path: as if another copy were installed."""
    for package in ("theory", "hcs_pipeline"):
        (folder / package).mkdir(parents=True)
        (folder / package / "__init__.py").write_text(f"raise ImportError('the installed {package} was imported')\n")
    return folder


def _run(checkout, decoy):
    (checkout / "tiny.yaml").write_text(yaml.safe_dump(TINY))
    env = {**os.environ, "PYTHONPATH": str(decoy)}
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "--configfile", "tiny.yaml", "--cores", "1", TARGET],
        cwd=checkout,
        capture_output=True,
        text=True,
        env=env,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout + proc.stderr


@pytest.mark.liggghts
def test_two_checkouts_run_their_own_code(tmp_path):
    a = _copy_checkout(tmp_path / "a")
    b = _copy_checkout(tmp_path / "b")
    # one constant in each layer: the Snakefile's process, a job script's package, a LIGGGHTS input
    _edit(b / "workflow/hcs_pipeline/config/checks.py", "EPSILON_WARNING = 0.6", "EPSILON_WARNING = 0.99")
    _edit(b / "workflow/hcs_pipeline/engine/hcs_run.py", '"procs": procs', '"procs": procs + 100')
    _edit(
        b / "liggghts_inputs/in.hcs",
        "run             ${steps}",
        'print           "checkout-b"\nrun             ${steps}',
    )
    decoy = _decoy_install(tmp_path / "site-packages")
    out_a, out_b = _run(a, decoy), _run(b, decoy)
    assert "< 0.99 at the thermal speed" in out_b and "< 0.99" not in out_a
    assert json.loads((b / TARGET).read_text())["procs"] == 101
    assert json.loads((a / TARGET).read_text())["procs"] == 1
    assert "checkout-b" in (b / "results/hcs/tiny/seed1/engine.log").read_text()
    assert "checkout-b" not in (a / "results/hcs/tiny/seed1/engine.log").read_text()


@pytest.mark.liggghts
def test_editing_a_liggghts_input_reruns_what_depends_on_it(tmp_path):
    a = _copy_checkout(tmp_path / "a")
    decoy = _decoy_install(tmp_path / "site-packages")
    _run(a, decoy)
    _edit(a / "liggghts_inputs/contact_model.in", "# Contact model", "# Contact model (edited)")
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", TARGET, "--configfile", "tiny.yaml", "-n", "--quiet", "rules"],
        cwd=a,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "run_hcs" in proc.stdout and "make_initial_state" not in proc.stdout
