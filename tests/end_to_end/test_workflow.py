"""End to end: a tiny case through Snakemake with real LIGGGHTS; bad configs stop before any job."""

import dataclasses
import json
import os
import shutil
import subprocess
import sys
import time
from html import unescape

import numpy as np
import pandas as pd
import pytest

from hcs_pipeline.analysis.attribution import PARTS
from hcs_pipeline.analysis.timeseries import timeseries
from hcs_pipeline.config.settings import case_setup
from hcs_pipeline.engine.engines import LAMMPS, LIGGGHTS, EngineError
from hcs_pipeline.engine.hcs_run import run_hcs
from hcs_pipeline.engine.initial_state import make_initial_state
from hcs_pipeline.engine.restitution_sweep import RESTITUTION_TOLERANCE
from hcs_pipeline.rundata.moments import read_moments
from theory.hcs import VARIANTS, hcs_reduced

from factories import valid_config
from paths import IN_HCS, ROOT
from tiny_run import TINY
from tiny_run import snakemake_run as _snakemake


@pytest.mark.liggghts
def test_tiny_workflow_outputs(tiny_run):
    results = tiny_run / "results"
    ts = pd.read_csv(results / "hcs/tiny/seed1/timeseries.csv")
    assert {"t", "t_over_tauc0", "T_over_T0", "a2", "a3"} <= set(ts.columns)
    assert ts["T_over_T0"].iloc[0] == pytest.approx(1.0) and ts["T_over_T0"].iloc[-1] < 0.95
    ens = pd.read_csv(results / "hcs/tiny/ensemble.csv")
    assert {"T_over_T0_err", "a2_err", "n_seeds"} <= set(ens.columns) and (ens["n_seeds"] == 2).all()
    # a contact holds at most about its pair's kinetic energy: the elastic share stays below the contact fraction
    share = ens["contact_energy_fraction"].iloc[1:].mean()
    assert 0 < share < ens["contact_fraction"].iloc[1:].mean()
    assert (ens["T_total_over_T0"] >= ens["T_over_T0"]).all()
    theory = pd.read_csv(results / "hcs/tiny/theory.csv")
    assert len(theory) == len(ens)
    comparison = pd.read_csv(results / "hcs/comparison.csv")
    assert set(VARIANTS) <= set(comparison["variant"])
    # the cooling over 3 collision times is what the ODE predicts to within 2%
    row = comparison[(comparison.variant == "numerical") & (comparison.window == "early")].iloc[0]
    assert row["T_max_rel_dev"] < 0.02
    attribution = pd.read_csv(results / "hcs/attribution.csv")
    assert list(attribution["t_over_tauc0"]) == [pytest.approx(3.0, abs=0.01)]  # t_max < 5: the end only
    parts = attribution[[f"T_over_T0_{p}" for p in PARTS]].sum(axis=1) + attribution["T_over_T0_residual"]
    assert parts.to_numpy() == pytest.approx(attribution["T_over_T0_total"].to_numpy(), abs=1e-12)
    for law in ("exact", "series"):
        dsmc = pd.read_csv(results / f"hcs/tiny/dsmc_{law}.csv")
        assert (dsmc["T_over_T0_err"].iloc[1:] > 0).all() and dsmc["T_over_T0"].iloc[-1] < 0.95
    assert {"dsmc_exact", "dsmc_series"} <= set(comparison["variant"])
    # the flow share predicted: the box DSMC, each shell in three descriptions, beyond.csv's split
    fluctuations = pd.read_csv(results / "hcs/tiny/fluctuations.csv")
    assert set(fluctuations["shell"]) == {1, 2, 3, 4} and np.isfinite(fluctuations["theory_table_I"]).all()
    assert (fluctuations["dsmc_seeds"] == 12).all() and (fluctuations["dem_seeds"] == 2).all()
    beyond = pd.read_csv(results / "hcs/beyond.csv")
    assert beyond["flow_beyond"].to_numpy() == pytest.approx((beyond["flow"] - beyond["flow_boltzmann"]).to_numpy())
    restitution = pd.read_csv(results / "contact/restitution.csv")
    assert list(restitution.columns) == ["g", "eps_liggghts", "eps_exact", "eps_series", "rel_err"]
    assert (restitution["rel_err"].abs() <= RESTITUTION_TOLERANCE).all()
    html = unescape((results / "report/index.html").read_text())
    assert "data:image/png;base64," in html  # figures embedded: one file, no network
    assert "<script src=" not in html and "<link " not in html and 'src="http' not in html
    assert "particle_steps_per_s" in html and "LIGGGHTS-PUBLIC 3.8.0" in html
    assert "Why theory and simulation differ" in html and "points from the delta' expansion" in html
    assert "Hydrodynamic fluctuations: the flow share predicted" in html and "the DSMC in the same box" in html
    at_end = 100 * np.interp(3.0, ens["t_over_tauc0"], ens["contact_energy_fraction"])  # its only time: t_max
    assert "Energy in contacts" in html and f"between {at_end:.3g} % and {at_end:.3g} %" in html
    transport = pd.read_csv(results / "transport/coefficients.csv")
    limits = transport[transport["k_lambda"] == 0]
    dsmc_limits = limits[limits["method"] == "DSMC"]
    # per gas, the windows 2-4, 4-6 of eta, kappa - mu n/T and zeta; the density mode's one window, 2-6; the
    # disks against Table I's 2D column
    assert set(dsmc_limits["coefficient"]) == {"eta", "kappa_heat_mode", "kappa", "mu", "zeta"}
    assert dsmc_limits.groupby("gas").size().to_dict() == {"disks": 3 * 2 + 2, "visco": 3 * 2 + 2}
    assert dsmc_limits.groupby("gas")["dimension"].max().to_dict() == {"disks": 2, "visco": 3}
    assert (limits["measured_err"] > 0).all() and np.isfinite(limits["table_I"]).all()
    assert "Transport coefficients" in html and "DSMC, visco (3D), kappa_heat_mode at δ′ = " in html
    assert "DSMC, disks (2D), eta at δ′ = " in html and "DSMC, visco (3D), zeta at δ′ = " in html
    assert "at the measured a2 = " in html
    dem = transport[transport["method"] == "LIGGGHTS"]
    assert sorted(dem["amplitude"]) == [0.125, 0.25] and (dem["seeds"] == 2).all()
    assert (dem["measured_err"] > 0).all() and (dem["enskog_factor"] > 1).all()
    main = dem[dem["amplitude"] == 0.25].iloc[0]
    assert np.isfinite(main["dsmc_same_k"]) and main["dem_minus_dsmc"] == pytest.approx(
        main["measured"] - main["dsmc_same_k"]
    )
    assert (
        f"η/(E η0) = {main['measured']:.4f} ± {main['measured_err']:.4f}" in html and "beyond Boltzmann–Enskog" in html
    )
    stats = json.loads((results / "hcs/tiny/seed1/run.json").read_text())
    assert stats["particle_steps_per_s"] > 0
    instability = pd.read_csv(results / "instability/summary.csv").set_index("box")
    assert list(instability.index) == ["visco_box", "control_box"] and (instability["seeds"] == 2).all()
    assert instability.loc["visco_box", "size_table_I"] == pytest.approx(0.6, rel=0.02)
    growth = pd.read_csv(results / "instability/growth.csv")
    assert (growth.groupby("box")["growth"].first() == 1).all() and (growth["growth_err"].iloc[1:] > 0).any()
    assert "Hydrodynamic instability" in html and "control_box (2 seeds, N = " in html
    # the runs' flow fields: the last snapshot at 15 tau_c(0) (every 5), and the report's sentence and figure
    assert instability["flow_t_end"].to_numpy() == pytest.approx(15.0, rel=1e-2)
    assert (instability["flow_rest_end"] > 0).all()
    assert "The coarse-grained flow: at t = " in html and (results / "instability/flow.png").stat().st_size > 0
    engines = pd.read_csv(results / "engines/summary.csv")
    assert set(engines["case"]) == {"tiny"} and (engines["seeds"] == 2).all()
    assert set(engines["quantity"]) >= {"T_over_T0", "a2", "share_rate"} and (engines["lammps_job_s"] > 0).all()
    # within 1 tau_c(0) the two engines' runs have not yet parted (the study measured 1e-11 to 5 tau_c(0))
    early = engines[engines["window"] == "early"]
    assert (early["diff"].abs() < 1e-6).all()
    assert (pd.read_csv(results / "engines/collisions.csv")["spread"] < 1e-10).all()
    assert "Two engines: LAMMPS against LIGGGHTS" in html and "tiny (2 seeds, paired)" in html


