"""Write docs/results.md from the results of named configurations: a build product, never edited by hand.

    python3 tools/results_document.py results:config/config.yaml /path/to/results:config/beyond.yaml

Each argument is a results folder (the ``results/`` of a finished ``snakemake --configfile CONFIG``) and
the configuration it was made with.  For each, the document gives the commit and the date, the
measured time of the Snakemake run that made it, the report's summary table, the attribution and the
split of part (iv) at every time, and the phi -> 0 limits where the configuration has them.  Every
number is read from the CSVs; the figure of the default study is copied beside it (docs/summary.png), and
a transport study's figure (docs/<its configuration's name>.png).
"""

import argparse
import json
import re
import shutil
import subprocess
import sys
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "workflow")]

from hcs_pipeline.analysis.beyond import CONTACT_SPLIT, SHARES  # noqa: E402
from hcs_pipeline.analysis.engine_check import PHASES, job_costs  # noqa: E402
from hcs_pipeline.analysis.summary import FAILS_AT  # noqa: E402
from hcs_pipeline.config.validation import validate_config  # noqa: E402
from hcs_pipeline.report.builder import (  # noqa: E402
    beyond_section,
    cooling_sentences,
    engine_sentences,
    instability_sentences,
    summary_table,
    table,
)
from hcs_pipeline.rundata.columns import column  # noqa: E402

#: The study whose report's summary figure the document carries (docs/summary.png), whatever order it is given in.
DEFAULT_CONFIG = "config/config.yaml"
_ELAPSED = re.compile(r"Elapsed time: (\d+):(\d\d):(\d\d)")
_DONE = re.compile(r"(\d+) of (\d+) steps \(100%\) done")


def _markdown(t):
    """A report table (hcs_pipeline.report.table) as a Markdown table."""
    head = "| " + " | ".join(t["columns"]) + " |"
    rule = "|" + "|".join("---" for _ in t["columns"]) + "|"
    return "\n".join([head, rule, *("| " + " | ".join(row) + " |" for row in t["rows"])])


def _elapsed(workdir):
    """The wall time of every Snakemake run in ``workdir`` that finished all its jobs, oldest first, from
    their logs: a study and the reruns of its analysis after code changes."""
    runs = []
    for log in sorted((workdir / ".snakemake" / "log").glob("*.snakemake.log")):
        text = log.read_text(errors="replace")
        found, done = _ELAPSED.findall(text), _DONE.findall(text)
        if found and done:
            h, m, s = map(int, found[-1])
            time = f"{h} h {m:02d} min {s:02d} s" if h else f"{m} min {s:02d} s"
            runs.append(f"{time} for {done[-1][1]} jobs (`{log.name}`)")
    return "; then ".join(runs) if runs else "not recorded (no complete Snakemake log)"


def _commit(workdir):
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=workdir, capture_output=True, text=True)
        return out.stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def _command(results, config_path):
    """The command that made ``results``: a study of its own target alone (transport, instability) when it has
    no cooling cases' results."""
    if not (results / "hcs").exists():
        for target in ("instability", "transport"):
            if (results / target).exists():
                return f"snakemake {target} --configfile {config_path}"
    return f"snakemake --configfile {config_path}"


def study_section(results, config_path, runs_commit=None):
    """The Markdown of one study: its homogeneous cooling cases, and its transport study if it ran one.
    ``runs_commit``: the commit whose checkout made its LIGGGHTS runs, when they were carried over (the same
    input decks, ``snakemake --rerun-triggers mtime``) into the checkout that analysed them."""
    checked = {
        **yaml.safe_load((ROOT / "config" / "config.yaml").read_text()),
        **yaml.safe_load(Path(config_path).read_text()),
    }
    validate_config(checked)  # the defaults filled in, as the pipeline saw it
    made = f"at commit `{_commit(results.parent)}`"
    if runs_commit:
        made = (
            f"with its runs made at commit `{runs_commit}` and carried over, with the same input decks and "
            f"simulation code, to the analysis at commit `{_commit(results.parent)}`"
        )
    lines = [
        f"## `{config_path}`",
        "",
        f"The study `{_command(results, config_path)}` {made}; the Snakemake runs that made its results took "
        f"**{_elapsed(results.parent)}** on a 2-core machine (with other work beside them).",
        "",
    ]
    if (results / "hcs" / "attribution.csv").exists():
        lines += _cooling_lines(results / "hcs", checked)
    if (results / "transport" / "coefficients.csv").exists():
        lines += _transport_lines(pd.read_csv(results / "transport" / "coefficients.csv"), _figure_name(config_path))
    if (results / "instability" / "summary.csv").exists():
        lines += _instability_lines(pd.read_csv(results / "instability" / "summary.csv"))
    if (results / "engines" / "summary.csv").exists():
        lines += _engine_lines(
            pd.read_csv(results / "engines" / "summary.csv"), pd.read_csv(results / "engines" / "collisions.csv")
        )
    return "\n".join(lines)


