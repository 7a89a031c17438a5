"""What a standard error of eta costs in the transport study's DSMC: SE^2 x CPU seconds per seed, for a
linear shear wave (u_y = U sin kx) and a circular one (u_z = U cos kx beside it), side by side on the same
seeds (theory.dsmc_space, polarization).  A lever pays when it lowers SE^2 x cost.

Also: the correlation of the two polarizations' estimates over the seeds (independent noises give 0, and a
circular wave then halves SE^2 at the same cost).

Run: python benchmarks/transport_variance.py [--particles 200000] [--k-lambda 0.1] [--seeds 40] [--delta 0.3]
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


def measure(particles, k_lambda, seeds, delta, t_max=30.0, start=5.0, amplitude=0.25):
    law = ConstantLaw(1.0) if delta == 0 else ExactLaw()
    dsmc_space.run("shear", 0.5, 0.1, 20000, 0, law, 0.5, delta=delta, polarization="circular")  # compile
    rows = []
    for seed in range(1, seeds + 1):
        for polarization in dsmc_space.POLARIZATIONS:
            began = time.process_time()
            samples = dsmc_space.run(
                "shear", k_lambda, amplitude, particles, seed, law, t_max, delta=delta, polarization=polarization
            ).samples
            cpu = time.process_time() - began
            eta, eta_y, eta_z = _eta(samples, start, polarization)
            rows.append({"seed": seed, "polarization": polarization, "cpu": cpu, "eta": eta, "y": eta_y, "z": eta_z})
    return pd.DataFrame(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--particles", type=int, default=200_000)
    parser.add_argument("--k-lambda", type=float, default=0.1)
    parser.add_argument("--seeds", type=int, default=40)
    parser.add_argument("--delta", type=float, default=0.0)
    args = parser.parse_args()
    runs = measure(args.particles, args.k_lambda, args.seeds, args.delta)
    table = runs.groupby("polarization").agg(eta=("eta", "mean"), sd=("eta", "std"), cpu=("cpu", "mean"))
    table["se"] = table["sd"] / np.sqrt(args.seeds)
    table["se2_x_cpu_s"] = table["sd"] ** 2 * table["cpu"]  # per seed: independent of the number of seeds
    print(f"N = {args.particles}, k lambda = {args.k_lambda}, delta = {args.delta}, {args.seeds} seeds, 5-30 tau_c(0)")
    print(table.to_string(float_format=lambda v: f"{v:.5g}"))
    gain = table.loc["linear", "se2_x_cpu_s"] / table.loc["circular", "se2_x_cpu_s"]
    dof = args.seeds - 1
    low, high = (gain / stats.f.ppf(q, dof, dof) for q in (0.975, 0.025))
    print(f"linear / circular SE^2 x CPU: {gain:.2f} (95 % interval of a variance ratio, {low:.2f}-{high:.2f})")
    circular = runs[runs["polarization"] == "circular"]
    print(f"correlation of the y and z estimates over the seeds: {circular['y'].corr(circular['z']):+.2f}")


if __name__ == "__main__":
    main()