@pytest.mark.fault("run data")
@pytest.mark.liggghts
def test_a_seed_folder_linked_to_another_seeds_is_refused(tiny_copy):
    # the tester's case: seed2 replaced by a link to seed1 gave errors of 0 and "inf sigma"
    work = tiny_copy
    seeds = work / "results/hcs/tiny"
    shutil.rmtree(seeds / "seed2")
    (seeds / "seed2").symlink_to(seeds / "seed1", target_is_directory=True)
    (seeds / "ensemble.csv").unlink(missing_ok=True)
    # only the seed average may run: left to itself, Snakemake can also rerun seed2's LIGGGHTS run into the
    # link, which overwrites seed1's files with a run stamped seed 2 (refused as well, at seed1's file)
    proc = _snakemake(work, TINY, "results/hcs/tiny/ensemble.csv", "--allowed-rules", "average_seeds")
    assert proc.returncode != 0, proc.stdout
    log = (work / "logs/average_seeds/tiny.log").read_text()
    assert "seed2/timeseries.csv: its origin's seed is 1, expected 2" in log
    assert not (seeds / "ensemble.csv").exists()


@pytest.mark.fault("run data")
def test_an_edited_dsmc_reference_is_refused_where_it_is_read(tiny_copy):
    # the tester's case: one T/T0 of dsmc_exact.csv x 0.9 changed comparison.csv's deviations tenfold, silently
    work = tiny_copy
    path = work / "results/hcs/tiny/dsmc_exact.csv"
    table = pd.read_csv(path)
    table.loc[len(table) - 1, "T_over_T0"] *= 0.9
    table.to_csv(path, index=False)
    comparison = (work / "results/hcs/comparison.csv").read_bytes()
    proc = _snakemake(work, TINY, "results/hcs/comparison.csv", "--allowed-rules", "compare_theory")
    assert proc.returncode != 0, proc.stdout
    log = (work / "logs/compare_theory/comparison.log").read_text()
    assert "dsmc_exact.csv: its SHA-256 is" in log
    comparison_path = work / "results/hcs/comparison.csv"
    assert not comparison_path.exists() or comparison_path.read_bytes() == comparison
    # the refusal set the reference aside: the next run makes it again, and all is as before
    proc = _snakemake(work, TINY, "results/hcs/comparison.csv")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert comparison_path.read_bytes() == comparison