def _engine_lines(summary, collisions):
    per_case = summary.groupby("case", sort=False).first().reset_index()
    cost = ["case", "lammps_particle_steps_per_s", "liggghts_particle_steps_per_s", "particle_steps_per_s_ratio"]
    cost += ["particle_steps_per_s_ratio_err", "lammps_job_s", "liggghts_job_s", "job_s_ratio", "job_s_ratio_err"]
    cost += [
        f"{engine}_{part}" for engine in ("lammps", "liggghts") for part in ("overhead", *(f"{p}_s" for p in PHASES))
    ]
    shown = ["case", "quantity", "window", "diff", "err", "t", "critical_t", "beyond", "fraction_of_times_beyond"]
    return [
        "### Two engines: LAMMPS against LIGGGHTS, paired by seed",
        "",
        *[f"- {sentence}" for sentence in engine_sentences(summary, collisions)],
        "",
        "Each engine's cost (the engine's particle-steps per second and the job's wall time, paired ratios "
        "LAMMPS / LIGGGHTS; the jobs ran two at a time on 2 cores, beside other work), and where a job's time "
        "went: its overhead beyond the engine's loop (job / loop - 1) and the seconds of each phase of the rule "
        "(the engine's process, reading its contact dump, the snapshots' pairs, checkpointing, rebuilding the "
        "collisions):",
        "",
        _markdown(table(per_case[cost], 4)),
        "",
        "Every quantity and window (LAMMPS - LIGGGHTS; T relative, the shares in points of T):",
        "",
        _markdown(table(summary[shown], 3)),
        "",
    ]


def _instability_lines(summary):
    shown = ["box", "law", "particles", "amplitude", "seeds", "size_table_I", "size_first_sonine", "t_max"]
    shown += ["peak_t", "peak_t_low", "peak_t_high", "peak_growth", "peak_growth_err", "final_growth"]
    shown += ["final_growth_err", "t_star_table_I", "t_star_first_sonine", "final_z_table_I", "final_z_table_I_along"]
    shown += ["final_z_first_sonine", "final_z_first_sonine_along", "viscosity_factor_table_I"]
    shown += ["viscosity_factor_table_I_err", "viscosity_factor_first_sonine", "viscosity_factor_first_sonine_err"]
    shown += ["unseeded_peak_t_table_I", "flow_t_peak", "flow_mode_peak", "flow_mode_peak_err", "flow_rest_peak"]
    shown += ["flow_rest_peak_err", "flow_t_end", "flow_mode_end", "flow_mode_end_err", "flow_rest_end"]
    shown += ["flow_rest_end_err", "flow_noise_low", "flow_noise_high", "flow_rest_predicted_peak_low"]
    shown += ["flow_rest_predicted_peak_high", "flow_rest_predicted_end_low", "flow_rest_predicted_end_high"]
    return [
        "### Hydrodynamic instability: the seeded shear mode of boxes above the critical size",
        "",
        "![G against scaled time, the DEM's band and each theory, t* marked](instability.png)",
        "",
        *[f"- {sentence}" for sentence in instability_sentences(summary)],
        "",
        "![Each box's coarse-grained flow at the mode's peak and at the end (first seed)](instability_flow.png)",
        "",
        _markdown(table(summary[[c for c in shown if c in summary]], 4)),
        "",
    ]


def _figure_name(config_path):
    """The file name, beside the document, of a transport study's figure: one per configuration."""
    return f"{Path(config_path).stem}.png"


