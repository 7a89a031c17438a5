"""The self-contained HTML report (figures embedded as base64, no network needed): data -> context.

The prose and the layout are in workflow/templates/report.html.j2 (Jinja2); this module turns the
pipeline's tables into what the template shows: formatted tables (:func:`table`), embedded figures,
and the sentences whose numbers it computes.  The first screen is the summary (:func:`summary_table`):
per case, DEM and the Boltzmann solution against the paper's ODE, and what accounts for the gap.
"""

import base64
import math
import subprocess
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from jinja2 import Environment, FileSystemLoader, StrictUndefined

import theory
from theory.coefficients import label
from theory.coefficients import table as coefficient_table
from theory.printed import compare_with_print

from ..analysis.attribution import FAMILY_PARTS, PARTS, attribution_times, summary_sentence
from ..analysis.beyond import SHARES
from ..analysis.compare import A2_Z_LIMIT, LIMIT_WINDOW, T_Z_LIMIT
from ..analysis.summary import FAILS_AT, failing_predictions
from ..config.settings import case_setup
from ..engine.restitution_sweep import RESTITUTION_TOLERANCE, realised_epsilon
from ..rundata.columns import column, err
from ..rundata.homogeneity import FALSE_ALARM, homogeneous_until, limits
from ..rundata.provenance import verify_run

__all__ = [
    "instability_section",
    "instability_sentences",
    "engine_versions",
    "git_commit",
    "run_statistics",
    "case_table",
    "contact_energy_table",
    "homogeneity_warnings",
    "theory_table",
    "errata_table",
    "table",
    "embedded_figure",
    "summary_table",
    "beyond_section",
    "why_section",
    "extrapolation_section",
    "control_section",
    "contact_energy_section",
    "transport_section",
    "provenance_section",
    "verdict_section",
    "cases_section",
    "contact_section",
    "coefficients_section",
    "case_figures_section",
    "config_section",
    "render",
    "TEMPLATES",
]

#: The report's Jinja2 templates.
TEMPLATES = Path(__file__).resolve().parents[2] / "templates"


def engine_versions(log_texts):
    """The engines' own first log lines (their versions), each once: "LIGGGHTS (Version ...)", "LAMMPS (...)"."""
    firsts = [text.splitlines()[0].strip() if text.strip() else "unknown" for text in log_texts]
    return " and ".join(dict.fromkeys(firsts)) or "unknown"


def git_commit(folder):
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=folder, capture_output=True, text=True, check=True)
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"], cwd=folder, capture_output=True, text=True
        ).stdout.strip()
        return out.stdout.strip() + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


def run_statistics(stats_paths, benchmark_paths, origins):
    """One row per run: steps (and the share the adaptive step saved), LIGGGHTS loop time, Snakemake job
    time, overhead, particle-steps per second; each run.json checked against its seal and its run's
    ``origins`` (``provenance.verify_run``)."""
    rows = []
    for stats_path, bench_path, run_origin in zip(stats_paths, benchmark_paths, origins, strict=True):
        stats = verify_run(stats_path, run_origin)
        job_s = float(pd.read_csv(bench_path, sep="\t")["s"].iloc[0])
        rows.append(
            {
                "case": stats["case"],
                "seed": stats["seed"],
                "atoms": stats["atoms"],
                "steps": stats["steps"],
                "steps_fixed_dt": stats["steps_fixed_dt"],  # at the time step of t = 0
                "steps_saved": 1 - stats["steps"] / stats["steps_fixed_dt"],  # by the adaptive time step
                "ranks": stats["procs"],
                "engine_s": stats["wall_s"],
                "job_s": job_s,
                "overhead_s": job_s - stats["wall_s"],
                "particle_steps_per_s": stats["particle_steps_per_s"],
            }
        )
    return pd.DataFrame(rows)


def case_table(config, ensembles):
    """One row per case: its set-up and what was measured (``ensembles``: verified ensemble.csv frames)."""
    rows = []
    for case, ensemble in zip(config["cases"], ensembles, strict=True):
        setup = case_setup(config, case)
        rows.append(
            {
                "case": setup.name,
                "dimension": setup.dimension,
                "delta": setup.delta,
                "A [s]": setup.material.A,
                "packing fraction": setup.packing_fraction,
                "g2": setup.g2,
                "N": setup.particles,
                "seeds": len(case["seeds"]),
                "t_max [tau_c(0)]": case["t_max"],
                "dt(0) [s]": setup.dt,
                "steps at dt(0)": setup.steps,
                "adaptive dt": setup.adaptive,
                "eps(v_T(0))": setup.initial_restitution,
                "collision / free time": setup.collision_to_free_time,
                "contact fraction": ensemble["contact_fraction"].mean(),
                "a2(0) measured": ensemble["a2"].iloc[0],
                "a3(0) measured": ensemble["a3"].iloc[0],
                "T/T0 at end": ensemble["T_over_T0"].iloc[-1],
                "max shear signal": ensemble["shear_signal_max"].max(),
                "max density signal": ensemble["density_signal_max"].max(),
                "homogeneous until [tau_c(0)]": homogeneous_until(ensemble, setup.dimension),
            }
        )
    return pd.DataFrame(rows)


