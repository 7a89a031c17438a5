"""The paper's qualitative claims about the homogeneous cooling state, each tested against the run's data.

A claim about an approximation of the kinetic theory is tested twice: as the paper states it, within
its own theory (the adiabatic against the numerical solution of its ODE), and against the exact
solution of the Boltzmann-Enskog equation (DSMC with the exact restitution law, with its standard
errors over seeds), which is what the approximation is for.  DEM is not the reference here: it
differs from the Boltzmann solution by the effects the attribution table lists as part (iv).  The
claim on epsilon is tested with LIGGGHTS binary collisions.  The paper's HCS section is 3D, so are the
cases that test its claims.  Every number is computed here; a claim that no case of the run can test
says so.
"""

import numpy as np
import pandas as pd

from ..rundata.columns import column, err
from .compare import A2_Z_LIMIT, T_Z_LIMIT

__all__ = ["evaluate_claims", "CLAIMS", "RELAXED_AFTER", "A2_THEORY_TOLERANCE", "T_THEORY_TOLERANCE"]

#: The claims of the paper's HCS section, in its words (Section II, text around Figs. 1-4).
CLAIMS = {
    "adiabatic_small_delta": "the adiabatic approximation is accurate for delta < 0.05 after 5-10 collisions",
    "adiabatic_up_to_02": "the adiabatic a2 agrees with the numerical solution up to delta = 0.2",
    "adiabatic_temperature": "the adiabatic T coincides with the numerical one for 0 < delta <= 0.2",
    "linear_fails": "the linear theory fails with growing delta",
    "fast_relaxation": "the fast relaxation takes 5-10 collisions whatever a2(0) is",
    "epsilon_at_02": "delta = 0.2 means epsilon of about 0.75 at the thermal speed",
}
#: Time from which the claims about the state after the fast relaxation are tested [tau_c(0)].
RELAXED_AFTER = 10.0
#: "Agrees" and "coincides" within the paper's theory: a2 within 10 %, T within 1 % of the numerical solution.
A2_THEORY_TOLERANCE = 0.10
T_THEORY_TOLERANCE = 0.01


def _late(case):
    return case["theory"]["t_over_tauc0"].to_numpy() >= RELAXED_AFTER


def _vs_theory(case, q):
    """Largest relative deviation of the adiabatic from the numerical solution after RELAXED_AFTER."""
    th, sel = case["theory"], _late(case)
    return float(np.max(np.abs(th[f"{q}_adiabatic"][sel] / th[f"{q}_numerical"][sel] - 1)))


def _vs_dsmc(case, variant, q):
    """(largest relative deviation, largest |deviation| in DSMC standard errors) after RELAXED_AFTER."""
    th, ref, sel = case["theory"], case["dsmc"], _late(case)
    diff = (ref[q] - th[column(q, variant)])[sel]
    scale = np.abs(ref[q][sel]) if q == "T_over_T0" else 1.0
    return float(np.max(np.abs(diff / scale))), float(np.max(np.abs(diff / ref[err(q)][sel])))


def _row(claim, tested, number, verdict):
    return {"claim": CLAIMS[claim], "tested on": tested, "number": number, "verdict": verdict}


def _two_way(claim, cases, q, theory_tolerance, z_limit):
    if not cases:
        return _row(claim, "-", "-", "not tested: no case in the delta range of the claim")
    inside = {c["name"]: _vs_theory(c, q) for c in cases}
    outside = {c["name"]: _vs_dsmc(c, "adiabatic", q) for c in cases}
    worst_in, worst_out = max(inside, key=inside.get), max(outside, key=lambda k: outside[k][1])
    gap = f"{100 * outside[worst_out][0]:.2g} %" if q == "T_over_T0" else f"{outside[worst_out][0]:.3f}"
    number = (
        f"adiabatic vs the paper's ODE: {100 * inside[worst_in]:.2g} % ({worst_in}); vs DSMC: {gap}, "
        f"{outside[worst_out][1]:.1f} sigma ({worst_out})"
    )
    holds_in, holds_out = inside[worst_in] <= theory_tolerance, outside[worst_out][1] <= z_limit
    verdict = (
        f"{'holds' if holds_in else 'fails'} within the paper's theory; "
        f"{'holds' if holds_out else 'fails'} against the Boltzmann solution"
    )
    return _row(claim, ", ".join(inside), number, verdict)