def _transport_lines(coefficients, figure):
    limits = coefficients[coefficients["k_lambda"] == 0]
    cooling, limits = limits[limits["coefficient"] == "zeta"], limits[limits["coefficient"] != "zeta"]
    columns = ["method", "gas", "dimension", "coefficient", "t_start", "t_end", "delta_prime", "measured"]
    columns += ["measured_err", "seeds", "table_I", "z", "first_sonine", "first_sonine_z", "delta_truncation"]
    columns += ["exact_elastic", "chi2_per_dof", "limit_power"]
    dsmc = coefficients[coefficients["method"] == "DSMC"]
    per_k = dsmc[(dsmc["k_lambda"] > 0) & (dsmc["t_start"] == dsmc["t_start"].min())]
    lines = [
        "### Transport coefficients: the space-resolved DSMC against Table I",
        "",
        f"![the k -> 0 values against delta', with Table I and the elastic limits]({figure})",
        "",
    ]
    if len(limits):
        lines += [
            "eta / eta0 from the shear wave; the heat mode's (kappa - mu n/T) / kappa0; kappa / kappa0 and "
            "mu / (kappa0 T/n) from the density mode; at k lambda -> 0 (a line in "
            "(k lambda)^2, in k lambda for the density mode: limit_power), per window of the cooling; each against "
            "its dimension's column of Table I; z = (Table I - measured) / its standard error; first_sonine: "
            "Table I's first-Sonine equations solved for the exact law without the delta' expansion "
            "(theory.transport_quadrature), first_sonine_z = (first_sonine - measured) / its standard error, "
            "delta_truncation = Table I - first_sonine; exact_elastic: the exact Boltzmann value of elastic hard "
            "spheres or disks (the Sonine expansion converged, theory.chapman_enskog; mu = 0).",
            "",
            _markdown(table(limits[[c for c in columns if c in limits]], 4)),
            "",
        ]
    if len(cooling):
        gap = cooling["first_sonine_measured_a2"] - cooling["measured"]
        shown = cooling.assign(at_a2_z=gap / cooling["measured_err"])
        lines += [
            "Table I's fourth row, zeta eta0 / (n T), from the homogeneous DSMC (theory.dsmc: exact law, no Sonine "
            "truncation), exact per window from the window's end temperatures; z = (Table I - measured) / its "
            "standard error; first_sonine: without the delta' expansion at the adiabatic a2 "
            "(theory.transport_quadrature), first_sonine_z likewise; first_sonine_measured_a2: the same at the "
            "window's measured mean a2, at_a2_z likewise (what is left beyond the first Sonine approximation).",
            "",
            _markdown(table(shown[[*columns[:14], "a2", "first_sonine_measured_a2", "at_a2_z"]], 5)),
            "",
        ]
    if len(per_k):
        lines += [
            "Each k lambda and amplitude (first window; the shear mode also at half the amplitude, the linearity "
            "check):",
            "",
            _markdown(table(per_k[["gas", "coefficient", "amplitude", "k_lambda", "measured", "measured_err"]], 4)),
            "",
        ]
    dem = coefficients[(coefficients["method"] == "LIGGGHTS") & (coefficients["k_lambda"] > 0)]
    if len(dem):
        shown = ["gas", "packing_fraction", "restitution", "enskog_factor", "amplitude", "k_lambda", "t_start", "t_end"]
        shown += ["delta_prime"]
        shown += ["measured", "measured_err", "seeds", "dsmc_same_k", "dsmc_same_k_err", "dem_minus_dsmc"]
        shown += ["dem_minus_dsmc_z", "table_I", "z"]
        lines += [
            "### The shear wave in LIGGGHTS",
            "",
            "measured = eta / (E eta0) from the wave's decay (jackknife errors over the seeds), E Enskog's factor at "
            "the box's packing fraction and the law's cooling-equivalent restitution (at the window's mean T); "
            "dsmc_same_k: the DSMC at the same gas, k lambda "
            "and delta'; dem_minus_dsmc: what lies beyond Boltzmann-Enskog, dem_minus_dsmc_z in the two errors "
            "combined; table_I at k -> 0.",
            "",
            _markdown(table(dem[shown], 4)),
            "",
        ]
    return lines