def contact_energy_table(config, ensembles):
    """Per case, at the attribution times: T/T0 of the kinetic energy and of the kinetic plus the elastic
    energy in contacts, and the elastic over the kinetic energy (seed means, standard errors)."""
    rows = []
    for case, ensemble in zip(config["cases"], ensembles, strict=True):
        setup = case_setup(config, case)
        grid = ensemble["t_over_tauc0"].to_numpy()
        for t in attribution_times(case["t_max"]):
            at = {c: float(np.interp(t, grid, ensemble[c].to_numpy())) for c in ensemble.columns}
            rows.append(
                {
                    "case": setup.name,
                    "t [tau_c(0)]": t,
                    "collision / free time": setup.collision_to_free_time,
                    "T/T0 kinetic": at["T_over_T0"],
                    "T/T0 kinetic err": at["T_over_T0_err"],
                    "T/T0 with contacts": at["T_total_over_T0"],
                    "contact energy / kinetic [%]": 100 * at["contact_energy_fraction"],
                    "contact energy / kinetic err [%]": 100 * at["contact_energy_fraction_err"],
                }
            )
    return pd.DataFrame(rows)


def homogeneity_warnings(cases):
    """One sentence per case whose gas left the homogeneous state (``cases``: :func:`case_table`)."""
    left = cases[np.isfinite(cases["homogeneous until [tau_c(0)]"])]
    return [
        f"{row['case']}: the gas left the homogeneous state at t = {row['homogeneous until [tau_c(0)]']:.3g} "
        f"tau_c(0) (a Fourier mode of the box scale above its threshold: shear signal up to "
        f"{row['max shear signal']:.3g}, density signal up to {row['max density signal']:.3g}); the comparison "
        "leaves out the rest of the run"
        for _, row in left.iterrows()
    ]


def theory_table(dim):
    rows = []
    for key, value in coefficient_table(dim).items():
        text, ok = compare_with_print(dim, key, value)
        rows.append(
            {
                "quantity": label(key, dim),
                "value": f"{value:.6f}",
                "paper": text or "-",
                "agrees": {True: "yes", False: "no: erratum", None: "-"}[ok],
            }
        )
    return pd.DataFrame(rows)


def errata_table():
    """The table of errata in theory/ERRATA.md as a DataFrame (its header starts '| # ', rows '| E')."""
    lines = (Path(theory.__file__).parent / "ERRATA.md").read_text().splitlines()
    split = [
        [cell.strip() for cell in line.strip().strip("|").split(" | ")]
        for line in lines
        if line.startswith(("| # ", "| E"))
    ]
    return pd.DataFrame(split[1:], columns=split[0])


def _cell(value, digits):
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if math.isnan(value):
            return "–"
        if math.isinf(value):
            return "∞" if value > 0 else "−∞"
        if float(value).is_integer() and abs(value) < 1e6:
            return str(int(value))
        return f"{value:.{digits}g}"
    return str(value)


def table(df, digits=4):
    """A DataFrame as the template's table: its column names and its cells formatted (``digits``
    significant digits, NaN as a dash)."""
    return {
        "columns": [str(c) for c in df.columns],
        "rows": [[_cell(v, digits) for v in row] for row in df.itertuples(index=False, name=None)],
    }


def embedded_figure(path, caption=None):
    data = base64.b64encode(Path(path).read_bytes()).decode()
    return {"data": data, "name": Path(path).name, "caption": caption}


def _points(value, err=None, digits=2):
    text = f"{100 * value:+.{digits}f}"
    return text if err is None or not np.isfinite(err) else f"{text} ± {100 * err:.{digits}f}"


def _optional_points(value, digits=2):
    """:func:`_points` of a value that may be missing (NaN): None then."""
    return _points(value, digits=digits) if np.isfinite(value) else None


_PART_NAMES = {
    "eps_series": "(i) the ε(g) series",
    "delta_expansion": "(ii) the δ′ expansion",
    "sonine_truncation": "(iii) the Sonine truncation",
    "beyond_boltzmann": "(iv) DEM beyond Boltzmann",
}


def _largest_part(row):
    value = "" if np.isnan(row["largest_part_value"]) else f" ({_points(row['largest_part_value'])})"
    return _PART_NAMES[row["largest_part"]] + value + ("; parts cancel" if row["parts_cancel"] else "")


def _largest_share(row):
    name = SHARES.get(row["largest_share"], "the remainder")
    return f"{name} ({_points(row['largest_share_value'], row['largest_share_err'])})"


def _mark(value, err):
    ok = np.isfinite(err) and err > 0 and abs(value) <= 2 * err
    return ("✓ agrees", "ok") if ok else ("✗ differs", "fail")


_GAS = {"viscoelastic": "viscoelastic", "constant": "constant ε"}


def summary_table(summary):
    """The first screen, from results/hcs/summary.csv (analysis.summary): one row per case at its last
    attribution time, in % of the theory's T."""
    rows = [
        {
            "case": r["case"],
            "gas": _GAS[r["gas"]],
            "t [τc(0)]": _cell(r["t_over_tauc0"], 3),
            "theory": r["theory"],
            "DEM vs theory [%]": _points(r["dem"], r["dem_err"]),
            "theory vs DEM": _mark(r["dem"], r["dem_err"])[0],
            "Boltzmann vs theory [%]": _points(r["boltzmann"]),
            "DEM vs Boltzmann [%]": _points(r["beyond"], r["beyond_err"]),
            "largest cause of DEM vs theory": _largest_part(r),
            "largest measured share of DEM vs Boltzmann": _largest_share(r),
            "DEM vs Boltzmann in its box + predicted shares [%]": _points(r["unexplained"], r["unexplained_err"]),
        }
        for _, r in summary.iterrows()
    ]
    return table(pd.DataFrame(rows))


