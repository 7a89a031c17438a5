"""The collisions of a cooling run, one by one, from the contacts LIGGGHTS reports every few steps.

in.hcs dumps ``compute pair/gran/local`` (positions, velocities, ids and overlap of every pair in
contact) every :func:`contact_stride` steps, a stride that sees the shortest contact several times.
:func:`read_contact_dump` reduces a dump to *sightings*: the step, the pair, the overlap xi, the normal
approach speed dxi/dt, the tangential speed and whether either sphere touches a third one.  Runs of
sightings of one pair one stride apart make a contact; :func:`collisions` integrates the pair's
normal force law from its first sighting back to xi = 0 and from its last forward to xi = 0, which
gives the onset time, the normal impact speed g_in, the rebound speed g_out, the contact duration and
the energy the collision removed, (m/4)(g_in^2 - g_out^2).  The force law is the contact model's own
(contact_model.in or contact_constant.in; smooth spheres, so the tangential motion is free, and the
turning of an oblique pair's normal adds a centrifugal term).  A contact with a third sphere (flagged
``multiple``) has its loss from its own damping work instead, since the third sphere's push changes
the pair's speeds.  A pair across the periodic boundary has its ghost's velocity half a step old in
the dump; :meth:`ContactForce.current_approach` brings it up to date.

:func:`sample_sums` adds the collisions up per sample of the run, in the reduced units of
``theory.dsmc`` (speeds in v_T(0), energies in m v_T(0)^2), so that the DEM's counts and the DSMC's
are compared with molecular chaos by the same code (:mod:`collision_statistics`).
"""

import gzip
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from theory import hertz_contact_time

__all__ = [
    "ContactForce",
    "contact_stride",
    "read_dump",
    "read_contact_dump",
    "sightings_of_pairs",
    "sighting_records",
    "write_collisions",
    "read_collisions",
    "read_sightings",
    "step_times",
    "step_lengths",
    "collisions",
    "sample_sums",
    "SIGHTING_COLUMNS",
    "COLLISION_COLUMNS",
    "SUM_COLUMNS",
    "SIGHTINGS_PER_CONTACT",
    "PAIR_FIELDS",
]

#: The stride is chosen so that a head-on impact at g_max (whose contact lasts n_dt steps) is seen
#: this many times; the contact time falls only as g^(-1/5), so an impact at 2 g_max is still seen 4 times.
SIGHTINGS_PER_CONTACT = 5
#: Columns of a sighting (a record of sightings.bin in the checkpoint folder).
SIGHTING_COLUMNS = ("step", "id_lo", "id_hi", "overlap", "approach", "tangential", "multiple")
#: Columns of collisions.csv, one row per collision (SI units).
COLLISION_COLUMNS = (
    "onset",  # time the spheres touched [s]
    "impact_speed",  # normal approach speed at onset, g_in [m/s]
    "rebound_speed",  # normal separation speed at the end, g_out [m/s]
    "energy_lost",  # (m/4)(g_in^2 - g_out^2), or the damping work of a contact with a third sphere [J]
    "duration",  # [s]
    "sightings",  # how often the dump saw the contact
    "multiple",  # 1: a sphere of the pair touched a third one during the contact
)
#: Values per pair in contact: positions (6), velocities (6), the two ids and a periodic flag (3), the overlap.
PAIR_FIELDS = 16
#: Per-sample sums of :func:`sample_sums` (reduced units, as theory.dsmc.run's samples).
SUM_COLUMNS = (
    "collisions",
    "sum_g1",
    "sum_g2",
    "sum_g3",
    "energy_removed",
    "binary_loss",
    "multiple",
    "seen_once",
    "energy_removed_multiple",  # energy_removed and binary_loss of the contacts that touched a third sphere
    "binary_loss_multiple",
)
_STATE = ("overlap", "approach", "tangential")
#: A sighting in the checkpoint folder: the pair's state in doubles, the rest integers.
SIGHTING_RECORD = np.dtype([(c, "<f8" if c in _STATE else "<i8") for c in SIGHTING_COLUMNS])
_RK4_STEPS_PER_CONTACT = 400
_REFINE, _REFINEMENTS = 16, 3
_WORK_SUBSTEPS = 40
_MAX_RK4_STEPS = 20 * _RK4_STEPS_PER_CONTACT


def contact_stride(setup):
    """Steps between two contact dumps: n_dt / :data:`SIGHTINGS_PER_CONTACT`, at least 1.

    n_dt = t_col(g_max) / dt is also the contact duration in steps at g_max under the adaptive step,
    which scales dt with the fastest particle's speed as the contact time does."""
    return max(1, math.floor(setup.steps_per_collision / SIGHTINGS_PER_CONTACT))


