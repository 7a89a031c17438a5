"""The shear wave in LIGGGHTS (the transport study's key ``transport.dem``; its box: config.wave_box, its
fit: transport.shear_wave_fit): the viscosity of the DEM gas from the decay of a transverse wave, beside the
space-resolved DSMC and Table I.

A run is one seed of an elongated periodic box, one wavelength L_x = 2 pi lambda / (k lambda) long, holding
the spheres of the main configuration's material at ``packing_fraction``, with Maxwell velocities at T0 and
u_y = U v_T(0) sin(kx) added.  in.shear_wave reduces inside LIGGGHTS, every sample, the amplitude
A(t) = (2/N) sum v_y sin(k x) and sum v^2.  Momentum is conserved in every contact, so the wave decays only
by viscosity, in the cooling gas as in any other:

    d ln A / dt = -eta(t) k^2 / (m n),   eta(t) = eta* E(phi) eta0(T(t)),

with eta0 the dilute first-Sonine viscosity at the measured T(t) (theory.transport.eta0) and E Enskog's
factor, the dense gas's viscosity over the dilute gas's (theory.transport.enskog_viscosity_factor).  So ln A
is a line in the "viscous time" s(t) = int_0^t E eta0(T) k^2 / (m n) dt' of slope -eta*, the DEM's
eta / (E eta0): the number to hold against Table I's eta / eta0 (dilute) and against the DSMC at the same
k lambda.  E is Garzo & Dufty's for a constant restitution, taken at the cooling-equivalent restitution of
the viscoelastic law at T(t) (theory.transport.cooling_equivalent_restitution): at phi = 0.05 it falls from
1.074 (elastic) as the gas dissipates more, so an elastic E would make a dissipative gas's eta* too small.
"""

import io
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from theory.sonine import velocities

from ..config.wave_box import ShearWave
from ..rundata.tables import read_table
from .initial_state import insert_spheres, write_data_file
from .liggghts_contact import contact_variables, liggghts_density
from .process import run_engine

__all__ = ["WAVE_COLUMNS", "FIELD", "ShearWave", "run_wave", "read_wave", "read_field", "read_runs"]

#: The columns of in.shear_wave's wave.txt.
WAVE_COLUMNS = ("step", "sum_vx", "sum_vy", "sum_vz", "sum_v2", "sum_wave_sin", "sum_wave_cos")
#: The flow-field snapshots of a run that asks for them (in.shear_wave's field.txt): one every ``every``
#: samples (5 tau_c(0) at the 0.25-tau_c(0) sample), bins x bins pencils along z, each averaged over the last
#: ``repeat`` samples (a tau_c(0): the pencils' thermal noise falls, a mode of the box barely moves).
FIELD = {"every": 20, "bins": 8, "repeat": 4}


def _initial_state(wave: ShearWave, seed, path):
    """The spheres, Maxwell at T0 with zero momentum, and the wave u_y = U v_T(0) sin(kx) (its own mean
    removed, so that the momentum stays zero), as a LIGGGHTS data file."""
    setup = wave.case
    rng = np.random.default_rng(seed)
    positions = insert_spheres(setup.particles, setup.material.diameter, wave.lengths, rng)
    v = velocities(setup.particles, setup.material.mass, setup.T0, rng)
    flow = wave.amplitude * wave.thermal_speed * np.sin(wave.k * positions[:, 0])
    v[:, 1] += flow - flow.mean()
    write_data_file(path, positions, v, wave.lengths, setup.material.diameter, liggghts_density(setup.material))


def read_wave(text, wave: ShearWave):
    """wave.txt as a table: t [tau_c(0)], T / T0 (the kinetic energy less the wave's, A^2/2 per particle),
    and the amplitudes A / v_T(0) of sin(kx) and cos(kx).  Raises ValueError for a cut or damaged file, a
    time grid other than the run's, or a run that did not conserve momentum."""
    setup = wave.case
    try:
        table = pd.read_csv(io.StringIO(text), sep=" ")
    except (ValueError, pd.errors.ParserError) as err:
        raise ValueError(f"wave.txt is not a table of {WAVE_COLUMNS}: {err}") from err
    if tuple(table.columns) != WAVE_COLUMNS or table.isna().any().any():
        raise ValueError(f"wave.txt must have the columns {WAVE_COLUMNS} and no empty field")
    expected = np.arange(setup.samples + 1) * setup.sample_every
    if len(table) != len(expected) or not np.array_equal(table["step"].to_numpy(), expected):
        raise ValueError(
            f"wave.txt has {len(table)} rows at steps {table['step'].tolist()[:3]}...: expected "
            f"{setup.samples + 1} samples every {setup.sample_every} steps"
        )
    n, v_T = setup.particles, wave.thermal_speed
    drift = table[["sum_vx", "sum_vy", "sum_vz"]].abs().to_numpy().max() / n
    if drift > 1e-9 * v_T:
        raise ValueError(f"the momentum per particle drifted to {drift:.3g} m/s: the run did not conserve momentum")
    a_sin, a_cos = 2 * table["sum_wave_sin"] / n, 2 * table["sum_wave_cos"] / n
    thermal = setup.material.mass * (table["sum_v2"] / n - (a_sin**2 + a_cos**2) / 2) / 3
    return pd.DataFrame(
        {
            "t_over_tauc0": table["step"] * setup.dt / setup.tauc0,
            "T_over_T0": thermal / setup.T0,
            "amplitude": a_sin / v_T,
            "amplitude_cos": a_cos / v_T,
        }
    )