def _off_enskog(relative):
    """A contact value over Enskog's - 1 in words: "1.3 % below", "6.2 % above"."""
    return f"{abs(100 * relative):.1f} % {'below' if relative < 0 else 'above'}"


def beyond_section(beyond, limits, timestep=None):
    """Sentences per case, the shares table of beyond.csv, the hard-sphere dilute limits of
    beyond_limits.csv (analysis.beyond.beyond_limits) and the extrapolation to dt -> 0 of
    beyond_timestep.csv (analysis.beyond.timestep_series)."""
    sentences = []
    for _, r in beyond.groupby("case", sort=False).tail(1).iterrows():
        largest = max(SHARES, key=lambda s: abs(r[s]))
        z = r["remainder"] / r["remainder_err"] if r["remainder_err"] > 0 else float("nan")
        sentences.append(
            {
                "case": r["case"],
                "t": _cell(r["t_over_tauc0"], 3),
                "beyond": _points(r["beyond"], r["beyond_err"]),
                "largest_name": SHARES[largest],
                "largest": _points(r[largest], r[err(largest)]),
                "rate_size": f"{abs(100 * (r['rate_ratio'] - 1)):.2f}",
                "rarer": bool(r["rate_ratio"] < 1),
                "remainder": _points(r["remainder"], r["remainder_err"]),
                "remainder_z": f"{z:+.1f}",
                "rate_measured": _points(r["collision_rate"], r[err("collision_rate")]),
                "rate_predicted": (
                    _points(r["collision_rate_predicted"], r["collision_rate_predicted_err"])
                    if np.isfinite(r.get("collision_rate_predicted", np.nan))
                    else None
                ),
                "contact_in": _off_enskog(r.get("contact_value_in", np.nan)),
                "contact_out": _off_enskog(r.get("contact_value_out", np.nan)),
                "contact_measured": _points(r["contact_loss"], r[err("contact_loss")]),
                "contact_predicted": _optional_points(r.get("contact_loss_predicted", np.nan)),
                **{
                    key: _points(r[column], r[err(column)])
                    for key, column in (
                        ("contact_two_body", "contact_loss_two_body"),
                        ("contact_three_body", "contact_loss_three_body"),
                    )
                },
                "uncounted_measured": _points(r["uncounted_loss"], r[err("uncounted_loss")], digits=3),
                "uncounted_predicted": (
                    _points(r["uncounted_loss_predicted"], r["uncounted_loss_predicted_err"], digits=3)
                    if np.isfinite(r.get("uncounted_loss_predicted", np.nan))
                    else None
                ),
                "stored_measured": _points(r["stored_energy"], r[err("stored_energy")], digits=3),
                "stored_predicted": _optional_points(r.get("stored_energy_predicted", np.nan), digits=3),
                "failing": failing_predictions(r),
                "finite_measured": _points(r["finite_n"], r[err("finite_n")]),
                "finite_predicted": _optional_points(r.get("finite_n_predicted", np.nan)),
            }
        )
    rows = [
        {
            "cases": r["cases"],
            "quantity": r["quantity"].replace("_", " "),
            "hard-sphere dilute limit [%]": _points(r["limit"], r["limit_err"]),
            "slope in phi [% per 0.01]": _slope(r, "packing_fraction", 0.01),
            "slope in softness [% per 0.01]": _slope(r, "softness", 0.01),
        }
        for _, r in limits.iterrows()
    ]
    columns = ["case", "t_over_tauc0", "beyond", "beyond_err"]
    columns += [c for s in SHARES for c in (s, err(s))] + ["sum_of_shares", "remainder", "remainder_err"]
    shown = beyond[columns].copy()
    shown[columns[2:]] = 100 * shown[columns[2:]]
    steps = None
    if timestep is not None and len(timestep):
        steps = [
            {
                "cases": r["cases"],
                "n_dt": r["steps_per_collision"],
                "quantity": r["quantity"].replace("_", " "),
                "at dt -> 0 [%]": _points(r["at_zero_step"], r["at_zero_step_err"]),
                "slope [% per 0.01 t_col]": f"{r['slope']:+.3g} ± {r['slope_err']:.2g}",
                "slope z": f"{r['slope'] / r['slope_err']:+.1f}",
                "predicted [%]": _optional_points(r.get("predicted", np.nan)) or "",
            }
            for _, r in timestep.iterrows()
        ]
        steps = table(pd.DataFrame(steps))
    return {
        "sentences": sentences,
        "variant": _variant_table(beyond),
        "fails_at": f"{FAILS_AT:g}",
        "limits": table(pd.DataFrame(rows)) if rows else None,
        "timestep": steps,
        "table": table(shown, 3),
    }


#: The issue's criterion for the theory variant: within 2 standard errors and this many points of T.
VARIANT_POINTS = 0.003


