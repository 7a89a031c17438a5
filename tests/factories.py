"""Factories the tests share: a small valid configuration (the schema's defaults filled in), and flow-field
snapshots of instability runs holding known modes."""

import math

import numpy as np
import pandas as pd
from snakemake.utils import validate

from hcs_pipeline.config.validation import SCHEMA
from hcs_pipeline.engine.shear_wave_run import FIELD


def valid_config():
    """One viscoelastic case of 300 particles and two seeds, 5 tau_c(0), with every default filled in."""
    config = {
        "material": {"youngs_modulus": 1e9, "poisson_ratio": 0.3, "density": 2500.0, "diameter": 1e-3},
        "cases": [{"name": "a", "delta": 0.1, "packing_fraction": 0.05, "particles": 300, "seeds": [1, 2], "t_max": 5}],
    }
    validate(config, str(SCHEMA))
    return config


def flow_snapshots(times, mode, noise, rng, seed=1, extra=0.0, count=25.0):
    """Snapshots of FIELD's pencils [v_T(0)] (engine.shear_wave_run.read_field's table): u_y = mode(t)
    sin(2 pi x / L) averaged over each pencil's width, u_x = extra sin(2 pi y / L) (a second mode), and Gaussian
    noise of rms ``noise`` on every component."""
    bins = FIELD["bins"]
    centres, sinc = (np.arange(bins) + 0.5) / bins, math.sin(math.pi / bins) / (math.pi / bins)
    ix, iy = (a.ravel() for a in np.meshgrid(np.arange(bins), np.arange(bins), indexing="ij"))
    rows = []
    for t in times:
        u = np.stack(
            [extra * sinc * np.sin(2 * np.pi * centres[iy]), mode(t) * sinc * np.sin(2 * np.pi * centres[ix]), 0 * ix]
        )
        u = u + noise * rng.standard_normal(u.shape)
        rows.append(
            pd.DataFrame(
                {
                    "t_over_tauc0": t,
                    "ix": ix,
                    "iy": iy,
                    "count": count,
                    "ux": u[0],
                    "uy": u[1],
                    "uz": u[2],
                    "seed": seed,
                }
            )
        )
    return pd.concat(rows, ignore_index=True)