def _cooling_lines(hcs, checked):
    cases = checked["cases"]
    attribution, beyond = pd.read_csv(hcs / "attribution.csv"), pd.read_csv(hcs / "beyond.csv")
    lines = [
        "### The answer",
        "",
        "Per case at its last time, in % of the theory's T (the paper's ODE, or Haff's law for a control); "
        "DEM errors are standard errors over the seeds.",
        "",
        _markdown(summary_table(pd.read_csv(hcs / "summary.csv"))),
        "",
    ]
    if len(attribution):
        columns = ["case", "t_over_tauc0", "T_over_T0_total", "T_over_T0_total_err"]
        columns += [column("T_over_T0", p) for p in ("eps_series", "delta_expansion", "sonine_truncation")]
        columns += ["T_over_T0_beyond_boltzmann", "T_over_T0_beyond_boltzmann_err", "T_over_T0_residual"]
        shown = attribution[columns].copy()
        shown[columns[2:]] = (100 * shown[columns[2:]]).round(2)
        lines += [
            "### DEM - paper, by cause [points of the paper's T]",
            "",
            _markdown(table(shown.rename(columns=lambda c: c.replace("T_over_T0_", "")))),
            "",
        ]
    timestep = hcs / "beyond_timestep.csv"
    context = beyond_section(
        beyond, pd.read_csv(hcs / "beyond_limits.csv"), pd.read_csv(timestep) if timestep.exists() else None
    )
    lines += [
        "### (iv) DEM - Boltzmann, by measured share [% of the Boltzmann T]",
        "",
        "Shares: " + "; ".join(f"`{k}`: {v}" for k, v in SHARES.items()) + ". The remainder is (iv) minus them.",
        "",
        _markdown(context["table"]),
        "",
    ]
    failing = pd.read_csv(hcs / "summary.csv", keep_default_na=False)
    if "failing_predictions" in failing:
        lines += [
            f"### Predictions that fail (last time; more than {FAILS_AT:g} standard errors, measured - predicted in "
            "% of T)",
            "",
            _markdown(table(failing[["case", "t_over_tauc0", "failing_predictions"]], 3)),
            "",
        ]
    if context["variant"]:
        lines += [
            '### The theory variant "Boltzmann in the box + predicted shares" [% of its T]',
            "",
            "DEM against the box DSMC's Boltzmann gas of the DEM's N (its flow share) times the contact-loss, "
            "stored-energy and uncounted-loss shares isolated collisions predict (analysis.beyond.VARIANT_SHARES; a "
            "missing prediction counts as 0), per time: no number from the DEM runs but the T(t) along which each "
            "share is integrated. Beside it, the same with the collision-rate share the DEM's own contact value "
            "predicts. The criterion of the issue: within 2 standard errors and 0.3 points at every time; where 2 "
            "standard errors are wider than 0.3 points, the data cannot tell, and the table says so.",
            "",
            _markdown(context["variant"]),
            "",
        ]
    lines += _predicted_share_lines(
        beyond,
        "collision_rate",
        "The collision-rate share predicted from the gas's structure",
        "collision_rate_predicted: the approaching pairs' contact value g_in(sigma+) (counted in each sample's "
        "snapshot within 1.2 sigma, extrapolated to contact; rundata.pair_distances) over Enskog's g2 "
        "(Carnahan-Starling, Henderson in 2D), the rate's defect had those pairs molecular chaos's velocities, "
        "propagated through the cooling (analysis.molecular_chaos.predicted_collision_rate); no number from the "
        "counted collisions. What the measured share has beyond it is the velocity correlation of the pairs about "
        "to collide. contact_value_in, contact_value_out: g_in and the receding pairs' g_out over g2, - 1, over the "
        "last interval (an inelastic pair leaves slower than it came, so receding pairs crowd the contact).",
        also=("contact_value_in", "contact_value_out"),
    )
    lines += _snapshot_lines(beyond)
    lines += _predicted_share_lines(
        beyond,
        "contact_loss",
        "The contact-loss share predicted",
        "contact_loss_predicted: isolated frictionless collisions of finite duration (the turning normal spares "
        "part of the damping; theory.collision.oblique_loss_ratio) averaged over molecular chaos at the measured "
        "T, propagated through the cooling; no number from the DEM's collisions. contact_loss_two_body: the share "
        "of the contacts that touched no third sphere (their loss over head-on collisions', as if every contact were "
        "one of them), which is what the prediction is of; contact_loss_three_body: what the contacts with a third "
        "sphere add (the two add up to contact_loss).",
        split=tuple(CONTACT_SPLIT),
    )
    lines += _predicted_share_lines(
        beyond,
        "uncounted_loss",
        "The uncounted-loss share predicted",
        "uncounted_loss_predicted: the engine's excess loss over the rebuilt one in isolated collisions (head-on and "
        "oblique pairs, frictionless, through the case's own in.hcs at its time step at three temperatures of its "
        "run; rule collide_isolated_pairs) averaged over molecular chaos's loss-weighted impacts at the measured T, "
        "propagated through the cooling (analysis.molecular_chaos.predicted_uncounted_loss); its error is the pairs' "
        "phase scatter. What the measured share has beyond it is what isolated collisions do not have: contacts "
        "with a third sphere, the gas's correlations.",
    )
    lines += _predicted_share_lines(
        beyond,
        "stored_energy",
        "The stored-energy share predicted",
        "stored_energy_predicted: the elastic energy of head-on viscoelastic contacts integrated over each contact "
        "(theory.collision.contact_energy_time) at molecular chaos's collision rate and impact speeds at the measured "
        "T, u = nu <int V dt> / (d T), made a share as the measured u is (analysis.molecular_chaos."
        "predicted_stored_energy); no number from the DEM's contacts.",
    )
    lines += _predicted_share_lines(
        beyond,
        "finite_n",
        "The finite-N share predicted",
        "finite_n_predicted: the N-particle gas's zero total momentum makes a pair's relative velocity "
        "sqrt(N/(N-1)) times the infinite gas's, propagated along the large-N DSMC "
        "(analysis.molecular_chaos.predicted_finite_n); finite_n is the DSMC of the DEM's N against the large-N one.",
    )
    if context["limits"]:
        heading = "### The hard-sphere, dilute limit of (iv) and its shares (last time; linear in phi and softness)"
        lines += [heading, "", _markdown(context["limits"]), ""]
    if context["timestep"]:
        heading = "### (iv) and its shares against the time step (last time; linear in 1 / n_dt, paired seeds)"
        lines += [heading, "", _markdown(context["timestep"]), ""]
    lines += _fluctuation_lines(hcs, cases, beyond)
    lines += _zeta_lines(hcs)
    lines += [
        "### Precision per core-hour",
        "",
        "Per case at its last time: the LIGGGHTS loop time of all its runs (run.json), the standard errors of "
        "(iv) and of the remainder, SE^2 x core-hours of (iv) (lower is better; it is the same for any N x seeds "
        "at one cost if the noise is statistical), and (SE of (iv) / SE of the remainder)^2, the factor by which "
        "the collision diagnostics, as a control variate, cut the runs a given error of what is left needs.",
        "",
        _markdown(table(_precision(hcs, cases, beyond))),
        "",
        "### Where a run's job spends its time beyond the engine's loop",
        "",
        "Per case, medians over its runs: the engine's loop (run.json), the rule run_hcs's job (Snakemake's "
        "benchmark), job / loop - 1, the engine's process beyond its loop (start, set-up, snapshots, restart), the "
        "job's phases (reading the contact dump, the snapshots' pairs, checkpointing, rebuilding and writing the "
        "collisions), and the rest of the job (the Python process, imports, checks, provenance). Runs made in "
        "parallel, two at a time on 2 cores.",
        "",
        _markdown(table(job_costs(_job_runs(hcs, cases)))),
        "",
    ]
    return lines