def _verdict(gap, error):
    """ "no" beyond 2 standard errors; "yes" within them and :data:`VARIANT_POINTS` when 2 standard errors are
    no wider than that; otherwise the data cannot tell 0.3 points from more."""
    if abs(gap) > 2 * error:
        return "no"
    return "yes" if 2 * error <= VARIANT_POINTS else "2 SE > 0.3 points"


def _variant_table(beyond):
    """The theory variant "Boltzmann in the box + predicted shares" (beyond.csv's ``unexplained``), per case and
    time: DEM against it in points and standard errors, and with the collision rate the DEM's contact value
    predicts (``unexplained_structure``); None when beyond.csv has no variant."""
    if "unexplained" not in beyond:
        return None

    def z(value, error):
        return f"{value / error:+.1f}" if error > 0 else "–"

    def structure(row):
        return np.isfinite(row.get("unexplained_structure", np.nan))

    rows = [
        {
            "case": r["case"],
            "t [τc(0)]": _cell(r["t_over_tauc0"], 3),
            "DEM vs Boltzmann in its box + predicted shares [%]": _points(r["unexplained"], r["unexplained_err"]),
            "z": z(r["unexplained"], r["unexplained_err"]),
            "within 2 SE and 0.3 points": _verdict(r["unexplained"], r["unexplained_err"]),
            "with the contact value's collision rate [%]": (
                _points(r["unexplained_structure"], r["unexplained_structure_err"]) if structure(r) else "–"
            ),
            "z, with it": z(r["unexplained_structure"], r["unexplained_structure_err"]) if structure(r) else "–",
        }
        for _, r in beyond.iterrows()
    ]
    return table(pd.DataFrame(rows))


def _value(value, error, digits=2):
    return f"{value:.{digits}f}" if not np.isfinite(error) else f"{value:.{digits}f} ± {error:.{digits}f}"


def fluctuations_section(tables, figures, beyond):
    """Per case, shell 1's transverse excess in the last window of fluctuations.csv (DEM, the box DSMC, linear
    hydrodynamics) and the flow share of beyond.csv split into the Boltzmann gas's and what lies beyond it."""
    last = beyond.groupby("case", sort=False).tail(1).set_index("case")
    cases = []
    for case, df in tables.items():
        r = df[(df["shell"] == 1) & (df["part"] == "transverse")].iloc[-1]
        entry = {
            "case": case,
            "window": f"{r['t_start']:.3g}–{r['t_end']:.3g}",
            "dem": _value(r["dem"], r["dem_err"]),
            "dsmc": _value(r["dsmc"], r["dsmc_err"]),
            "theory": f"{r['theory_table_I']:.2f}",
            "dem_over_theory": f"{r['dem'] / r['theory_table_I']:.2f}",
            "dsmc_over_theory": f"{r['dsmc'] / r['theory_table_I']:.2f}",
            "z": f"{r['dem_minus_dsmc_z']:+.1f}",
            "figure": embedded_figure(figures[case]),
        }
        if case in last.index and "flow_boltzmann" in last.columns:
            b = last.loc[case]
            entry |= {
                "t": _cell(b["t_over_tauc0"], 3),
                "flow": _points(b["flow"], b["flow_err"]),
                "flow_boltzmann": _points(b["flow_boltzmann"], b["flow_boltzmann_err"]),
                "flow_beyond": _points(b["flow_beyond"], b["flow_beyond_err"]),
                "beyond_box": _points(b["beyond_box"], b["beyond_box_err"]),
                "predicted": _points(b["beyond_predicted"], b["beyond_predicted_err"]),
                "predicted_z": f"{b['beyond_predicted'] / b['beyond_predicted_err']:+.1f}",
            }
        cases.append(entry)
    shown = pd.concat(tables.values(), ignore_index=True)
    return {"cases": cases, "table": table(shown.drop(columns=["dem_seeds", "dsmc_seeds"]), 3)}


def _slope(fit, axis, unit):
    if not np.isfinite(fit[axis]):
        return "–"
    return f"{100 * unit * fit[axis]:+.3g} ± {100 * unit * fit[err(axis)]:.2g}"


def _with_errors(quantity, sources):
    """The columns of ``quantity`` from each source, each followed by its error."""
    return [c for source in sources for c in (column(quantity, source), err(column(quantity, source)))]


def why_section(attribution, deltas):
    stems = ["total", *PARTS, "residual"]
    columns = ["case", "t_over_tauc0"]
    for q in ("T_over_T0", "a2"):
        columns += [column(q, source) for source in ("dem", "dsmc_exact", "paper")] + _with_errors(q, stems)
    shown = attribution[columns]
    split = attribution[attribution["T_over_T0_beyond_limit"].notna()]
    family = None
    if len(split):
        stems = ["beyond_boltzmann", *FAMILY_PARTS]
        family = table(
            split[["case", "t_over_tauc0"] + _with_errors("T_over_T0", stems) + _with_errors("a2", stems)], 3
        )
    return {
        "sentences": [
            (case, summary_sentence(rows.iloc[-1], deltas[case]))
            for case, rows in attribution.groupby("case", sort=False)
        ],
        "table": table(shown, 3),
        "family": family,
    }


