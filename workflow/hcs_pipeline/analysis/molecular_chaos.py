"""Counted collisions against molecular chaos, and what each difference does to the cooling.

The Boltzmann-Enskog equation predicts, from a sample's temperature and Sonine coefficients a2, a3,
the collision frequency (Enskog's, with the g2 of tau_c(0)), the collision averages of the normal
impact speed g and the energy a collision removes
(``theory.collision_quadrature.impact_statistics``).  :func:`chaos_ratios` compares the counts of
each sample interval with those predictions.  The same function serves the DSMC, which counts its
collisions exactly and must give ratios of 1 (the zero check), and the DEM (collisions.py).

The DEM's dissipated power over its thermal kinetic energy is the Boltzmann cooling rate times

    (1 + rate) (1 + impact) (1 + realised),

rate = counted collisions / Enskog's - 1; impact = the loss binary collisions at the DEM's impact speeds
would give, per collision, over molecular chaos's - 1 (harder or softer impacts); realised = the
energy the DEM collisions removed over what isolated head-on binary collisions at the same speeds
remove - 1 (oblique contacts of finite duration, contacts of three spheres).  Each relative excess
D acts on ln T like a change of the cooling rate; to first order y = ln T_DEM - ln T_Boltzmann obeys

    dy/dt = -zeta(t) (D(t) + beta y),    beta = d ln zeta / d ln T,

where the beta term is the feedback (a hotter gas collides more often).  :func:`propagate` integrates
it for each D on the run's time grid; the shares add up to the whole to first order.  Energy held
outside the thermal motion (in flow, in contacts) enters the same way (:func:`run_diagnostics`).
"""

import numpy as np
import pandas as pd

from theory import delta_prime_reduced
from theory.collision import contact_energy_time, oblique_loss_ratio, thermal_speed
from theory.collision_quadrature import impact_density, impact_statistics

from ..rundata.columns import DEFECTS, DSMC_SHARE_COLUMNS, RATIO_COLUMNS, SHARE_COLUMNS

__all__ = [
    "chaos_ratios",
    "chaos_cooling_rate",
    "propagate",
    "run_diagnostics",
    "dsmc_diagnostics",
    "predicted_contact_loss",
    "predicted_collision_rate",
    "snapshot_ratios",
    "SNAPSHOT_RATIOS",
    "predicted_uncounted_loss",
    "predicted_stored_energy",
]

_DELTA_T = 1e-4  # relative step in T of beta's finite difference


def _predictions(T, a2, a3, dim, law, delta):
    """Per state: rate (collisions per particle per tau_c(0)), <g^k> in v_T(0)^k, loss per collision in
    m v_T(0)^2, at T = T/T0."""
    rows = []
    for T_k, a2_k, a3_k in zip(T, a2, a3, strict=True):
        dp = float(delta_prime_reduced(delta, T_k)) if law.depends_on_delta else 0.0
        s = impact_statistics(a2_k, a3_k, dim, law=law, delta_prime=dp)
        rows.append(
            {
                "rate": s["rate"] * np.sqrt(T_k),
                **{f"g{k}": s[f"g{k}"] * T_k ** (k / 2) for k in (1, 2, 3)},
                "loss": 0.25 * T_k * s["loss"],
            }
        )
    return pd.DataFrame(rows)


def _interval_mean(values):
    """Trapezoid mean over each interval (rows 1..): the mean of the values at its two ends."""
    values = np.asarray(values)
    return 0.5 * (values[1:] + values[:-1])