def _linear_row(cases):
    three_d = sorted((c for c in cases if c["dimension"] == 3 and c["delta"] > 0), key=lambda c: c["delta"])
    if len(three_d) < 2:
        return _row("linear_fails", "-", "-", "not tested: needs two 3D cases of different delta")
    devs = [_vs_dsmc(c, "linear", "T_over_T0") for c in three_d]
    grows = all(b[0] > a[0] for a, b in zip(devs, devs[1:], strict=False))
    text = ", ".join(f"{100 * d[0]:.2g} % at delta = {c['delta']:.3g}" for c, d in zip(three_d, devs, strict=True))
    return _row(
        "linear_fails",
        ", ".join(c["name"] for c in three_d),
        f"|T_DSMC/T_linear - 1| after {RELAXED_AFTER:g} tau_c(0): {text}",
        "holds" if grows and devs[-1][1] > T_Z_LIMIT else "fails",
    )


def _collisions(df):
    """Collisions per particle since t = 0: the rate scales as sqrt(T) in units of 1/tau_c(0)."""
    s, rate = df["t_over_tauc0"].to_numpy(), np.sqrt(df["T_over_T0"].to_numpy())
    return np.concatenate([[0.0], np.cumsum(np.diff(s) * (rate[1:] + rate[:-1]) / 2)])


def _relaxation_row(cases):
    started = [c for c in cases if abs(c["dsmc"]["a2"].iloc[0]) >= 0.05]
    if not started:
        return _row("fast_relaxation", "-", "-", "not tested: no case starts with |a2(0)| >= 0.05")
    parts, ok = [], True
    for c in started:
        ref = c["dsmc"]
        a2 = ref["a2"].to_numpy()
        late = np.interp(RELAXED_AFTER, ref["t_over_tauc0"], ref["a2"])  # the state after the fast relaxation
        relaxed = np.abs(a2 - late) <= 0.1 * abs(a2[0] - late)
        first = next(i for i in range(len(relaxed)) if relaxed[i:].all()) if relaxed[-1] else None
        if first is None:
            parts.append(f"{c['name']}: not relaxed by the end")
            ok = False
            continue
        n = _collisions(ref)[first]
        ok &= n <= 10
        parts.append(f"{c['name']} (a2(0) = {a2[0]:+.3f}): {n:.1f} collisions")
    return _row(
        "fast_relaxation",
        ", ".join(c["name"] for c in started),
        "DSMC: a2 within 10 % of its initial distance from the relaxed a2 after " + "; ".join(parts),
        "holds" if ok else "fails",
    )


def _epsilon_row(restitution, binary_delta, thermal_speed):
    eps = float(np.interp(np.log(thermal_speed), np.log(restitution["g"]), restitution["eps_liggghts"]))
    number = f"LIGGGHTS binary collisions at delta = {binary_delta:g}: epsilon(v_T(0)) = {eps:.3f}"
    if abs(binary_delta - 0.2) > 1e-9:
        return _row("epsilon_at_02", "binary collisions", number, "not tested: the sweep is not at delta = 0.2")
    return _row("epsilon_at_02", "binary collisions", number, "holds" if abs(eps - 0.75) <= 0.02 else "fails")


def evaluate_claims(cases, restitution, binary_delta, thermal_speed):
    """One row per claim: what it was tested on, the number behind it, the verdict.

    ``cases``: dicts with ``name``, ``delta``, ``dimension``, ``theory`` (theory.csv) and ``dsmc`` (the DSMC
    with the exact law on the theory's grid: t_over_tauc0, T_over_T0, T_over_T0_err, a2, a2_err) of the
    viscoelastic cases; ``restitution``: restitution.csv (LIGGGHTS epsilon(g), g in m/s) of the sweep at
    ``binary_delta``; ``thermal_speed``: v_T(0) [m/s].
    """
    three_d = [c for c in cases if c["dimension"] == 3]  # the paper's HCS section is 3D
    small = [c for c in three_d if 0 < c["delta"] < 0.05 + 1e-12]
    upto = [c for c in three_d if 0 < c["delta"] <= 0.2 + 1e-12]
    rows = [
        _two_way("adiabatic_small_delta", small, "a2", A2_THEORY_TOLERANCE, A2_Z_LIMIT),
        _two_way("adiabatic_up_to_02", upto, "a2", A2_THEORY_TOLERANCE, A2_Z_LIMIT),
        _two_way("adiabatic_temperature", upto, "T_over_T0", T_THEORY_TOLERANCE, T_Z_LIMIT),
        _linear_row(cases),
        _relaxation_row(cases),
        _epsilon_row(restitution, binary_delta, thermal_speed),
    ]
    return pd.DataFrame(rows)