@dataclass(frozen=True)
class ContactForce:
    """The normal force law of the case's contact model, as the relative acceleration of a pair.

    Viscoelastic (hertz/stiffness): m* xi'' = -rho_H (xi^{3/2} + (3/2) A xi^{1/2} xi').
    Constant restitution (model hertz, coefficientRestitution e): m* xi'' = -rho_H xi^{3/2}
    - 2 sqrt(5/6) |beta| sqrt(2 Y* sqrt(R* xi) m*) xi', beta = ln e / sqrt(ln^2 e + pi^2),
    Y* = Y / (2 (1 - nu^2)) (LIGGGHTS's normal_model_hertz.h).
    """

    rho_over_mass: float  # rho_H / m* [m^-1/2 s^-2]
    viscous: float  # (3/2) A for the viscoelastic law [s]
    hertz_damping: float  # 2 sqrt(5/6) |beta| sqrt(2 Y* sqrt(R*) / m*) for model hertz [m^-1/4 s^-1]

    @classmethod
    def of(cls, setup):
        """The law of ``setup``'s contact; for the control, at the restitution LIGGGHTS is asked for."""
        m = setup.material
        rho_over_mass = m.rho_hertz / m.effective_mass
        if not setup.restitution.constant:
            return cls(rho_over_mass, 1.5 * m.A, 0.0)
        e = setup.restitution.epsilon
        beta = math.log(e) / math.hypot(math.log(e), math.pi)
        y_star = m.youngs_modulus / (2 * (1 - m.poisson_ratio**2))
        damping = (
            2 * math.sqrt(5 / 6) * abs(beta) * math.sqrt(2 * y_star * math.sqrt(m.effective_radius) / m.effective_mass)
        )
        return cls(rho_over_mass, 0.0, damping)

    def current_approach(self, xi, stale, dt):
        """The approach speed at the end of a step from one whose second sphere's velocity is half a step
        old (a ghost atom's: LAMMPS sends ghost velocities after the first half-kick, and the dump comes
        after the second).  The pair force F of the step, taken at the half-step speed u_h, kicks each
        sphere by F dt / (2 m); so stale = u_h - F dt/(4 m*) and current = stale - F dt/(4 m*).  Exact
        for a pair in no other contact."""
        elastic = self.rho_over_mass * np.maximum(xi, 0.0) ** 1.5  # F / m* = elastic + damping * u_h
        damping = self.damping(xi)
        force = (elastic + damping * stale) / (1 - damping * dt / 4)
        return stale - force * dt / 4

    def damping(self, xi):
        """The damping force over m* and the approach speed [1/s]: F_damp / m* = damping(xi) u."""
        root = np.sqrt(np.maximum(xi, 0.0))
        return self.rho_over_mass * root * self.viscous + self.hertz_damping * np.sqrt(root)

    def acceleration(self, xi, u, swirl, diameter):
        """xi'' of a pair at overlap xi, approach speed u and angular momentum per reduced mass ``swirl``
        (r v_t, conserved: no tangential force): the contact force and the centrifugal term, which
        pulls an oblique pair apart as the normal turns during the contact."""
        root = np.sqrt(np.maximum(xi, 0.0))
        contact = -self.rho_over_mass * root * (xi + self.viscous * u) - self.hertz_damping * np.sqrt(root) * u
        return contact - swirl**2 / (diameter - xi) ** 3


def read_dump(path, fields):
    """(step of each row, rows (n, ``fields``)) of a LIGGGHTS or LAMMPS text dump (``dump local`` or
    ``dump custom``: each snapshot has 9 header lines, its count in the fourth).  The rows are parsed by
    pandas's C reader in one call, to the same doubles as Python's float."""
    steps, counts, rows = [], [], []
    for snapshot in Path(path).read_text().split("ITEM: TIMESTEP\n")[1:]:
        # step, NUMBER OF ..., count, BOX BOUNDS and its 3 lines, ENTRIES or ATOMS, then the rows
        header = snapshot.split("\n", 8)
        try:
            step, count = int(header[0]), int(header[2])
        except (IndexError, ValueError):
            raise ValueError(f"{path}: a snapshot's header is not a dump's ({header[:3]})") from None
        if count:
            steps.append(step)
            counts.append(count)
            rows.append(header[8] if header[8].endswith("\n") else header[8] + "\n")
    if not counts:
        return np.empty(0, dtype=np.int64), np.empty((0, fields))
    try:
        values = pd.read_csv(io.StringIO("".join(rows)), sep=r"\s+", header=None, dtype=float).to_numpy()
    except (pd.errors.ParserError, ValueError) as err:
        raise ValueError(f"{path}: rows that are not {fields} numbers each ({err})") from None
    if values.shape != (sum(counts), fields) or np.isnan(values).any():
        raise ValueError(f"{path}: {values.size} values, the headers announce {sum(counts)} rows of {fields}")
    return np.repeat(np.array(steps, dtype=np.int64), counts), values