def chaos_ratios(samples, particles, dim, law, delta):
    """The counts of each sample interval over molecular chaos's prediction.

    ``samples``: rows 0..S in the reduced units of ``theory.dsmc`` (t in tau_c(0)): ``t_over_tauc0``,
    ``T_over_T0``, ``a2``, ``a3`` (the state at the row's time) and, for the interval that ends at
    the row, ``collisions``, ``sum_g1``, ``sum_g2``, ``sum_g3``, ``energy_removed`` and optionally
    ``binary_loss`` (collisions.SUM_COLUMNS).  ``law``: the restitution law (theory.laws) at
    dissipative parameter ``delta``.

    Returns rows 1..S with ``t_over_tauc0`` (the interval's end), ``predicted`` collisions and
    :data:`RATIO_COLUMNS` (the last two NaN without ``binary_loss``).
    """
    states = _predictions(
        samples["T_over_T0"].to_numpy(), samples["a2"].to_numpy(), samples["a3"].to_numpy(), dim, law, delta
    )
    pred = pd.DataFrame(_interval_mean(states.to_numpy()), columns=states.columns)
    counts = samples.iloc[1:].reset_index(drop=True)
    dt = np.diff(samples["t_over_tauc0"].to_numpy())
    predicted = 0.5 * particles * pred["rate"].to_numpy() * dt
    n = counts["collisions"].to_numpy(dtype=float)
    per = np.where(n > 0, n, np.nan)
    out = {
        "t_over_tauc0": samples["t_over_tauc0"].to_numpy()[1:],
        "predicted": predicted,
        "rate_ratio": n / predicted,
        **{f"g{k}_ratio": counts[f"sum_g{k}"].to_numpy() / per / pred[f"g{k}"].to_numpy() for k in (1, 2, 3)},
        "loss_ratio": counts["energy_removed"].to_numpy() / per / pred["loss"].to_numpy(),
    }
    if "binary_loss" in counts:
        out["impact_ratio"] = counts["binary_loss"].to_numpy() / per / pred["loss"].to_numpy()
        out["realised_ratio"] = (
            counts["energy_removed"].to_numpy() / counts["binary_loss"].replace(0, np.nan).to_numpy()
        )
    else:
        out["impact_ratio"] = out["realised_ratio"] = np.full(len(n), np.nan)
    return pd.DataFrame(out)


def chaos_cooling_rate(T, a2, a3, dim, law, delta):
    """Molecular chaos's cooling rate zeta = -d ln T/dt [1/tau_c(0)] and beta = d ln zeta / d ln T at
    each state (T = T/T0): zeta = nu <(1 - eps^2) g^2> / (2 d), nu the collision frequency."""

    def zeta(T_values):
        p = _predictions(T_values, a2, a3, dim, law, delta)
        return (p["rate"] * p["loss"] * 4 / T_values / (2 * dim)).to_numpy()

    T = np.asarray(T, dtype=float)
    z = zeta(T)
    beta = np.log(zeta(T * (1 + _DELTA_T)) / zeta(T * (1 - _DELTA_T))) / np.log((1 + _DELTA_T) / (1 - _DELTA_T))
    return z, beta


def propagate(t, zeta, beta, defect):
    """y(t) of dy/dt = -zeta (D + beta y), y(0) = 0, on the grid ``t`` (rows 0..S); ``defect`` D holds the
    S interval values (rows 1..S), ``zeta`` and ``beta`` the S + 1 states.  Exact for D, zeta and
    beta constant within an interval (their interval means)."""
    t = np.asarray(t, dtype=float)
    z, b = _interval_mean(zeta), _interval_mean(beta)
    y = np.zeros(len(t))
    for k, (dt, z_k, b_k, d_k) in enumerate(zip(np.diff(t), z, b, np.nan_to_num(defect), strict=True)):
        decay = np.exp(-z_k * b_k * dt)
        y[k + 1] = y[k] * decay - d_k / b_k * (1 - decay)
    return y


def predicted_finite_n(dsmc, setup):
    """The finite-N share predicted from the N-particle gas's one constraint, zero total momentum: it makes
    <v_1 . v_2> = -<v^2>/(N - 1), so a pair's relative velocity is Maxwellian with N/(N - 1) times the
    variance, and the N-particle gas loses energy as the infinite one would at N/(N - 1) times its T:
    zeta_N(T) = s^2 zeta(s^2 T), s^2 = N/(N - 1), a relative defect (1 + beta) ln(N/(N - 1)) to first order
    (beta = d ln zeta/d ln T), propagated through the cooling (:func:`propagate`) along the large-N DSMC
    ``dsmc`` (its T, a2, a3; no number from the DEM runs).  Returns T_N/T_infinity - 1 on its grid."""
    t = dsmc["t_over_tauc0"].to_numpy()
    law = setup.restitution.law()
    zeta, beta = chaos_cooling_rate(
        dsmc["T_over_T0"].to_numpy(), dsmc["a2"].to_numpy(), dsmc["a3"].to_numpy(), setup.dimension, law, setup.delta
    )
    defect = (1 + _interval_mean(beta)) * np.log(setup.particles / (setup.particles - 1))
    return np.expm1(propagate(t, zeta, beta, defect))


