"""What a study costs: memory and wall time of a LIGGGHTS cooling run, cluster time limits, a case's
core-seconds.  The start-up checks warn against the budget with it, the cooling runs size their checkpoint
segments with it, and the SLURM profile sets time limits from it."""

import math

from theory.hydrodynamics import box_edge

__all__ = [
    "BYTES_PER_PARTICLE",
    "PARTICLE_STEPS_PER_CORE_SECOND",
    "RUNTIME_START_UP_MINUTES",
    "DSMC_COLLISIONS_PER_CORE_SECOND",
    "BOX_DSMC_PARTICLE_STEPS_PER_CORE_SECOND",
    "liggghts_bytes",
    "liggghts_seconds",
    "runtime_minutes",
    "estimate_cost",
]

#: Memory per particle, measured: LIGGGHTS 0.79 kB (N = 2e4 and 2e5 runs), the Python initial state 0.66 kB.
BYTES_PER_PARTICLE = 1000
_BASE_BYTES = 100e6
_BYTES_PER_BIN = 8  # LIGGGHTS bins of half the cut-off (diameter + skin), one int per bin and per stencil
#: LIGGGHTS speed for the time estimates (checkpoint segments, SLURM time limits, the budget), in particles
#: times fixed-dt steps per core-second, with the collision dump and the Fourier shells: the runs.json of the
#: default study (16 runs, median 3.0e7, slowest 2.2e7) and of config/beyond.yaml (96 runs at N = 4000,
#: median 1.8e7, slowest 1.3e7), two jobs on 2 cores with other work beside them.  The estimate takes a
#: slow run's speed: a time limit from the median was too short on a loaded machine (a SLURM TIMEOUT).
PARTICLE_STEPS_PER_CORE_SECOND = 1.5e7
#: Minutes a cluster job gets beyond its predicted run time (queueing excluded: Python, LIGGGHTS start-up).
RUNTIME_START_UP_MINUTES = 5
DSMC_COLLISIONS_PER_CORE_SECOND = 2.5e6
#: The box DSMC (theory.dsmc_box), particles times steps per core-second: 50000 particles over 400 steps
#: (20 tau_c(0) at 0.05) took 4.0 s on one core, streaming and sorting dominating.
BOX_DSMC_PARTICLE_STEPS_PER_CORE_SECOND = 5e6


def liggghts_bytes(setup):
    """Memory of one LIGGGHTS cooling run (all ranks)."""
    cut = 1.1 * setup.material.diameter  # diameter plus the skin of in.hcs
    bins = (setup.box / (0.5 * cut)) ** setup.dimension
    return _BASE_BYTES + setup.particles * BYTES_PER_PARTICLE + bins * _BYTES_PER_BIN


def liggghts_seconds(setup, tasks=1):
    """Predicted wall time of one LIGGGHTS cooling run on ``tasks`` ranks (at the measured speed)."""
    return setup.particles * setup.steps / (PARTICLE_STEPS_PER_CORE_SECOND * tasks)


def runtime_minutes(setup, tasks=1, attempt=1):
    """Wall-time limit of one cooling run on a cluster: twice the prediction plus start-up, doubled on
    each retry (a retry after a time-limit kill resumes from the checkpoint, so it needs less)."""
    return math.ceil(2**attempt * liggghts_seconds(setup, tasks) / 60) + RUNTIME_START_UP_MINUTES


def box_dsmc_seconds(config, setup, case):
    """Core-seconds of the case's box DSMC: its particles (particles_per_cell per cell of the case's box)
    times its steps, over all seeds."""
    from theory.dsmc_box import cells_per_edge  # here: numba's import (0.3 s) only where a box DSMC is costed

    box = config["box_dsmc"]
    edge = box_edge(setup.particles, setup.packing_fraction, setup.dimension, setup.g2)
    particles = (
        box["particles_per_cell"] * cells_per_edge(edge, setup.dimension, box["cells_per_mfp"]) ** setup.dimension
    )
    return box["seeds"] * particles * case["t_max"] / box["step"] / BOX_DSMC_PARTICLE_STEPS_PER_CORE_SECOND


def estimate_cost(config, setup, case):
    """(bytes of the largest process, core-seconds) of one case: LIGGGHTS runs, DSMC and the box DSMC."""
    memory = liggghts_bytes(setup)
    liggghts = len(case["seeds"]) * liggghts_seconds(setup)
    dsmc = config["dsmc"]
    collisions = 2 * dsmc["seeds"] * dsmc["particles"] * case["t_max"] / 2  # two laws, <= 1 collision per tau_c
    memory = max(memory, _BASE_BYTES + 100 * dsmc["particles"])
    return memory, liggghts + collisions / DSMC_COLLISIONS_PER_CORE_SECOND + box_dsmc_seconds(config, setup, case)
