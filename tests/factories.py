"""Factories the tests share: a small valid configuration (the schema's defaults filled in)."""

from snakemake.utils import validate

from hcs_pipeline.config.validation import SCHEMA


def valid_config():
    """One viscoelastic case of 300 particles and two seeds, 5 tau_c(0), with every default filled in."""
    config = {
        "material": {"youngs_modulus": 1e9, "poisson_ratio": 0.3, "density": 2500.0, "diameter": 1e-3},
        "cases": [{"name": "a", "delta": 0.1, "packing_fraction": 0.05, "particles": 300, "seeds": [1, 2], "t_max": 5}],
    }
    validate(config, str(SCHEMA))
    return config