def extrapolation_section(extrapolation, figures):
    if extrapolation is None or extrapolation.empty:
        return None
    sentences = []
    for family, rows in extrapolation.groupby("family", sort=False):
        T = rows[rows["quantity"] == "T_over_T0"]
        clean = T[T["homogeneous"]]
        last = (clean if len(clean) else T).iloc[-1]
        z = last["limit_minus_boltzmann"] / last["limit_minus_boltzmann_err"]
        caveat = "" if len(clean) == len(T) else (
            " Later times (homogeneous = False) include a member that had left the homogeneous state."
            if len(clean) else " Every time includes a member that had left the homogeneous state."
        )  # fmt: skip
        sentences.append(
            f"{family} at t = {last['t_over_tauc0']:g} tau_c(0): DEM base T/T0 = {last['base']:.4f} ± "
            f"{last['base_err']:.4f}, hard-sphere dilute limit {last['limit']:.4f} ± {last['limit_err']:.4f}, DSMC "
            f"{last['boltzmann']:.4f}: the limit differs from the Boltzmann solution by "
            f"{100 * last['limit_minus_boltzmann'] / last['boltzmann']:+.2f} % ({z:+.1f} standard errors)."
            + caveat
            + _timestep_sentence(T)
        )
    return {
        "sentences": sentences,
        "table": table(extrapolation),
        "figures": [embedded_figure(f) for f in figures.values()],
    }


def _timestep_sentence(T):
    """The family's member at another n_dt against the base, if it has one (extrapolation.timestep_effect)."""
    if "timestep_effect" not in T or T["timestep_effect"].isna().all():
        return ""
    effects = ", ".join(
        f"{100 * r['timestep_effect'] / r['base']:+.3f} ± {100 * r['timestep_effect_err'] / r['base']:.3f} % "
        f"at {r['t_over_tauc0']:g}"
        for _, r in T.iterrows()
    )
    return (
        f" The time step: the member at n_dt = {T['timestep_member_n_dt'].iloc[0]:g}, from the same states, "
        f"differs from the base in T/T0 by {effects} tau_c(0) (paired over the seeds; not in the fit)."
    )


def control_section(comparison, sweeps):
    if not sweeps:
        return None
    rows = [
        {
            "case": case,
            "epsilon requested": sweep["eps_requested"].iloc[0],
            "epsilon realised (mean)": realised_epsilon(sweep),
            "max |eps(g)/mean - 1|": sweep["spread"].abs().max(),
            "speeds": len(sweep),
        }
        for case, sweep in sweeps.items()
    ]
    shown = comparison[comparison["case"].isin(list(sweeps))]
    columns = ["case", "variant", "window", "T_max_rel_dev", "T_max_z", "a2_mean_dev", "a2_rms_z", "verdict"]
    return {"sweeps": table(pd.DataFrame(rows), 6), "comparison": table(shown[columns], 3)}


def contact_energy_section(contact_energy):
    share = contact_energy["contact energy / kinetic [%]"]
    top = contact_energy.loc[share.idxmax()]
    return {
        "low": f"{share.min():.3g}",
        "high": f"{share.max():.3g}",
        "case": top["case"],
        "t": _cell(top["t [tau_c(0)]"], 3),
        "table": table(contact_energy, 3),
    }


def _z_range(values):
    values = np.asarray(values, dtype=float)
    return f"{values.min():+.1f}" if values.min() == values.max() else f"{values.min():+.1f} to {values.max():+.1f}"


def cooling_sentences(zeta):
    """Per case of zeta.csv: the DEM's counted zeta eta0/(nT) in its first and last window, how far Table I
    lies from it (viscoelastic cases), and the z-scores of the first Sonine approximation at the measured a2
    and of the homogeneous DSMC over every window."""
    sentences = []
    for case, rows in zeta.groupby("case", sort=False):
        first, last = rows.iloc[0], rows.iloc[-1]

        def at(row):
            where = f"t = {row['t_start']:.3g}–{row['t_end']:.3g} τc(0)"
            where += f", δ′ = {row['delta_prime']:.3f}" if row["delta_prime"] > 0 else ""
            return f"{row['counted']:.4f} ± {row['counted_err']:.4f} ({where})"

        text = f"{case} ({first['dimension']}D, {first['seeds']} seeds): counted {at(first)}"
        if len(rows) > 1:
            text += f" … {at(last)}"
        if rows["table_I"].notna().all():
            off = rows["table_I"] / rows["counted"] - 1
            text += (
                f"; Table I {100 * off.iloc[0]:+.1f} % … {100 * off.iloc[-1]:+.1f} % of it "
                f"(z {_z_range(rows['table_I_z'])})"
            )
        text += (
            f"; first Sonine at the measured a2 z {_z_range(rows['first_sonine_z'])}; "
            f"the homogeneous DSMC z {_z_range(rows['dsmc_z'])}"
        )
        sentences.append(text)
    return sentences


def cooling_section(zeta):
    """The cooling coefficient section: :func:`cooling_sentences` and the table zeta.csv."""
    return {"sentences": cooling_sentences(zeta), "table": table(zeta, 4)}