def run_diagnostics(ts, particles, dim, law, delta):
    """One run's collisions against molecular chaos, and the shares of ln(T_DEM / T_Boltzmann).

    ``ts``: the run's timeseries (rows 0..S) with T_over_T0, a2, a3, the per-sample sums of
    collisions.SUM_COLUMNS, ``flow`` f (the collective share of the kinetic energy, fourier_shells) and
    ``contact_energy_fraction`` u (elastic energy in contacts over the kinetic).  The predictions use
    the thermal temperature T (1 - f): the collective motion is measured in T but not in the
    relative speeds of neighbours.  The counted losses Q = (1 + D) zeta(T (1 - f)) E (1 - f) then
    remove energy from E (1 + u), E the kinetic energy, so to first order

        d ln T / dt = -zeta(T) (1 + D - (1 + beta) (f + u)) - du/dt:

    energy held in flow or in contacts is not dissipated at the thermal rate, and the gas cools more
    slowly than its T says, an effect that accumulates (for Haff's law a constant f gives
    (1 + beta) f / beta, three times f).  Shares: ``share_rate``, ``share_impact``,
    ``share_realised`` (:func:`propagate` of each D), ``share_uncounted`` (of the energy balance's
    loss, the drop of E (1 + u), beyond the counted losses, over chaos's: what the rebuilt collisions miss,
    e.g. the integration's excess loss per contact), ``share_flow`` (of
    -(1 + beta) f) and ``share_stored`` (of -(1 + beta) u, and -u: T misses the energy in contacts);
    ``share_realised`` split into ``share_two_body`` (of the defect of the contacts without a third sphere)
    and ``share_three_body`` (the rest; columns.CONTACT_SPLIT_COLUMNS).
    ``T_rebuilt_over_T0`` = T exp(-sum of the shares): the temperature the run would have had without
    the measured defects, i.e. its estimate of the Boltzmann gas's; its seed-to-seed scatter is far
    below T's, because the shares follow each seed's own fluctuations (a control variate).  Row 0 of
    the ratios is NaN.
    """
    flow, stored = ts["flow"].to_numpy(), ts["contact_energy_fraction"].to_numpy()
    thermal = ts["T_over_T0"].to_numpy() * (1 - flow)
    states = ts.assign(T_over_T0=thermal)
    ratios = chaos_ratios(states, particles, dim, law, delta)
    zeta, beta = chaos_cooling_rate(thermal, ts["a2"].to_numpy(), ts["a3"].to_numpy(), dim, law, delta)
    t = ts["t_over_tauc0"].to_numpy()
    out = {c: np.concatenate([[np.nan], ratios[c].to_numpy()]) for c in RATIO_COLUMNS}
    out["zeta_chaos"] = zeta
    for d in DEFECTS:
        out[f"share_{d}"] = propagate(t, zeta, beta, ratios[f"{d}_ratio"].to_numpy() - 1)
    out["share_uncounted"] = propagate(t, zeta, beta, _uncounted(ts, particles, dim, zeta))
    undissipated = -(1 + _interval_mean(beta))
    out["share_flow"] = propagate(t, zeta, beta, undissipated * _interval_mean(flow))
    out["share_stored"] = _stored_share(t, zeta, beta, stored)
    out["share_two_body"] = propagate(t, zeta, beta, _two_body_ratio(ts) - 1)
    out["share_three_body"] = out["share_realised"] - out["share_two_body"]
    out["T_rebuilt_over_T0"] = ts["T_over_T0"].to_numpy() * np.exp(-sum(out[c] for c in SHARE_COLUMNS))
    return pd.DataFrame(out)


def _stored_share(t, zeta, beta, stored):
    """The share of ln T of the energy ``stored`` in contacts (u, over the kinetic): not dissipated, a defect
    -(1 + beta) u, and missing from T (-u)."""
    return propagate(t, zeta, beta, -(1 + _interval_mean(beta)) * _interval_mean(stored)) - stored


def _two_body_ratio(ts):
    """Per interval: the loss of the contacts that touched no third sphere over what head-on collisions at
    their impact speeds remove (NaN without such contacts: no defect)."""
    removed = ts["energy_removed"].to_numpy()[1:] - ts["energy_removed_multiple"].to_numpy()[1:]
    binary = ts["binary_loss"].to_numpy()[1:] - ts["binary_loss_multiple"].to_numpy()[1:]
    return np.divide(removed, binary, out=np.full_like(removed, np.nan), where=binary > 0)