def _job_runs(hcs, cases):
    """(case, run.json, job seconds) of every run of ``cases`` whose job Snakemake benchmarked."""
    runs = []
    for case in cases:
        for seed in case["seeds"]:
            bench = hcs.parent / "benchmarks" / "run_hcs" / f"{case['name']}_seed{seed}.tsv"
            if bench.exists():
                stats = json.loads((hcs / case["name"] / f"seed{seed}" / "run.json").read_text())
                runs.append((case["name"], stats, float(pd.read_csv(bench, sep="\t")["s"].iloc[0])))
    return runs


def _zeta_lines(hcs):
    """Table I's zeta row against the DEM's counted collisions (zeta.csv), where the study made it."""
    path = hcs / "zeta.csv"
    if not path.exists():
        return []
    zeta = pd.read_csv(path)
    return [
        "### The cooling coefficient: Table I's zeta row in the DEM",
        "",
        "zeta eta0/(nT) per window from the energy the counted collisions removed (counted) and from the DEM's T "
        "(from_temperature), in the DEM's own tau_c(T) (Enskog's factor cancels; hcs_pipeline.analysis."
        "cooling_coefficient); beside Table I at the window's delta', the first Sonine approximation at the measured "
        "a2 without the delta' expansion, and the homogeneous DSMC of the case (exact law); z = (theory - counted) / "
        "its standard error over seeds.",
        "",
        *(f"- {sentence}" for sentence in cooling_sentences(zeta)),
        "",
        _markdown(table(zeta.drop(columns=["dimension", "seeds"]), 4)),
        "",
    ]


def _snapshot_lines(beyond):
    """The counted collisions' rate and impact moments over molecular chaos's beside those the approaching pairs at
    contact imply (beyond.csv's ``*_ratio_snapshot``), in % beyond 1, at every time of every case."""
    if "rate_ratio_snapshot" not in beyond:
        return []
    ratios = [f"{q}_ratio{source}" for q in ("rate", "g1", "g2", "g3") for source in ("", "_snapshot")]
    errors = [f"{q}_ratio_snapshot_err" for q in ("rate", "g1", "g2", "g3")]
    shown = beyond[["case", "t_over_tauc0", *ratios]].copy()
    shown[ratios] = 100 * (shown[ratios] - 1)
    for ratio, error in zip(ratios[1::2], errors, strict=True):
        shown.insert(shown.columns.get_loc(ratio) + 1, error, 100 * beyond[error])
    return [
        "### The collisions counted and the collisions the pairs at contact imply [% beyond molecular chaos]",
        "",
        "Per interval up to each time: rate_ratio and g{k}_ratio are the counted collisions' frequency and "
        "<g^k> of the normal impact speed over molecular chaos's at the measured T, a2, a3; *_snapshot are the same "
        "from the approaching pairs within 1.2 sigma of contact in each sample's snapshot, extrapolated to contact "
        "(analysis.molecular_chaos.snapshot_ratios), counted before they touch, with the seeds' jackknife errors: "
        "where both differ from chaos alike, the difference is the velocity correlation of the pairs about to collide.",
        "",
        _markdown(table(shown, 3)),
        "",
    ]