def _edit_a_number(path):
    table = pd.read_csv(path)
    column = table.select_dtypes("number").columns[0]
    table.loc[0, column] = 1.1 * table.loc[0, column] + 1.0
    table.to_csv(path, index=False)


def _append_a_byte(path):
    path.write_bytes(path.read_bytes() + b"\0")  # a PNG reader ignores bytes after its end: it looks the same


@pytest.mark.fault("run data")
@pytest.mark.parametrize(
    "result, edit", [("results/hcs/comparison.csv", _edit_a_number), ("results/report/summary.png", _append_a_byte)]
)
def test_an_edited_result_is_refused_by_the_report_and_made_again_by_the_next_run(tiny_copy, result, edit):
    # the tester's case: an edited number in comparison.csv was re-rendered into the report as it was (rc 0)
    work = tiny_copy
    path = work / result
    original = path.read_bytes()
    edit(path)
    edited = path.read_bytes()
    proc = _snakemake(work, TINY, "results/report/index.html", "--allowed-rules", "render_report")
    assert proc.returncode != 0, proc.stdout
    log = (work / "logs/render_report/index.log").read_text()
    assert f"{path.name}: its SHA-256 is" in log and f"so that the next run makes {path.name} again" in log
    proc = _snakemake(work, TINY)  # the refused file was set aside: its rule runs again, then the report
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert path.read_bytes() != edited and (work / "results/report/index.html").is_file()
    assert path.suffix != ".csv" or path.read_bytes() == original