def _at_measured_a2(row):
    """For a cooling row: the first-Sonine value at the gas's measured a2, which says how much of the gap the
    a2 transient makes."""
    if row["coefficient"] != "zeta":
        return ""
    at = row["first_sonine_measured_a2"]
    return (
        f"; at the measured a2 = {row['a2']:+.4f} first Sonine gives {at:.4f} "
        f"({(at - row['measured']) / row['measured_err']:+.1f} σ)"
    )


def transport_section(coefficients, figure):
    """The transport section: one sentence per k -> 0 value (coefficients.csv's rows with k_lambda 0), the
    figure, and the tables; None without a transport study."""
    if coefficients is None:
        return None
    limits = coefficients[coefficients["k_lambda"] == 0]
    dem = coefficients[coefficients["method"] == "LIGGGHTS"]
    sentences = []
    for _, row in limits.iterrows():
        measured = f"{row['measured']:.4f} ± {row['measured_err']:.4f}"
        gas = f"{row['method']}, {row['gas']} ({row['dimension']}D)"
        if row["delta"] == 0:
            sentences.append(
                f"{gas}, {row['coefficient']}: {measured} (exact Boltzmann {row['exact_elastic']:.4f}, "
                f"first Sonine 1; {(row['measured'] - row['exact_elastic']) / row['measured_err']:+.1f} σ from exact)"
            )
        else:
            sentences.append(
                f"{gas}, {row['coefficient']} at δ′ = {row['delta_prime']:.4f} "
                f"(t = {row['t_start']:g}–{row['t_end']:g} τc(0)): {measured}; Table I "
                f"{row['table_I']:.4f} ({row['z']:+.1f} σ); first Sonine without the δ′ expansion "
                f"{row['first_sonine']:.4f} ({row['first_sonine_z']:+.1f} σ), so Table I's δ′ truncation is "
                f"{row['delta_truncation']:+.4f}{_at_measured_a2(row)}"
            )
    columns = ["method", "gas", "coefficient", "t_start", "t_end", "delta_prime", "measured", "measured_err"]
    columns += ["table_I", "z", "first_sonine", "first_sonine_z", "delta_truncation"]
    return {
        "figure": embedded_figure(figure),
        "sentences": sentences,
        "dem": [_dem_sentence(row, dem) for _, row in dem.iterrows() if row["amplitude"] == dem["amplitude"].max()],
        "limits": table(limits[[*columns, "chi2_per_dof"]], 4),
        "table": table(coefficients, 4),
    }


def _against(row, name):
    """'theory G (z), along the measured T G (z), fitted with f nu' at the last sample, for coefficient set
    ``name``."""
    own, along = row[f"final_growth_{name}"], row[f"final_growth_{name}_along"]
    factor, factor_err = row[f"viscosity_factor_{name}"], row[f"viscosity_factor_{name}_err"]
    return (
        f"{own:.3f} ({row[f'final_z_{name}']:+.1f} σ), with its viscosity along the measured T {along:.3f} "
        f"({row[f'final_z_{name}_along']:+.1f} σ; the DEM's growth fits {factor:.3f} ± {factor_err:.3f} times "
        "that viscosity)"
    )


def _instability_sentence(row):
    measured = f"G = {row['final_growth']:.3f} ± {row['final_growth_err']:.3f}"
    head = f"{row['box']} ({row['seeds']} seeds, N = {row['particles']}, U = {row['amplitude']:g} v_T(0)"
    if row["law"] == "constant":
        return (
            f"{head}, constant ε = {row['epsilon']:g}, L = {row['size_first_sonine']:.3f} L_c): L_c does not move, "
            f"and the mode grew to {measured} at t = {row['t_max']:.0f} τc(0); first Sonine with Haff's cooling "
            f"{_against(row, 'first_sonine')}. {_flow_clause(row)}"
        )
    fell = row["peak_growth"] - row["final_growth"]
    fell_err = math.hypot(row["peak_growth_err"], row["final_growth_err"])
    text = (
        f"{head}, δ = {row['delta']:g}, L = {row['size_table_I']:.3f} L_c(0) by Table I, "
        f"{row['size_first_sonine']:.3f} by the first-Sonine coefficients): the mode peaked at "
        f"t = {row['peak_t']:.0f} τc(0) (16–84 % of the seeds' resamples: {row['peak_t_low']:.0f}–"
        f"{row['peak_t_high']:.0f}; T/T0 = {row['peak_T']:.3g}) at G = {row['peak_growth']:.3f} ± "
        f"{row['peak_growth_err']:.3f} and fell by {fell:.3f} ± {fell_err:.3f} to {measured} at "
        f"t = {row['t_max']:.0f}; Table I puts the restabilisation at t* = {row['t_star_table_I']:.0f} τc(0) "
        f"(T*/T0 = {row['T_star_table_I']:.3g}), the first-Sonine coefficients at {row['t_star_first_sonine']:.0f} "
        f"(T*/T0 = {row['T_star_first_sonine']:.3g}). At t = {row['t_max']:.0f}: Table I "
        f"{_against(row, 'table_I')}; first Sonine {_against(row, 'first_sonine')}. Unseeded, the box's longest "
        f"mode would hold its largest energy beyond equipartition only at t = {row['unseeded_peak_t_table_I']:.0f} "
        f"(fluctuating hydrodynamics, Table I): the noise feeds it on after t*"
    )
    if isinstance(row.get("paired_with"), str):
        text += (
            f". Against {row['paired_with']} (the same seeds at the larger U), G at t_max differs by "
            f"{row['paired_difference']:+.3f} ± {row['paired_difference_err']:.3f} (paired jackknife)"
        )
    return f"{text}. {_flow_clause(row)}"