def _uncounted(ts, particles, dim, zeta):
    """Per interval: the energy the gas lost (kinetic plus stored, dim N T / 4 in m v_T(0)^2) beyond the losses
    of the collisions counted in it, over the loss molecular chaos predicts for it (the interval's mean energy
    times ``zeta`` and its length): to first order the relative excess of the cooling rate, as the other
    defects are.  Not over the counted losses: a contact in progress at an interval's end is counted whole in
    the interval of its onset, so the balance of one interval scatters around the counted losses with a part
    that grows with them, and the mean of the ratio of the two is biased (by -0.17 % of T at 60 tau_c(0) in a
    gas of 1200 spheres at delta = 0.3, where 25 collisions make a late interval); their difference telescopes."""
    energy = dim * particles / 4 * ts["T_over_T0"].to_numpy() * (1 + ts["contact_energy_fraction"].to_numpy())
    counted = ts["energy_removed"].to_numpy()[1:]
    expected = _interval_mean(energy) * _interval_mean(zeta) * np.diff(ts["t_over_tauc0"].to_numpy())
    return (-np.diff(energy) - counted) / expected


def dsmc_diagnostics(samples, particles, dim, law, delta):
    """:func:`run_diagnostics` of a DSMC run (``theory.dsmc.run``'s samples): {column: values} of
    :data:`DSMC_SHARE_COLUMNS` and ``T_rebuilt_over_T0``.  A Boltzmann gas of N particles is not
    molecular chaos's: in a gas of zero total momentum a particle's partners move against it on average
    (<v_1.v_2> = -<v^2>/(N - 1)), which the counts see as more and harder collisions than T, a2, a3
    predict, a 1/N effect.  Its diagnosed shares are what the DEM's are measured against."""
    gas = samples.assign(
        flow=0.0,
        contact_energy_fraction=0.0,
        binary_loss=samples["energy_removed"],
        energy_removed_multiple=0.0,
        binary_loss_multiple=0.0,
    )
    out = run_diagnostics(gas, particles, dim, law, delta)
    return {c: out[c].to_numpy() for c in (*DSMC_SHARE_COLUMNS, "T_rebuilt_over_T0")}


#: Temperatures (log-spaced over a run's range) at which :func:`predicted_contact_loss` solves the collisions.
_CONTACT_LOSS_NODES = 5


def predicted_contact_loss(ensemble, setup):
    """The contact-loss share predicted without the DEM's collisions: isolated frictionless collisions of
    finite duration (theory.collision.oblique_loss_ratio: the pair's normal turns during the contact) over
    head-on ones, averaged over molecular chaos at the ensemble's thermal T(t), propagated through the
    cooling as the measured ``share_realised`` is (:func:`propagate`).  What the DEM's measured share has
    beyond it: contacts with a third sphere, the integration's error per contact, and the velocity
    correlations of the real gas.  A constant restitution's collisions are LIGGGHTS's ``model hertz`` at the
    epsilon it is asked for (whose head-on restitution is that epsilon).  Returns the share on the ensemble's
    grid."""
    t = ensemble["t_over_tauc0"].to_numpy()
    thermal = ensemble["T_over_T0"].to_numpy() * (1 - ensemble["flow"].to_numpy())
    grid = np.geomspace(thermal.min(), thermal.max(), _CONTACT_LOSS_NODES)
    epsilon = setup.restitution.epsilon  # None: the viscoelastic law
    ratio = [oblique_loss_ratio(T * setup.T0, setup.material, setup.dimension, 6, epsilon) for T in grid]
    defect = np.interp(np.log(_interval_mean(thermal)), np.log(grid), ratio) - 1
    law = setup.restitution.law()
    zeta, beta = chaos_cooling_rate(
        thermal, ensemble["a2"].to_numpy(), ensemble["a3"].to_numpy(), setup.dimension, law, setup.delta
    )
    return propagate(t, zeta, beta, defect)


def predicted_collision_rate(ensemble, setup):
    """The collision-rate share predicted from the gas's structure instead of its counted collisions: the
    approaching pairs' contact value g_in(sigma+) each sample's snapshot gives (pair_distances.contact_values;
    the ensemble's ``contact_in``) over the g2 of Enskog's frequency (Carnahan-Starling, Henderson in 2D, at the
    case's packing fraction), the rate's relative defect if the approaching pairs at contact had molecular
    chaos's velocities, propagated through the cooling as the measured ``share_rate`` is (:func:`propagate`).
    What the measured share has beyond it is the velocity correlation of the pairs about to collide.

    Returns the share on the ensemble's grid (its error: the seeds' jackknife, analysis.beyond)."""
    t = ensemble["t_over_tauc0"].to_numpy()
    thermal = ensemble["T_over_T0"].to_numpy() * (1 - ensemble["flow"].to_numpy())
    law = setup.restitution.law()
    zeta, beta = chaos_cooling_rate(
        thermal, ensemble["a2"].to_numpy(), ensemble["a3"].to_numpy(), setup.dimension, law, setup.delta
    )
    return propagate(t, zeta, beta, ensemble["contact_in"].to_numpy()[1:] / setup.g2 - 1)


