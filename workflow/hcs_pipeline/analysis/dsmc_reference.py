"""The exact Boltzmann-Enskog reference of a case: DSMC (theory.dsmc) with the case's delta and start."""

import logging
from functools import partial

from theory import dsmc
from theory.laws import restitution_law

from .molecular_chaos import dsmc_diagnostics

logger = logging.getLogger(__name__)

__all__ = ["DsmcError", "run_dsmc", "size_reference", "MAX_SIZE_SEEDS"]

#: The most seeds of a DSMC at a DEM case's own N (small N needs many for the reference's precision).
MAX_SIZE_SEEDS = 1000


def size_reference(reference, particles, dem_seeds):
    """The DSMC at a DEM case's N: ten times the DEM's particle-runs (its error then adds a twentieth to the
    finite-N share's variance), at most the ``reference``'s (dsmc: particles, seeds); at least 2 seeds."""
    runs = min(10 * particles * dem_seeds, reference["particles"] * reference["seeds"])
    return {"particles": int(particles), "seeds": int(min(MAX_SIZE_SEEDS, max(2, -(-runs // particles))))}


class DsmcError(RuntimeError):
    """A DSMC run whose counters show it did not sample the intended law."""


def run_dsmc(setup, t_max, law, particles, seeds, sample_interval, epsilon=None, diagnosed=False):
    """Seed mean and standard error of T/T0, a2, a3 on the DEM's sampling interval (t in tau_c(0)).

    Time is in the case's tau_c(0) (with its g2), so the curves overlay the DEM output; ``epsilon`` is
    the constant law's coefficient (a control case).  ``diagnosed`` adds the collision diagnostics the
    DEM runs have (collision_statistics.dsmc_diagnostics), for the DSMC at the DEM's N.  Refuses a
    run in which the law's impact parameter left its table; logs the counters.
    """
    collision_law = restitution_law(law, epsilon)
    diagnostics = partial(
        dsmc_diagnostics, particles=particles, dim=setup.dimension, law=collision_law, delta=setup.delta
    )
    out = dsmc.ensemble(
        setup.delta,
        t_max,
        particles,
        seeds,
        collision_law,
        setup.a2_initial,
        setup.dimension,
        sample_interval,
        derived=diagnostics if diagnosed else None,
    )
    counters = out.attrs
    logger.info(
        f"DSMC {setup.name}, law {law}: N = {particles}, seeds {list(seeds)}; "
        + ", ".join(f"{k} {v:.6g}" for k, v in counters.items())
    )
    if counters["clipped"]:
        raise DsmcError(
            f"{setup.name}: {counters['clipped']} collisions had an impact parameter beyond the "
            "exact law's table (delta too large)"
        )
    return out