def _predicted_share_lines(beyond, share, heading, explanation, split=None, also=()):
    """A table of one share of (iv) at each case's last time against its independent prediction
    (beyond.csv's ``<share>_predicted``), where the table has one; z in the measured share's error, combined
    with the prediction's where it has one (``<share>_predicted_err``).
    ``split``: (the part of the share the prediction is of, the rest), columns of beyond.csv: both are shown,
    the part against the prediction with its own z.  ``also``: more columns of beyond.csv shown (in %)."""
    predicted = f"{share}_predicted"
    if predicted not in beyond:
        return []
    last = beyond.groupby("case", sort=False).tail(1)
    last = last[np.isfinite(last[predicted])]
    own_error = [f"{predicted}_err"] if f"{predicted}_err" in last else []
    percent = [share, f"{share}_err", predicted, *own_error]
    shown = last[["case", "t_over_tauc0", *percent]].copy()
    shown["measured - predicted"] = last[share] - last[predicted]
    percent.append("measured - predicted")
    error = np.hypot(last[f"{share}_err"], last[own_error[0]]) if own_error else last[f"{share}_err"]
    shown["z"] = shown["measured - predicted"] / error
    if split and all(c in last for c in split):
        part, rest = split
        shown[[part, f"{part}_err"]] = last[[part, f"{part}_err"]]
        shown[f"{part} - predicted"] = last[part] - last[predicted]
        shown[f"z ({part})"] = shown[f"{part} - predicted"] / last[f"{part}_err"]
        shown[[rest, f"{rest}_err"]] = last[[rest, f"{rest}_err"]]
        percent += [part, f"{part}_err", f"{part} - predicted", rest, f"{rest}_err"]
    present = [c for c in also if c in last]
    shown[present] = last[present]
    percent += present
    shown[percent] = 100 * shown[percent]
    return [
        f"### {heading} [% of the Boltzmann T, last time]",
        "",
        f"{explanation} z in the measured share's error" + (" and the prediction's." if own_error else "."),
        "",
        _markdown(table(shown, 3)),
        "",
    ]


def _fluctuation_lines(hcs, cases, beyond):
    """Shell 1's transverse excess per window (DEM, box DSMC, hydrodynamics, the noise each needs) and the flow
    share's split, where the study made them (rule compare_fluctuations)."""
    tables = [hcs / case["name"] / "fluctuations.csv" for case in cases]
    if not all(path.exists() for path in tables) or "flow_boltzmann" not in beyond:
        return []
    df = pd.concat([pd.read_csv(path) for path in tables], ignore_index=True)
    shown = df[(df["shell"] <= 2) & (df["part"] == "transverse")]
    columns = ["case", "shell", "t_start", "t_end", "dem", "dem_err", "dsmc", "dsmc_err", "theory_table_I"]
    columns += ["dem_minus_dsmc_z", "noise_dem", "noise_dem_err", "noise_dsmc", "noise_dsmc_err"]
    last = beyond.groupby("case", sort=False).tail(1)
    split = last[["case", "t_over_tauc0", "flow", "flow_err", "flow_boltzmann", "flow_boltzmann_err"]].copy()
    more = ["flow_beyond", "flow_beyond_err", "beyond", "beyond_err", "beyond_box", "beyond_box_err"]
    more += ["beyond_predicted", "beyond_predicted_err"]
    split[more] = last[more]
    split[split.columns[2:]] = 100 * split[split.columns[2:]]
    return [
        "### Hydrodynamic fluctuations: LIGGGHTS, the Boltzmann gas in the same box, linear hydrodynamics",
        "",
        "Each shell's transverse excess over equipartition per velocity component (the same for any N), per time "
        "window: LIGGGHTS (seed mean, standard error), the box DSMC (theory.dsmc_box), linear fluctuating "
        "hydrodynamics with Table I's coefficients and noise at its fluctuation-dissipation value "
        "(theory.hydrodynamics), and the noise factor with which that hydrodynamics gives the LIGGGHTS and the DSMC "
        "excess (docs/hydrodynamics.md).",
        "",
        _markdown(table(shown[columns], 3)),
        "",
        "The flow share of (iv) at the last time [%]: the DEM's, the Boltzmann gas's in the same box (box DSMC at "
        "the DEM's N, the DEM's estimator), what lies beyond it, and (iv) against the large-N DSMC, against the "
        "Boltzmann gas in the box, and against the Boltzmann gas of the DEM's N in its box (beyond_predicted: no "
        "number from the DEM runs; what the collision-side shares must account for).",
        "",
        _markdown(table(split, 3)),
        "",
    ]