def _flow_clause(row):
    """The coarse-grained flow at the peak and at the end (instability.flow_field), the rest against what
    fluctuating hydrodynamics predicts for it."""
    at = lambda when: (  # noqa: E731
        f"at t = {row[f'flow_t_{when}']:.0f} τc(0) the seeded mode {row[f'flow_mode_{when}']:.3f} ± "
        f"{row[f'flow_mode_{when}_err']:.3f} and the rest {row[f'flow_rest_{when}']:.3f} ± "
        f"{row[f'flow_rest_{when}_err']:.3f} v_T(t) (predicted {row[f'flow_rest_predicted_{when}_low']:.3f}–"
        f"{row[f'flow_rest_predicted_{when}_high']:.3f})"
    )
    return (
        f"The coarse-grained flow: {at('peak')}; {at('end')}; the predictions are a pencil's thermal noise "
        f"({row['flow_noise_low']:.3f}–{row['flow_noise_high']:.3f}) with the box's modes beyond equipartition "
        "(fluctuating hydrodynamics, Table I along the measured T)"
    )


def instability_sentences(summary):
    """One sentence per instability box (results/instability/summary.csv)."""
    return [_instability_sentence(row) for _, row in summary.iterrows()]


def instability_section(summary, figure, flow_figure):
    """The instability section: one sentence per box (results/instability/summary.csv), the growth and flow
    figures and the table; None without an instability study."""
    if summary is None:
        return None
    return {
        "sentences": instability_sentences(summary),
        "figure": embedded_figure(figure),
        "flow_figure": embedded_figure(flow_figure),
        "table": table(summary, 4),
    }


def engine_sentences(summary, collisions):
    """The engine cross-check in sentences: the binary collisions' largest difference, then per case whether the
    paired differences of every quantity stay within Student's 95 % point in every window, which do not and by
    how much, and what each engine cost."""
    worst = collisions.loc[collisions["spread"].idxmax()]
    contacts = ", ".join(collisions["contact"].unique())
    sentences = [
        f"The same binary collisions ({len(collisions)}: head-on and oblique, {contacts}) give the same restitution "
        f"in both engines to {worst['spread']:.1e} (largest at g = {worst['g']:.3g} m/s, {worst['contact']})."
    ]
    for case, rows in summary.groupby("case", sort=False):
        first = rows.iloc[0]
        off = rows[rows["beyond"]]
        t_row = rows[(rows["quantity"] == "T_over_T0") & (rows["window"] == "late")]
        text = f"{case} ({first['seeds']:.0f} seeds, paired): "
        if len(t_row):
            r = t_row.iloc[0]
            text += f"T(LAMMPS)/T(LIGGGHTS) − 1 = {100 * r['diff']:+.2f} ± {100 * r['err']:.2f} % in the late window; "
        if off.empty:
            text += (
                f"every quantity ({rows['quantity'].nunique()}) agrees within |t| < {first['critical_t']:.2f} in every "
                f"window; "
            )
        else:
            listed = ", ".join(
                f"{r['quantity']} ({r['window']}: {r['diff']:+.3g} ± {r['err']:.2g}, t = {r['t']:+.1f})"
                for _, r in off.iterrows()
            )
            text += f"beyond |t| = {first['critical_t']:.2f}: {listed}; "
        text += (
            f"LAMMPS ran {first['particle_steps_per_s_ratio']:.2f} ± {first['particle_steps_per_s_ratio_err']:.2f} × "
            f"LIGGGHTS's particle-steps per second, and its jobs took {first['job_s_ratio']:.2f} ± "
            f"{first['job_s_ratio_err']:.2f} × as long; a job's time beyond the engine's loop was "
            f"{100 * first['lammps_overhead']:.0f} % of it in LAMMPS and {100 * first['liggghts_overhead']:.0f} % in "
            f"LIGGGHTS (reading the contact dump: {first['lammps_contact_dump_s']:.1f} s and "
            f"{first['liggghts_contact_dump_s']:.1f} s a run)."
        )
        sentences.append(text)
    return sentences


def engines_section(summary, collisions):
    """The cross-check of the engines (results/engines/): sentences and the table; None without a cross-check."""
    if summary is None:
        return None
    return {
        "sentences": engine_sentences(summary, collisions),
        "table": table(summary, 4),
        "collisions": table(collisions, 10),
    }