@pytest.mark.fault("run data")
@pytest.mark.liggghts
def test_two_swapped_seed_folders_are_refused_and_made_again(tiny_copy):
    # the tester's case: seed folders swapped failed the same way on every rerun (the foreign initial state
    # was never made again, whatever the message advised)
    work = tiny_copy
    seeds = work / "results/hcs/tiny"
    original = {seed: (seeds / f"seed{seed}/timeseries.csv").read_bytes() for seed in (1, 2)}
    (seeds / "seed1").rename(seeds / "swap")
    (seeds / "seed2").rename(seeds / "seed1")
    (seeds / "swap").rename(seeds / "seed2")
    # whichever job meets the swap first refuses it (average_seeds, or run_hcs when Snakemake reruns it for
    # inputs whose times changed) and sets the foreign files aside; the next runs make both seeds again
    refusals, attempts = "", 0
    while attempts < 3:
        proc = _snakemake(work, TINY, "results/hcs/tiny/ensemble.csv", "--forcerun", "average_seeds", "--keep-going")
        attempts += 1
        if proc.returncode == 0:
            break
        refusals += "".join(log.read_text(errors="replace") for log in (work / "logs").rglob("*.log"))
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert attempts > 1, "the swap went unnoticed"
    for seed, other in ((1, 2), (2, 1)):
        assert (
            f"seed{seed}/timeseries.csv: its origin's seed is {other}, expected {seed} (another run's)" in refusals
            or f"seed{seed}/initial.json: it is the initial state of seed {other}, expected {seed}" in refusals
        ), refusals[-3000:]
    assert {seed: (seeds / f"seed{seed}/timeseries.csv").read_bytes() for seed in (1, 2)} == original


@pytest.mark.fault("pre-flight")
def test_a_result_dated_in_the_future_stops_the_run_before_any_job(tiny_copy):
    # the tester's case: Snakemake took such a moments.txt as newer than its timeseries.csv and deleted it;
    # here a rerun with work to do (the report is missing), as Snakemake starts nothing when none is left
    work = tiny_copy
    moments = work / "results/hcs/tiny/seed1/moments.txt"
    os.utime(moments, (time.time(), time.time() + 86400))
    (work / "results/report/index.html").unlink()
    proc = _snakemake(work, TINY)
    assert proc.returncode != 0, proc.stdout
    assert "have a modification time in the future" in proc.stderr and "seed1/moments.txt" in proc.stderr
    assert (work / "results/hcs/tiny/seed1/timeseries.csv").is_file()


@pytest.mark.fault("interruptions")
@pytest.mark.liggghts
def test_rerun_after_interruption_redoes_only_what_is_missing(tiny_copy):
    # as if the run had stopped while seed 2 was in LIGGGHTS: its outputs and everything downstream missing
    results = tiny_copy / "results"
    for path in [
        "hcs/tiny/seed2/moments.txt",
        "hcs/tiny/seed2/engine.log",
        "hcs/tiny/seed2/run.json",
        "hcs/tiny/ensemble.csv",
        "hcs/tiny/theory.csv",
        "hcs/tiny/evolution.png",
        "hcs/comparison.csv",
        "report/index.html",
    ]:
        (results / path).unlink()
    proc = _snakemake(tiny_copy, TINY, "-n", "--quiet", "rules")
    assert proc.returncode == 0, proc.stderr
    counts = dict(
        line.split() for line in proc.stdout.splitlines() if len(line.split()) == 2 and line.split()[1].isdigit()
    )
    assert counts.get("run_hcs") == "1" and counts.get("extract_moments") == "1"
    assert "make_initial_state" not in counts and "sweep_restitution" not in counts


@pytest.mark.fault("configuration")
@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda c: c["cases"][0].update(particles=1), "1 is less than the minimum of 2"),
        (lambda c: c["cases"].append(dict(c["cases"][0])), "duplicate name 'tiny'"),
        (lambda c: c["cases"][0].update(name="x;shell rm"), "does not match"),
    ],
)
def test_bad_config_stops_before_any_job(tmp_path, mutate, message):
    config = json.loads(json.dumps(TINY))
    mutate(config)
    proc = _snakemake(tmp_path, config)
    assert proc.returncode != 0
    assert message in proc.stderr + proc.stdout
    assert not (tmp_path / "results").exists()