#: The columns of :func:`snapshot_ratios`.
SNAPSHOT_RATIOS = ("rate_ratio_snapshot", "g1_ratio_snapshot", "g2_ratio_snapshot", "g3_ratio_snapshot")


def snapshot_ratios(ensemble, setup, times):
    """The collisions the approaching pairs at contact imply, over molecular chaos's, over the interval from the
    time before (0 for the first) to each of ``times``: ``rate_ratio_snapshot``, the mean of contact_in_g1 (the
    approaching pairs' contact value weighted by their normal speed, the rate's) over g2 times chaos's mean
    approach speed at contact (sqrt(2/pi) v_T for a Maxwell gas, times the Sonine factor of the rate), and
    ``g{k}_ratio_snapshot``, the collisions' <g^k> = mean contact_in_g(k+1) / mean contact_in_g1 over chaos's
    (theory.collision_quadrature.impact_statistics), each sample's speeds in its own thermal v_T (so that the
    samples of a window weigh alike as T falls) and chaos at its a2, a3.  Counted from the pairs before they
    touch, not from the collisions: beside the counted rate_ratio and g{k}_ratio, what the velocity correlation
    of the pairs about to collide does."""
    t = ensemble["t_over_tauc0"].to_numpy()
    v_T = np.sqrt(ensemble["T_over_T0"].to_numpy() * (1 - ensemble["flow"].to_numpy()))  # in v_T(0)
    chaos = pd.DataFrame(
        [impact_statistics(a2, a3, setup.dimension) for a2, a3 in zip(ensemble["a2"], ensemble["a3"], strict=True)]
    )
    weighted = {j: ensemble[f"contact_in_g{j}"].to_numpy() / v_T**j for j in (1, 2, 3, 4)}
    edges = np.concatenate([[0.0], times])
    out = {c: [] for c in SNAPSHOT_RATIOS}
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        inside = (t > lo) & (t <= hi)
        flux = weighted[1][inside].mean()
        expected = setup.g2 * np.sqrt(2 / np.pi) * chaos["rate"].to_numpy()[inside].mean()
        out["rate_ratio_snapshot"].append(flux / expected)
        for k in (1, 2, 3):
            moment = weighted[k + 1][inside].mean() / flux
            out[f"g{k}_ratio_snapshot"].append(moment / chaos[f"g{k}"].to_numpy()[inside].mean())
    return {c: np.array(v) for c, v in out.items()}


def _pair_excess(pairs):
    """Per node temperature (rows) and speed (columns) of the isolated pairs (engine.isolated_collisions): the
    engine's loss beyond the rebuilt one over the rebuilt one, the phases' mean of each over the mean, and its
    standard error (the phases' scatter; they are evenly spread, so it bounds the error of their mean)."""
    excess = pairs["engine_loss"] - pairs["rebuilt_loss"]
    grouped = pairs.assign(excess=excess).groupby(["T_over_T0", "speed"])
    mean = grouped["excess"].mean() / grouped["rebuilt_loss"].mean()
    error = grouped["excess"].std() / np.sqrt(grouped.size()) / grouped["rebuilt_loss"].mean()
    return mean.unstack(), error.unstack()


def _hats(x, nodes):
    """The linear interpolation from ``nodes`` (held beyond them) at each x as weights: (len(x), len(nodes))."""
    return np.column_stack([np.interp(x, nodes, unit) for unit in np.eye(len(nodes))])


def _loss_weights(T_nodes, speeds, thermal, a2, a3, dim, law, delta):
    """Per state (T, a2, a3) the weights, over (node, speed), that turn the pairs' excess into the state's
    defect: the excess interpolated to its T (linear in ln T) and averaged over molecular chaos's collisions
    weighted by each one's loss under ``law`` (linear in ln g between the speeds, held beyond them).
    Returns (states, nodes * speeds)."""
    at_T = _hats(np.log(thermal), np.log(T_nodes))
    out = np.empty((len(thermal), len(T_nodes) * len(speeds)))
    for i, (T, a2_i, a3_i) in enumerate(zip(thermal, a2, a3, strict=True)):
        g, rate = impact_density(a2_i, a3_i, dim)
        eps = law.epsilon(float(delta_prime_reduced(delta, T)) * g**0.2) if law.depends_on_delta else law.epsilon(g)
        weight = rate * (1 - eps**2) * g**2
        by_speed = weight @ _hats(np.log(g), np.log(speeds)) / weight.sum()
        out[i] = np.outer(at_T[i], by_speed).ravel()
    return out


