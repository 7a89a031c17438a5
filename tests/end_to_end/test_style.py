"""The tree is clean for ruff (lint and format, configured in pyproject.toml): run by CI with the tests."""

import shutil
import subprocess

import pytest

from paths import ROOT


@pytest.mark.parametrize("command", [["check", "."], ["format", "--check", "."]])
def test_ruff_is_clean(command):
    ruff = shutil.which("ruff")
    assert ruff, "ruff is not installed: bash .ci/install (it is pinned in pyproject.toml, extra 'test')"
    proc = subprocess.run([ruff, *command], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-1000:]