def read_contact_dump(path, box, force, dt_of_step):
    """The sightings of a LIGGGHTS ``dump local`` of ``compute pair/gran/local pos vel id delta``
    (:func:`sightings_of_pairs`)."""
    return sightings_of_pairs(*read_dump(path, PAIR_FIELDS), box, force, dt_of_step)


def sightings_of_pairs(step, values, box, force, dt_of_step):
    """The sightings of the pairs in contact: rows of :data:`PAIR_FIELDS` values (positions, velocities, the
    two ids, a periodic flag, the overlap; LIGGGHTS's ``pair/gran/local pos vel id delta``) at ``step``.

    ``box``: the periodic box's edge [m] (positions are wrapped, so the pair vector is taken at its
    minimum image).  A pair across the periodic boundary (the dump's flag) has its second sphere as a
    ghost atom, whose velocity is half a step old: its approach speed is brought to the step's end with
    the contact ``force`` (:meth:`ContactForce.current_approach`) and the step's ``dt_of_step``.  (Run on
    several MPI ranks, pairs across ranks have the same lag without the flag; they are not corrected.)
    Returns a DataFrame of :data:`SIGHTING_COLUMNS`, sorted by step and pair.
    """
    if not len(values):
        return pd.DataFrame({c: np.array([], dtype=float) for c in SIGHTING_COLUMNS})
    x1, x2, v1, v2 = values[:, 0:3], values[:, 3:6], values[:, 6:9], values[:, 9:12]
    r = x2 - x1
    r -= box * np.round(r / box)
    n = r / np.linalg.norm(r, axis=1)[:, None]
    w = v1 - v2
    approach = np.einsum("ij,ij->i", w, n)  # d xi / dt: positive while the spheres approach
    tangential = np.linalg.norm(w - approach[:, None] * n, axis=1)
    ghost = values[:, 14] > 0
    approach[ghost] = force.current_approach(values[ghost, 15], approach[ghost], dt_of_step(step[ghost]))
    ids = values[:, 12:14].astype(np.int64)
    lo, hi = ids.min(axis=1), ids.max(axis=1)
    df = pd.DataFrame(
        {
            "step": step,
            "id_lo": lo,
            "id_hi": hi,
            "overlap": values[:, 15],
            "approach": approach,
            "tangential": tangential,
        }
    )
    df = df.drop_duplicates(["step", "id_lo", "id_hi"])  # a segment's first step repeats the last one's
    touching = pd.concat(
        [df[["step", "id_lo"]].set_axis(["step", "id"], axis=1), df[["step", "id_hi"]].set_axis(["step", "id"], axis=1)]
    )
    per_sphere = touching.groupby(["step", "id"]).size().rename("contacts")
    busy = [df.join(per_sphere, on=["step", side])["contacts"].to_numpy() > 1 for side in ("id_lo", "id_hi")]
    df["multiple"] = (busy[0] | busy[1]).astype(np.int64)
    return df.sort_values(["step", "id_lo", "id_hi"]).reset_index(drop=True)


def sighting_records(sightings):
    """The sightings as the checkpoint folder keeps them: fixed-size binary records (:data:`SIGHTING_RECORD`),
    exact in every double, so that a segment's are appended and cut back on resume by bytes."""
    records = np.empty(len(sightings), dtype=SIGHTING_RECORD)
    for column in SIGHTING_COLUMNS:
        records[column] = sightings[column].to_numpy()
    return records.tobytes()


def read_sightings(path):
    """Sightings written by :func:`sighting_records`."""
    raw = Path(path).read_bytes()
    if len(raw) % SIGHTING_RECORD.itemsize:
        raise ValueError(f"{path}: {len(raw)} bytes, not a whole number of {SIGHTING_RECORD.itemsize}-byte sightings")
    records = np.frombuffer(raw, dtype=SIGHTING_RECORD)
    df = pd.DataFrame({column: records[column] for column in SIGHTING_COLUMNS})
    return df.drop_duplicates(["step", "id_lo", "id_hi"]).reset_index(drop=True)


