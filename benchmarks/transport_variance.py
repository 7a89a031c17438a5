"""What a standard error of eta costs in the transport study's DSMC: SE^2 x CPU seconds per seed, side by side
on the same seeds.  A lever pays when it lowers SE^2 x cost.

--lever polarization: a linear shear wave (u_y = U sin kx) against a circular one (u_z = U cos kx beside it;
theory.dsmc_space, polarization), at one k lambda; also the correlation of the two polarizations' estimates
over the seeds (independent noises give 0, and a circular wave then halves SE^2 at the same cost).

--lever shared-box: a box of its own per k lambda against one box that carries them all as harmonics of a
fundamental (theory.dsmc_space, harmonics), each with N particles and a circular wave:
each k lambda's value and SE^2 x CPU, and those of the k -> 0 line's intercept.

Run: python benchmarks/transport_variance.py [--lever polarization] [--particles 200000] [--k-lambda 0.1]
     [--seeds 40] [--delta 0.3]
     python benchmarks/transport_variance.py --lever shared-box --k-lambda 0.1 0.15 0.2 --seeds 24
"""

import argparse
import time

import numpy as np
import pandas as pd
from scipy import stats

from theory import dsmc_space
from theory.laws import ConstantLaw, ExactLaw


def _eta(samples, start, polarization):
    """The window mean (from ``start``) of the constitutive ratio, and of each polarization's own ratio."""
    window = samples[samples["t_over_tauc0"] >= start]
    scale = window["k"] * dsmc_space.elastic_units(3)[0] * np.sqrt(window["T_over_T0"])
    both = dsmc_space.constitutive_ratio(window, "shear").mean()
    y = (-window["stress"] / window["shear"] / scale).mean()
    z = (window["stress_z"] / window["shear_z"] / scale).mean() if polarization == "circular" else np.nan
    return both, y, z


def _law(delta):
    return ConstantLaw(1.0) if delta == 0 else ExactLaw()


def _shear(k_lambda, amplitude, particles, seed, law, t_max, delta, step, **options):
    """One shear wave's samples (theory.dsmc_space.run; ``options``: its polarization and harmonics)."""
    return dsmc_space.run(
        "shear", k_lambda, amplitude, particles, seed, law, t_max, delta=delta, step=step, **options
    ).samples


def measure(particles, k_lambda, seeds, delta, step, t_max=30.0, start=5.0, amplitude=0.25):
    law = _law(delta)
    dsmc_space.run("shear", 0.5, 0.1, 20000, 0, law, 0.5, delta=delta, polarization="circular")  # compile
    rows = []
    for seed in range(1, seeds + 1):
        for polarization in dsmc_space.POLARIZATIONS:
            began = time.process_time()
            samples = _shear(k_lambda, amplitude, particles, seed, law, t_max, delta, step, polarization=polarization)
            cpu = time.process_time() - began
            eta, eta_y, eta_z = _eta(samples, start, polarization)
            rows.append({"seed": seed, "polarization": polarization, "cpu": cpu, "eta": eta, "y": eta_y, "z": eta_z})
    return pd.DataFrame(rows)


def measure_shared(particles, k_lambda, seeds, delta, step, t_max=30.0, start=5.0, amplitude=0.25):
    """Per seed and k lambda: eta from a box of its own ("separate") and from the shared box, with the CPU
    seconds each arm spent on the seed."""
    law = _law(delta)
    fundamental, numbers = dsmc_space.shared_fundamental(k_lambda)
    dsmc_space.run("shear", 0.5, 0.1, 20000, 0, law, 0.5, delta=delta, polarization="circular")  # compile
    rows = []
    for seed in range(1, seeds + 1):
        runs = {"shared": [(fundamental, tuple(numbers))], "separate": [(kl, (1,)) for kl in k_lambda]}
        for arm, boxes in runs.items():
            began, values = time.process_time(), []
            for kl, harmonics in boxes:
                samples = _shear(
                    kl,
                    amplitude,
                    particles,
                    seed,
                    law,
                    t_max,
                    delta,
                    step,
                    polarization="circular",
                    harmonics=harmonics,
                )
                window = samples[samples["t_over_tauc0"] >= start]
                ratio = dsmc_space.constitutive_ratio(window, "shear")
                values += list(ratio.groupby(window["harmonic"]).mean().to_numpy())
            cpu = time.process_time() - began
            rows += [
                {"seed": seed, "arm": arm, "k_lambda": kl, "eta": value, "cpu": cpu}
                for kl, value in zip(k_lambda, values, strict=True)
            ]
    return pd.DataFrame(rows)