def _precision(hcs, cases, beyond):
    rows = []
    for case in cases:
        runs = [json.loads((hcs / case["name"] / f"seed{s}" / "run.json").read_text()) for s in case["seeds"]]
        hours = sum(r["wall_s"] for r in runs) / 3600
        last = beyond[beyond["case"] == case["name"]].iloc[-1]
        rows.append(
            {
                "case": case["name"],
                "N x seeds": f"{case['particles']} x {len(case['seeds'])}",
                "t [tau_c(0)]": last["t_over_tauc0"],
                "LIGGGHTS core-hours": hours,
                "SE of (iv) [%]": 100 * last["beyond_err"],
                "SE of the remainder [%]": 100 * last["remainder_err"],
                "SE^2 x core-hours of (iv) [%^2 h]": (100 * last["beyond_err"]) ** 2 * hours,
                "control-variate gain": (last["beyond_err"] / last["remainder_err"]) ** 2,
            }
        )
    return pd.DataFrame(rows)


def reliability_section(path):
    """The reliability table from a test run's tally (tests/reliability.py, test-artifacts/reliability.json)."""
    record = json.loads(Path(path).read_text())
    args = " ".join(["python3 -m pytest", *record["pytest_args"]])
    rows = [(kind, counts) for kind, counts in record["kinds"].items()]
    total = {key: sum(c[key] for _, c in rows) for key in ("tried", "met", "failed", "skipped")}
    sys.path.insert(0, str(ROOT / "tests"))
    from reliability import KINDS

    return [
        "## Reliability",
        "",
        f"From the test run `{args}` at commit `{record['commit']}`, {record['date']}: per kind of bad input or "
        "fault, the cases the tests tried and those the pipeline met as it should (a refusal that names the "
        "key and the value, or the file and the check, before any result is written; a run that resumes).",
        "",
        "| kind | what | tried | met | failed | skipped |",
        "|---|---|---|---|---|---|",
        *(
            f"| {kind} | {KINDS.get(kind, '')} | {c['tried']} | {c['met']} | {c['failed']} | {c['skipped']} |"
            for kind, c in rows
        ),
        f"| all |  | {total['tried']} | {total['met']} | {total['failed']} | {total['skipped']} |",
    ]


def cost_section(paths):
    """What a run costs beyond the engine, from benchmarks/hcs_cost.py's ``--output`` files: per engine and
    case, the rule's job at this commit (``adaptive``) and at the baseline commit, medians over the rounds."""
    rows, sources = [], []
    for path in paths:
        record = json.loads(Path(path).read_text())
        sources.append(f"`{record['configfile']}` {record['case']} in {record['engine']} ({record['date']})")
        runs = pd.DataFrame(record["runs"])
        by_round = {mode: runs[runs["mode"] == mode].set_index("round") for mode in ("adaptive", "baseline")}
        for mode, commit in (("adaptive", record["commit"]), ("baseline", record["baseline_commit"])):
            done = by_round[mode]
            if done.empty:
                continue
            phases = pd.DataFrame(list(done["phase_s"]), index=done.index)
            rows.append(
                {
                    "engine": record["engine"],
                    "case": record["case"],
                    "commit": commit,
                    "rounds": len(done),
                    "job [s]": done["job_s"].median(),
                    "engine's loop [s]": done["loop_s"].median(),
                    "job / loop - 1": (done["job_s"] / done["loop_s"] - 1).median(),
                    "engine beyond its loop [s]": (phases["engine_process"] - done["loop_s"]).median(),
                    "contact dump [s]": phases["contact_dump"].median(),
                    "collisions [s]": phases["collisions"].median(),
                    "rest of the job [s]": (done["job_s"] - phases.sum(axis=1)).median(),
                    "job / baseline's (same round)": (done["job_s"] / by_round["baseline"]["job_s"]).median(),
                }
            )
    return [
        "## What a run costs beyond the engine",
        "",
        "From `python3 benchmarks/hcs_cost.py ... --baseline OTHER_CHECKOUT --output FILE` on "
        + "; ".join(sources)
        + ": the rule run_hcs at this commit and at the baseline commit, in rotating order on the same initial "
        "state, medians over the rounds (the machine had other work beside it). The job's time beyond the engine's "
        "loop: the engine's own set-ups and start, reading its contact dump, rebuilding and writing the collisions, "
        "and the rest (the script's Python process and imports, checks, provenance).",
        "",
        _markdown(table(pd.DataFrame(rows), 3)),
    ]