def step_times(moments):
    """A function step -> simulated time [s] from moments.txt's rows (each sample's last step and its dt)."""
    ends, dts, starts = _sample_steps(moments)
    t_start = np.concatenate([[0.0], np.cumsum((ends - starts) * dts)[:-1]])

    def time_of(step):
        step = np.asarray(step, dtype=float)
        j = np.clip(np.searchsorted(ends, step, side="left"), 0, len(ends) - 1)
        return t_start[j] + (step - starts[j]) * dts[j]

    return time_of


def step_lengths(moments):
    """A function step -> the time step dt [s] that ended at it, from moments.txt's rows (of a segment or a run)."""
    ends, dts, _ = _sample_steps(moments)

    def dt_of(step):
        return dts[np.clip(np.searchsorted(ends, np.asarray(step, dtype=float), side="left"), 0, len(ends) - 1)]

    return dt_of


def _sample_steps(moments):
    ends = moments["step"].to_numpy(dtype=float)
    return ends, moments["dt"].to_numpy(dtype=float), np.concatenate([[0.0], ends[:-1]])


def _to_surface(xi, u, v_t, direction, force, material):
    """Integrate the pair's normal motion from (xi, u), tangential speed v_t, in time ``direction``
    (-1: back, +1: on) until xi = 0; returns (the time taken [s], the approach speed there [m/s]).
    Vectorised RK4, each contact with its own step, 1/_RK4_STEPS_PER_CONTACT of its Hertz time.  The
    force has a xi^{1/2} cusp at the surface, so a step that would cross it is refused and taken again
    :data:`_REFINE` times shorter, :data:`_REFINEMENTS` times over; the last one is interpolated
    linearly (xi is linear in t there)."""
    xi, u = xi.astype(float).copy(), u.astype(float).copy()
    sigma = material.diameter
    swirl = (sigma - xi) * v_t
    energy_speed = np.sqrt(u * u + 0.8 * force.rho_over_mass * xi**2.5)  # speed with the elastic energy returned
    h = direction * hertz_contact_time(energy_speed, material) / _RK4_STEPS_PER_CONTACT
    elapsed, speed = np.zeros_like(xi), np.full_like(xi, np.nan)
    active = np.arange(len(xi))
    t = np.zeros_like(xi)
    level = np.zeros(len(xi), dtype=int)
    for _ in range(_MAX_RK4_STEPS):
        if not len(active):
            break
        x, v, dt, L = xi[active], u[active], h[active], swirl[active]

        def f(x, v, L=L):
            return force.acceleration(x, v, L, sigma)

        k1x, k1v = v, f(x, v)
        k2x, k2v = v + 0.5 * dt * k1v, f(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v)
        k3x, k3v = v + 0.5 * dt * k2v, f(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v)
        k4x, k4v = v + dt * k3v, f(x + dt * k3x, v + dt * k3v)
        x_new = x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        v_new = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        crossed = x_new <= 0
        refine = crossed & (level[active] < _REFINEMENTS)
        h[active[refine]] /= _REFINE
        level[active[refine]] += 1
        crossed &= ~refine
        frac = np.where(crossed, x / np.where(crossed, x - x_new, 1.0), 1.0)  # xi is linear in t near 0
        done = active[crossed]
        elapsed[done] = np.abs(t[done] + frac[crossed] * dt[crossed])
        speed[done] = v[crossed] + frac[crossed] * (v_new[crossed] - v[crossed])
        keep = ~crossed & ~refine
        xi[active[keep]], u[active[keep]] = x_new[keep], v_new[keep]
        t[active[keep]] += dt[keep]
        active = active[keep | refine]
    if len(active):
        raise RuntimeError(
            f"{len(active)} contacts did not end within {_MAX_RK4_STEPS} steps of the two-body force law"
        )
    return elapsed, speed