def predicted_uncounted_loss(ensemble, setup, pairs):
    """The uncounted-loss share predicted from isolated collisions, head-on and oblique, run through the case's
    own engine input at its time step (``pairs``: engine.isolated_collisions.collide_pairs at a few
    temperatures): the engine's loss beyond the rebuilt one, averaged over molecular chaos's loss-weighted
    normal impact speeds at the ensemble's thermal T(t), a2, a3, propagated through the cooling as the measured
    ``share_uncounted`` is (:func:`propagate`).  What the measured share has beyond it: contacts with a third
    sphere, the gas's correlations, whatever else the counted collisions miss.

    Returns (share, standard error) on the ensemble's grid; the error is that of the pairs' phase means,
    propagated (the share is linear in each of them)."""
    t = ensemble["t_over_tauc0"].to_numpy()
    thermal = ensemble["T_over_T0"].to_numpy() * (1 - ensemble["flow"].to_numpy())
    a2, a3 = ensemble["a2"].to_numpy(), ensemble["a3"].to_numpy()
    law = setup.restitution.law()
    zeta, beta = chaos_cooling_rate(thermal, a2, a3, setup.dimension, law, setup.delta)
    mean, error = _pair_excess(pairs)
    states = (_interval_mean(thermal), _interval_mean(a2), _interval_mean(a3))
    weights = _loss_weights(
        mean.index.to_numpy(float), mean.columns.to_numpy(float), *states, setup.dimension, law, setup.delta
    )
    share = propagate(t, zeta, beta, weights @ mean.to_numpy().ravel())
    parts = [propagate(t, zeta, beta, weights[:, k] * e) for k, e in enumerate(error.to_numpy().ravel())]
    return share, np.sqrt(np.sum(np.square(parts), axis=0))


#: Impact speeds (log-spaced, per run) at which :func:`predicted_stored_energy` integrates a contact.
_STORED_ENERGY_NODES = 48


def predicted_stored_energy(ensemble, setup):
    """The energy in contacts, u = U / E_kin, and the stored-energy share, predicted without the DEM's contacts:
    head-on collisions (theory.collision.contact_energy_time: the elastic energy over a contact; a constant
    restitution's is LIGGGHTS's ``model hertz``) at molecular chaos's collision rate and impact speeds (Enskog's
    frequency, the ensemble's thermal T(t), a2, a3), u = nu <int V dt> / (d T) (a gas of collision rate nu per
    particle holds nu/2 <int V dt> per particle), and the share as run_diagnostics makes it of the measured u.
    Oblique contacts, shorter and shallower, are taken at their normal speed.  Returns (u, share) on the
    ensemble's grid."""
    t = ensemble["t_over_tauc0"].to_numpy()
    T = ensemble["T_over_T0"].to_numpy()
    thermal = T * (1 - ensemble["flow"].to_numpy())
    a2, a3 = ensemble["a2"].to_numpy(), ensemble["a3"].to_numpy()
    v_T0 = float(thermal_speed(setup.T0, setup.material.mass))
    table = np.geomspace(0.01 * v_T0 * np.sqrt(thermal.min()), 11 * v_T0 * np.sqrt(thermal.max()), _STORED_ENERGY_NODES)
    stored = np.log(contact_energy_time(table, setup.material, setup.restitution.epsilon))
    u = np.empty(t.size)
    for i, (T_i, a2_i, a3_i) in enumerate(zip(thermal, a2, a3, strict=True)):
        g, rate = impact_density(a2_i, a3_i, setup.dimension)  # g in v_T(T), rate in 1/tau_c(T)
        speeds = np.clip(g * v_T0 * np.sqrt(T_i), table[0], table[-1])
        per_contact = rate @ np.exp(np.interp(np.log(speeds), np.log(table), stored))  # nu <int V dt>, x tau_c(T)
        u[i] = per_contact * np.sqrt(T_i) / setup.tauc0 / (setup.dimension * T[i] * setup.T0)
    law = setup.restitution.law()
    zeta, beta = chaos_cooling_rate(thermal, a2, a3, setup.dimension, law, setup.delta)
    return u, _stored_share(t, zeta, beta, u)