def read_field(text, wave: ShearWave):
    """field.txt (fix ave/spatial's file) as a table: t [tau_c(0)], the pencil's indices ix, iy (0 at the
    box's lower edges), its mean count and its mean velocity ux, uy, uz / v_T(0).  Raises ValueError for a
    cut or damaged file, snapshots at other steps than :data:`FIELD`'s, or pencils that do not hold N."""
    setup, bins = wave.case, FIELD["bins"]
    lines = [line.split() for line in text.splitlines() if line.strip() and not line.startswith("#")]
    every = FIELD["every"] * setup.sample_every
    steps = np.arange(every, setup.samples * setup.sample_every + 1, every)
    block = bins * bins + 1
    if len(lines) != len(steps) * block:
        raise ValueError(f"field.txt has {len(lines)} lines: expected {len(steps)} snapshots of {bins}^2 pencils")
    blocks = []
    for i, step in enumerate(steps):
        head, rows = lines[i * block], lines[i * block + 1 : (i + 1) * block]
        if head != [str(step), str(bins * bins)] or any(len(row) != 7 for row in rows):
            raise ValueError(f"field.txt: snapshot {i} is {' '.join(head)}, expected step {step} of {bins}^2 pencils")
        values = np.array(rows, dtype=float)
        if not np.array_equal(values[:, 0], np.arange(1, bins * bins + 1)):
            raise ValueError(f"field.txt: snapshot {i} has its pencils out of order")
        if abs(values[:, 3].sum() - setup.particles) > 0.5:  # the counts' six digits add up to well within that
            raise ValueError(f"field.txt: the pencils of snapshot {i} hold {values[:, 3].sum():g} spheres, not N")
        index = np.arange(bins * bins)
        blocks.append(
            pd.DataFrame(
                {
                    "t_over_tauc0": step * setup.dt / setup.tauc0,
                    "ix": index // bins,
                    "iy": index % bins,
                    "count": values[:, 3],
                    **{f"u{a}": values[:, 4 + j] / wave.thermal_speed for j, a in enumerate("xyz")},
                }
            )
        )
    return pd.concat(blocks, ignore_index=True)


def run_wave(script, wave: ShearWave, seed, output, field=None, tasks=1):
    """One seed: the initial state, the LIGGGHTS run on ``tasks`` MPI ranks (in a scratch folder beside
    ``output``), and its :func:`read_wave` table written to ``output`` (and, given ``field``, its
    :func:`read_field` snapshots there) only when the run finished and passed the checks."""
    setup, output = wave.case, Path(output)
    variables = {
        **contact_variables(setup.material, 3, setup.restitution),
        "dt": setup.dt,
        "sample_every": setup.sample_every,
        "samples": setup.samples,
        "skin": 0.1 * setup.material.diameter,
    }
    if field is not None:
        variables.update(
            field_every=FIELD["every"] * setup.sample_every, field_bins=FIELD["bins"], field_repeat=FIELD["repeat"]
        )
    output.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{output.name}.", dir=output.parent))
    try:
        _initial_state(wave, seed, work / "initial.data")
        run_engine(script, variables, work, mpi="mpirun", tasks=tasks)
        table = read_wave((work / "wave.txt").read_text(), wave)
        table.assign(seed=int(seed)).to_csv(work / "wave.csv", index=False)
        if field is not None:
            snapshots = read_field((work / "field.txt").read_text(), wave)
            snapshots.assign(seed=int(seed)).to_csv(work / "field.csv", index=False)
            os.replace(work / "field.csv", field)
        os.replace(work / "wave.csv", output)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def read_runs(paths, seeds):
    """The seeds' tables (:func:`run_wave`) at ``paths``, each checked against its stamp and to hold the seed
    its path names."""
    runs = []
    for path, seed in zip(paths, seeds, strict=True):
        table = read_table(path)
        if set(table["seed"]) != {seed}:
            raise ValueError(f"{path}: holds the run of seed {sorted(set(table['seed']))}, expected {seed}")
        runs.append(table)
    return runs