def study_sections(text):
    """{config file: its section} of a document this tool wrote, in their order (the Reliability section aside)."""
    sections = {}
    for part in re.split(r"^(?=## )", text, flags=re.M)[1:]:
        heading = re.match(r"## `(.+)`\n", part)
        if heading:
            sections[heading.group(1)] = part.rstrip("\n")
    return sections


def named_section(text, heading):
    """The section ``## <heading>`` of a document this tool wrote, or None."""
    for part in re.split(r"^(?=## )", text, flags=re.M)[1:]:
        if part.startswith(f"## {heading}\n"):
            return part.rstrip("\n")
    return None


def reliability_to_write(earlier, tally=None):
    """The Reliability section of the new document: a test run's ``tally`` (a path), else the one of the
    ``earlier`` document's text, carried over (None if neither has one)."""
    return "\n".join(reliability_section(tally)) if tally else named_section(earlier, "Reliability")


def cost_to_write(earlier, paths=()):
    """The cost section of the new document: from hcs_cost.py's files, else the earlier document's, carried over."""
    return "\n".join(cost_section(paths)) if paths else named_section(earlier, "What a run costs beyond the engine")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "studies",
        nargs="+",
        help="RESULTS_FOLDER:CONFIG_FILE, or RESULTS_FOLDER:CONFIG_FILE:RUNS_COMMIT when its LIGGGHTS runs were made "
        "at another commit and carried over",
    )
    parser.add_argument("-o", "--output", default=str(ROOT / "docs" / "results.md"))
    parser.add_argument("--reliability", help="a test run's tally (test-artifacts/reliability.json)")
    parser.add_argument("--cost", nargs="+", default=(), help="benchmarks/hcs_cost.py --output files")
    parser.add_argument(
        "--keep",
        metavar="DOCUMENT",
        help="carry over, unchanged and with their own provenance, the sections of DOCUMENT (an earlier "
        "docs/results.md) whose configurations are not among the studies given, and its cost and Reliability "
        "sections unless --cost or --reliability give newer ones",
    )
    args = parser.parse_args(argv)
    fresh = {}
    for study in args.studies:
        results, config, *runs_commit = study.split(":")
        fresh[config] = study_section(Path(results).resolve(), config, *runs_commit)
        if config == DEFAULT_CONFIG and (Path(results) / "report" / "summary.png").exists():
            shutil.copy(Path(results) / "report" / "summary.png", Path(args.output).parent / "summary.png")
        if (Path(results) / "instability" / "growth.png").exists():
            shutil.copy(Path(results) / "instability" / "growth.png", Path(args.output).parent / "instability.png")
            shutil.copy(Path(results) / "instability" / "flow.png", Path(args.output).parent / "instability_flow.png")
        if (Path(results) / "transport" / "transport.png").exists():
            shutil.copy(Path(results) / "transport" / "transport.png", Path(args.output).parent / _figure_name(config))
    kept = study_sections(Path(args.keep).read_text()) if args.keep else {}
    carried = [config for config in kept if config not in fresh]
    # the earlier order, each study given replacing its old section; then the new studies
    sections = [fresh.get(config, section) for config, section in kept.items()]
    sections += [section for config, section in fresh.items() if config not in kept]
    header = [
        "# Results",
        "",
        f"Generated {datetime.now(UTC):%Y-%m-%d %H:%M UTC} by `python3 tools/results_document.py` from the "
        f"results of {', '.join(f'`{c}`' for c in fresh)}"
        + (" and a test run's reliability tally" if args.reliability else "")
        + (" and benchmarks/hcs_cost.py's measurements" if args.cost else "")
        + "; do not edit by hand. The full report of each study is its `results/report/index.html`."
        + (
            f" The sections of {', '.join(f'`{c}`' for c in carried)} are carried over from the earlier document, "
            "as their own lines say where and when they were made."
            if carried
            else ""
        ),
        "",
    ]
    earlier = Path(args.keep).read_text() if args.keep else ""
    for section in (cost_to_write(earlier, args.cost), reliability_to_write(earlier, args.reliability)):
        if section:
            sections.append(section)
    Path(args.output).write_text("\n".join(header) + "\n" + "\n\n".join(sections) + "\n")


if __name__ == "__main__":
    main()