def _dem_sentence(row, dem):
    """One LIGGGHTS row at the main amplitude: against the DSMC at its k lambda, Table I, and its U/2 run."""
    half = dem[
        (dem["gas"] == row["gas"]) & (dem["k_lambda"] == row["k_lambda"]) & (dem["amplitude"] < row["amplitude"])
    ]
    half = half[half["t_start"] == row["t_start"]]
    text = (
        f"{row['gas']} at φ = {row['packing_fraction']:g}, kλ = {row['k_lambda']:g}, δ′ = {row['delta_prime']:.4f} "
        f"(t = {row['t_start']:g}–{row['t_end']:g} τc(0), {row['seeds']:.0f} seeds): η/(E η0) = "
        f"{row['measured']:.4f} ± {row['measured_err']:.4f} with Enskog's E = {row['enskog_factor']:.4f} "
        f"(restitution {row['restitution']:.4f}); "
    )
    if np.isfinite(row["dsmc_same_k"]):
        text += (
            f"the DSMC at the same kλ {row['dsmc_same_k']:.4f} ± {row['dsmc_same_k_err']:.4f}, so beyond "
            f"Boltzmann–Enskog {row['dem_minus_dsmc']:+.4f} ({row['dem_minus_dsmc_z']:+.1f} σ); "
        )
    text += f"Table I (k → 0) {row['table_I']:.4f}"
    for _, other in half.iterrows():
        text += f"; at U/2: {other['measured']:.4f} ± {other['measured_err']:.4f}"
    return text


def provenance_section(runs, adaptive):
    totals = runs[["engine_s", "job_s"]].sum()
    fixed = runs["steps_fixed_dt"].sum()
    return {
        "runs": len(runs),
        "engine_s": f"{totals['engine_s']:.1f}",
        "job_s": f"{totals['job_s']:.1f}",
        "overhead_s": f"{totals['job_s'] - totals['engine_s']:.1f}",
        "overhead_pct": f"{100 * (totals['job_s'] / totals['engine_s'] - 1):.0f}",
        "adaptive": adaptive,
        "steps": f"{runs['steps'].sum():.4g}",
        "fixed": f"{fixed:.4g}",
        "saved_pct": f"{100 * (1 - runs['steps'].sum() / fixed):.1f}",
        "table": table(runs),
    }


def verdict_section(comparison_windows, comparison):
    """The comparison's windows, z limits and table (comparison.csv)."""
    return {
        "early": comparison_windows["early_window"],
        "late": comparison_windows["late_window_start"],
        "t_z": f"{T_Z_LIMIT:g}",
        "a2_z": f"{A2_Z_LIMIT:g}",
        "limit_window": LIMIT_WINDOW,
        "table": table(comparison, 3),
    }


def cases_section(cases):
    """The cases table (:func:`case_table`) with the homogeneity guard's thresholds."""
    return {
        "shear3": f"{limits(3)[0]:.2f}",
        "density3": f"{limits(3)[1]:.2f}",
        "shear2": f"{limits(2)[0]:.2f}",
        "density2": f"{limits(2)[1]:.2f}",
        "false_alarm": f"{FALSE_ALARM:g}",
        "table": table(cases),
    }


def contact_section(restitution, restitution_png, timestep, tolerance=RESTITUTION_TOLERANCE):
    """The binary collisions against the exact epsilon(g): restitution.csv, its figure, timestep.csv."""
    max_err = float(restitution["rel_err"].abs().max())
    two_d = timestep[timestep["dimension"] == 2]
    return {
        "max_err": f"{max_err:.2e}",
        "within": "within" if max_err <= tolerance else "ABOVE",
        "tolerance": f"{tolerance:g}",
        "two_d": f"{float(two_d['max_abs_rel_err'].max()):.2e}" if len(two_d) else None,
        "figure": embedded_figure(restitution_png),
        "restitution": table(restitution, 6),
        "timestep": table(timestep),
    }


def coefficients_section():
    """Table I and the coefficients against the paper's decimals, and the errata."""
    return {"three": table(theory_table(3)), "two": table(theory_table(2)), "errata": table(errata_table())}


def case_figures_section(case_figures):
    """``case_figures``: {case: [(png path, caption), ...]}."""
    return [
        {"name": case, "figures": [embedded_figure(path, caption) for path, caption in figures]}
        for case, figures in case_figures.items()
    ]


def config_section(config):
    """The configuration as the study ran it (defaults filled in, families expanded), as YAML."""
    return yaml.safe_dump(config, sort_keys=False)


#: The page's sections in order, for its table of contents: (anchor, title, the section it shows when that
#: section is optional, that is None when the study did not make it).
_TOC = (
    ("answer", "The answer", None),
    ("figures", "Each case", None),
    ("why", "Why theory and simulation differ", None),
    ("beyond", "Beyond Boltzmann", None),
    ("control", "Control", "control"),
    ("limit", "Hard-sphere limit", "extrapolation"),
    ("claims", "The paper's claims", None),
    ("contacts", "Energy in contacts", None),
    ("cooling", "The cooling coefficient", None),
    ("transport", "Transport coefficients", "transport"),
    ("instability", "Hydrodynamic instability", "instability"),
    ("details", "Details", None),
)


def render(sections):
    """HTML text of the report (workflow/templates/report.html.j2) from its sections: {template variable:
    the value its builder in this module made} (workflow/scripts/render_report.py lists them).  A section
    that is optional and None is left out of the page and of its table of contents."""
    toc = [(anchor, title) for anchor, title, optional in _TOC if optional is None or sections.get(optional)]
    context = {"toc": toc, "generated": f"{datetime.now(UTC):%Y-%m-%d %H:%M UTC}", **sections}
    environment = Environment(loader=FileSystemLoader(TEMPLATES), autoescape=True, undefined=StrictUndefined)
    return environment.get_template("report.html.j2").render(context)
