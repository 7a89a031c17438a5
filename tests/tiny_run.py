"""The tiny end-to-end configuration and how the tests run Snakemake on it."""

import subprocess
import sys

import yaml

from paths import ROOT

TINY = {
    "material": {"youngs_modulus": 1e9, "poisson_ratio": 0.3, "density": 2500.0, "diameter": 1e-3},
    "cases": [{"name": "tiny", "delta": 0.1, "packing_fraction": 0.05, "particles": 200, "seeds": [1, 2], "t_max": 3}],
    "comparison": {"early_window": 1.0, "late_window_start": 2.0},
    "binary_collisions": {"speeds": 3, "timestep_study": [50]},
    # the case again in LAMMPS from the same initial states: the engine cross-check's rules, tables and section
    "cross_check": ["tiny"],
    # a transport study of a few seconds, so that its rules, table and report section run end to end
    "transport": {
        "particles": 20000,
        "seeds": 2,
        "k_lambda": [0.5, 1.0],
        "t_max": 6,
        "start": 2,
        "window": 2,
        "cells_per_mfp": 2,
        "polarization": "circular",  # the 3D gas's shear wave; the 2D gas's stays linear
        "modes": ["shear", "heat", "density", "cooling"],
        "gases": [{"name": "visco", "delta": 0.2}, {"name": "disks", "delta": 0.2, "dimension": 2}],
        # and the shear wave in LIGGGHTS, a few seconds: its window lies inside the DSMC's (2-6 tau_c)
        "dem": {
            "gases": ["visco"],
            "particles": 500,
            "seeds": 2,
            "k_lambda": [0.5],
            "t_max": 4,
            "start": 2.5,
            "window": 1.5,
        },
    },
    # an instability study of a few seconds: a viscoelastic box and a constant-restitution one, below L_c
    # (about 300 and 900 spheres), so that its rules, tables and report section run end to end
    "instability": {
        "seeds": 2,
        "boxes": [
            {"name": "visco_box", "delta": 0.3, "size": 0.6, "t_max": 16},
            {"name": "control_box", "restitution": "constant", "epsilon": 0.9, "size": 0.6, "t_max": 16},
        ],
    },
}


#: TINY without its transport and instability studies and its LAMMPS cross-check, for the tests of the cooling
#: runs alone (interruptions, families)
TINY_COOLING = {key: value for key, value in TINY.items() if key not in ("transport", "instability", "cross_check")}


def snakemake_run(workdir, config, *args):
    """Run this checkout's Snakefile in ``workdir`` with ``config`` (written to workdir/config.yaml)."""
    path = workdir / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        "--snakefile",
        str(ROOT / "Snakefile"),
        "--directory",
        str(workdir),
        "--configfile",
        str(path),
        "--cores",
        "2",
        *args,
    ]
    return subprocess.run(cmd, capture_output=True, text=True)