def collisions(sightings, time_of, force: ContactForce, material, stride):
    """One row per collision (:data:`COLLISION_COLUMNS`) from the sightings of a whole run.

    ``time_of``: step -> time (:func:`step_times`); ``stride``: the dump's stride in steps.  Sightings of
    one pair one stride apart belong to one contact, unless the pair, separating at one sighting,
    approaches at the next (a new impact within a stride).
    """
    if not len(sightings):
        return pd.DataFrame({c: np.array([], dtype=float) for c in COLLISION_COLUMNS})
    s = sightings.sort_values(["id_lo", "id_hi", "step"]).reset_index(drop=True)
    same_pair = (s["id_lo"].diff() == 0) & (s["id_hi"].diff() == 0)
    continues = same_pair & (s["step"].diff() == stride) & ~((s["approach"].shift() < 0) & (s["approach"] > 0))
    contact = np.cumsum(~continues.to_numpy())
    s["contact"] = contact
    groups = s.groupby("contact")
    first, last = groups.head(1).set_index("contact"), groups.tail(1).set_index("contact")
    back_time, g_in = _to_surface(*(first[c].to_numpy() for c in _STATE), -1, force, material)
    on_time, u_out = _to_surface(*(last[c].to_numpy() for c in _STATE), +1, force, material)
    t_first, t_last = time_of(first["step"].to_numpy()), time_of(last["step"].to_numpy())
    g_out = -u_out
    m = material.mass
    multiple = groups["multiple"].max().to_numpy()
    lost = 0.25 * m * (g_in**2 - g_out**2)
    if multiple.any():  # a third sphere's force changes the pair's speeds: add up the pair's own damping work
        busy = multiple > 0
        lost[busy] = _damping_work(s, time_of, force, material, g_in, g_out, first, last, busy)[busy]
    out = pd.DataFrame(
        {
            "onset": t_first - back_time,
            "impact_speed": g_in,
            "rebound_speed": g_out,
            "energy_lost": lost,
            "duration": t_last - t_first + back_time + on_time,
            "sightings": groups.size().to_numpy(),
            "multiple": multiple,
        }
    )
    return out.sort_values("onset", kind="stable").reset_index(drop=True)


def _pair_energy(xi, u, v_t, force, material):
    """Relative kinetic plus elastic energy of a pair over m*: (u^2 + v_t^2)/2 + (2/5) (rho_H/m*) xi^{5/2}."""
    return 0.5 * (u * u + v_t * v_t) + 0.4 * force.rho_over_mass * np.maximum(xi, 0.0) ** 2.5


def _work_between(xi, u, v_t, duration, force, material, substeps=_WORK_SUBSTEPS):
    """Damping work over m* along the two-body motion from (xi, u) for ``duration`` [m^2/s^2] (RK4)."""
    sigma = material.diameter
    swirl = (sigma - xi) * v_t
    h = duration / substeps

    def rhs(x, v):
        return v, force.acceleration(x, v, swirl, sigma), force.damping(x) * v * v

    x, v, work = xi.astype(float).copy(), u.astype(float).copy(), np.zeros_like(xi, dtype=float)
    for _ in range(substeps):
        k1 = rhs(x, v)
        k2 = rhs(x + 0.5 * h * k1[0], v + 0.5 * h * k1[1])
        k3 = rhs(x + 0.5 * h * k2[0], v + 0.5 * h * k2[1])
        k4 = rhs(x + h * k3[0], v + h * k3[1])
        x, v, work = (
            x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
            v + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]),
            work + h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]),
        )
    return work


def _damping_work(s, time_of, force, material, g_in, g_out, first, last, busy):
    """The energy each contact's damping removed [J]: the two-body head and tail (from the surface to the
    first sighting, from the last one back to it), and between two sightings the damping work along the
    two-body motion from the earlier one (a third sphere's push then errs only at second order).  Only
    the contacts ``busy`` (a mask) are integrated; the others' values are not meaningful."""
    m_eff, sigma = material.effective_mass, material.diameter
    swirl_first = (sigma - first["overlap"].to_numpy()) * first["tangential"].to_numpy()
    swirl_last = (sigma - last["overlap"].to_numpy()) * last["tangential"].to_numpy()
    head = 0.5 * (g_in**2 + (swirl_first / sigma) ** 2) - _pair_energy(
        *(first[c].to_numpy() for c in _STATE), force, material
    )
    tail = _pair_energy(*(last[c].to_numpy() for c in _STATE), force, material) - 0.5 * (
        g_out**2 + (swirl_last / sigma) ** 2
    )
    t = time_of(s["step"].to_numpy())
    contact = s["contact"].to_numpy()
    start = np.flatnonzero(contact[1:] == contact[:-1])  # sightings followed by one of the same contact
    start = start[busy[contact[start] - 1]]
    pieces = _work_between(*(s[c].to_numpy()[start] for c in _STATE), t[start + 1] - t[start], force, material)
    seen = np.bincount(contact[start] - 1, pieces, minlength=len(g_in))
    return m_eff * (head + seen + tail)