@pytest.mark.liggghts
def test_liggghts_failure_quotes_log_and_leaves_nothing(tmp_path):
    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    make_initial_state(setup, 1, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    too_coarse = dataclasses.replace(setup, dt=setup.dt * 40, steps=setup.sample_every)  # trips the dt guard
    with pytest.raises(EngineError, match="ERROR: Fix check/timestep/gran"):
        run_hcs(
            IN_HCS,
            too_coarse,
            tmp_path / "initial.data",
            initial,
            tmp_path / "out/moments.txt",
            tmp_path / "out/log.liggghts",
        )
    # nothing but the checkpoint folder, which has no checkpoint (the first segment failed)
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["checkpoint"]
    assert not list((tmp_path / "out/checkpoint").glob("restart.*"))


def test_snakemake_lint_is_clean():
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--lint"], cwd=ROOT, capture_output=True, text=True)
    assert "Congratulations" in proc.stdout + proc.stderr, proc.stdout[-2000:]


@pytest.mark.liggghts
@pytest.mark.lammps
@pytest.mark.parametrize("engine", [LIGGGHTS, LAMMPS], ids=lambda engine: engine.name)
def test_two_mpi_ranks(tmp_path, engine):
    config = valid_config()
    setup = case_setup(config, config["cases"][0])
    short = dataclasses.replace(setup, steps=4 * setup.sample_every, engine=engine.name)
    make_initial_state(short, 1, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    stats = run_hcs(
        engine.inputs(ROOT, "in.hcs")[0],
        short,
        tmp_path / "initial.data",
        initial,
        tmp_path / "moments.txt",
        tmp_path / "log.liggghts",
        mpi="mpirun",
        tasks=2,
    )
    assert stats["procs"] == 2 and stats["atoms"] == setup.particles
    assert len((tmp_path / "moments.txt").read_text().splitlines()) == 1 + 4


@pytest.mark.fault("run data")
@pytest.mark.liggghts
def test_truncated_moments_stop_the_rerun(tiny_copy):
    # the tester's case: delete the last two lines of moments.txt, touch it, rerun; before, the report was
    # rebuilt on fewer samples with exit code 0
    moments = tiny_copy / "results/hcs/tiny/seed1/moments.txt"
    lines = moments.read_text().splitlines()
    moments.write_text("\n".join(lines[:-2]) + "\n")
    proc = _snakemake(tiny_copy, TINY, "results/hcs/tiny/seed1/timeseries.csv")
    assert proc.returncode != 0
    log = (tiny_copy / "logs/extract_moments/tiny_seed1.log").read_text()
    assert "results/hcs/tiny/seed1/moments.txt: its SHA-256 is" in log  # against the run's seal in run.json
    assert not (tiny_copy / "results/hcs/tiny/seed1/timeseries.csv").exists()


@pytest.mark.liggghts
def test_quasi_two_dimensional_run_follows_the_2d_theory(tmp_path):
    # spheres confined to a plane (fix enforce2d): 2D moments, Henderson g2, the 2D tau_c(0); T/T0 after
    # 10 tau_c(0) within 5 % of the 2D moment equations (one seed of N = 1000; DEM and theory differ by
    # finite N, soft contacts and density, measured 2.3 %)
    config = valid_config()
    setup = case_setup(config, {**config["cases"][0], "dimension": 2, "particles": 1000, "t_max": 10})
    make_initial_state(setup, 1, tmp_path / "initial.data", tmp_path / "initial.json")
    initial = json.loads((tmp_path / "initial.json").read_text())
    run_hcs(IN_HCS, setup, tmp_path / "initial.data", initial, tmp_path / "moments.txt", tmp_path / "log.liggghts")
    moments = read_moments(tmp_path / "moments.txt", setup, initial)
    assert (moments["sum_vz"] == 0).all()
    ts = timeseries(moments, initial, setup)
    theory = hcs_reduced(setup.delta, ts["t_over_tauc0"].to_numpy(), "sonine_exact", dim=2)
    assert ts["T_over_T0"].iloc[-1] == pytest.approx(theory["T_over_T0"].iloc[-1], rel=0.05)