def _shared_report(runs, seeds):
    per_k = runs.groupby(["arm", "k_lambda"]).agg(eta=("eta", "mean"), sd=("eta", "std"))
    per_k["se"] = per_k["sd"] / np.sqrt(seeds)
    cpu = runs.groupby("arm")["cpu"].mean()  # per seed, every k lambda of the arm
    per_k["se2_x_cpu_s"] = per_k["sd"] ** 2 * cpu.reindex(per_k.index.get_level_values("arm")).to_numpy()
    print(per_k.to_string(float_format=lambda v: f"{v:.5g}"))
    products = {}
    for arm, group in per_k.groupby(level="arm"):
        kl = group.index.get_level_values("k_lambda")
        limit, err, _, chi2 = dsmc_space.hydrodynamic_limit(kl, group["eta"], group["se"])
        products[arm] = err**2 * seeds * cpu[arm]
        print(
            f"{arm}: k -> 0 {limit:.4f} +- {err:.4f} (chi2/dof {chi2:.2f}), CPU {cpu[arm]:.1f} s per seed, "
            f"SE^2 x CPU {products[arm]:.4g}"
        )
    print(f"separate / shared SE^2 x CPU of the k -> 0 value: {products['separate'] / products['shared']:.2f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lever", choices=["polarization", "shared-box"], default="polarization")
    parser.add_argument("--particles", type=int, default=200_000)
    parser.add_argument("--k-lambda", type=float, nargs="+", default=[0.1])
    parser.add_argument("--seeds", type=int, default=40)
    parser.add_argument("--delta", type=float, default=0.0)
    parser.add_argument("--step", type=float, default=0.1, help="time step [tau_c(0)]; the study's is 0.1")
    args = parser.parse_args()
    print(
        f"N = {args.particles}, k lambda = {args.k_lambda}, delta = {args.delta}, {args.seeds} seeds, "
        f"step {args.step}, 5-30 tau_c(0)"
    )
    if args.lever == "shared-box":
        _shared_report(measure_shared(args.particles, args.k_lambda, args.seeds, args.delta, args.step), args.seeds)
        return
    runs = measure(args.particles, args.k_lambda[0], args.seeds, args.delta, args.step)
    table = runs.groupby("polarization").agg(eta=("eta", "mean"), sd=("eta", "std"), cpu=("cpu", "mean"))
    table["se"] = table["sd"] / np.sqrt(args.seeds)
    table["se2_x_cpu_s"] = table["sd"] ** 2 * table["cpu"]  # per seed: independent of the number of seeds
    print(table.to_string(float_format=lambda v: f"{v:.5g}"))
    gain = table.loc["linear", "se2_x_cpu_s"] / table.loc["circular", "se2_x_cpu_s"]
    dof = args.seeds - 1
    low, high = (gain / stats.f.ppf(q, dof, dof) for q in (0.975, 0.025))
    print(f"linear / circular SE^2 x CPU: {gain:.2f} (95 % interval of a variance ratio, {low:.2f}-{high:.2f})")
    circular = runs[runs["polarization"] == "circular"]
    print(f"correlation of the y and z estimates over the seeds: {circular['y'].corr(circular['z']):+.2f}")


if __name__ == "__main__":
    main()