def binary_loss(impact_speed, setup):
    """(1 - eps^2) g^2 / 4 of an isolated head-on collision of the case's force law at each impact speed
    [m^2/s^2], integrated exactly (dt -> 0) as the rebuilt collisions are: the viscoelastic law of the case's
    material, or the control's constant epsilon, which LIGGGHTS's model hertz gives exactly
    (theory.collision.hertz_model_restitution).  Not the engine's realised epsilon: its time-step bias is
    in the engine's dynamics, not in the rebuilt collisions, for the control as for the viscoelastic gas."""
    g = np.asarray(impact_speed, dtype=float)
    m = setup.material
    eps = setup.restitution.law().epsilon(m.A * m.alpha**0.4 * g**0.2)
    return 0.25 * (1 - eps**2) * g**2


def sample_sums(table, setup):
    """Per sample of the run (rows 1 .. samples; row 0, t = 0, holds zeros): the collisions whose
    onset falls in the sample and their sums, in theory.dsmc's units (speeds in v_T(0), energies in
    m v_T(0)^2): :data:`SUM_COLUMNS`.  ``binary_loss`` is what isolated binary collisions at the same
    impact speeds would remove (:func:`binary_loss`).  The ``_multiple`` sums are
    those of the contacts that touched a third sphere alone."""
    v_T0 = math.sqrt(2 * setup.T0 / setup.material.mass)
    sample = np.ceil(table["onset"].to_numpy() / setup.sample_time - 1e-12).astype(int)
    sample = np.clip(sample, 1, setup.samples)
    g = table["impact_speed"].to_numpy() / v_T0
    values = {
        "collisions": np.ones_like(g),
        "sum_g1": g,
        "sum_g2": g**2,
        "sum_g3": g**3,
        "energy_removed": table["energy_lost"].to_numpy() / (setup.material.mass * v_T0**2),
        "binary_loss": binary_loss(table["impact_speed"].to_numpy(), setup) / v_T0**2,
        "multiple": table["multiple"].to_numpy(dtype=float),
        "seen_once": (table["sightings"].to_numpy() == 1).astype(float),
    }
    for name in ("energy_removed", "binary_loss"):
        values[f"{name}_multiple"] = values[name] * (values["multiple"] > 0)
    out = {name: np.bincount(sample, weights=v, minlength=setup.samples + 1) for name, v in values.items()}
    return pd.DataFrame(out)


def write_collisions(table, path):
    """collisions.csv.gz, byte for byte the same for the same table (gzip without a time stamp): the text
    pandas's ``to_csv(index=False, float_format="%.10g")`` writes, formatted a row at a time (pandas formats
    value by value, 2.4 times slower), at gzip's fastest level (1: 8 times faster than 9, the file 12 % larger)."""
    columns = [table[c].to_numpy() for c in table.columns]
    row = ",".join("%.10g" if c.dtype.kind == "f" else "%d" for c in columns) + "\n"
    rows = zip(*(c.tolist() for c in columns), strict=True)
    text = ",".join(table.columns) + "\n" + "".join(row % values for values in rows)
    # no name and no time in the header: the same bytes wherever and whenever written
    with open(path, "wb") as raw, gzip.GzipFile("", "wb", compresslevel=1, fileobj=raw, mtime=0) as fh:
        fh.write(text.encode())


def read_collisions(path, setup):
    """collisions.csv.gz of one run, verified: its columns, finite values, onsets inside the run and in
    order, impact speeds positive, durations positive and at most one sample long."""
    df = pd.read_csv(path)
    if list(df.columns) != list(COLLISION_COLUMNS):
        raise ValueError(f"{path}: columns {','.join(df.columns)}, expected {','.join(COLLISION_COLUMNS)}")
    values = df.to_numpy(dtype=float)
    checks = {
        "finite values": np.isfinite(values).all(axis=1),
        "onset inside the run": (df["onset"] > -setup.sample_time) & (df["onset"] <= setup.samples * setup.sample_time),
        "positive impact speed": df["impact_speed"] > 0,
        "duration": (df["duration"] > 0) & (df["duration"] < setup.sample_time),
    }
    for check, ok in checks.items():
        ok = np.asarray(ok)
        if not ok.all():
            line = int(np.argmin(ok)) + 2
            raise ValueError(f"{path}, line {line}: {check}: {df.iloc[line - 2].to_dict()}")
    if np.any(np.diff(df["onset"].to_numpy()) < 0):
        raise ValueError(f"{path}: onsets are not in order")
    return df
