"""The transport study (config key ``transport``): decaying modes in the space-resolved DSMC, their
coefficients along the cooling, the Navier-Stokes limit k lambda -> 0, and the paper's Table I.

A run set is one gas (delta, 0 elastic; its dimension, default ``transport.dimension``), one mode (shear: eta;
heat: kappa - mu n / T; density: kappa and mu; cooling: zeta of the homogeneous gas, :func:`theory.dsmc.run`),
one k lambda and one amplitude, over ``seeds`` independent runs of :func:`theory.dsmc_space.run`.  Per seed and
window of the cooling, the coefficient is the mean of the constitutive ratio
(:func:`theory.dsmc_space.constitutive_ratio`); the tables give mean and standard
error over the seeds, then the line in (k lambda)^2 through the k lambda of a window gives its k -> 0 value
(:data:`LIMIT_POWER`: in k lambda for the density mode).
The heat mode at uniform pressure keeps n_k / n = -T_k / T, so it measures kappa - mu n / T, not each.

With ``transport.dem``, the shear wave also runs in LIGGGHTS (:mod:`hcs_pipeline.shear_wave`): its rows
(``method`` LIGGGHTS) hold eta / (E(phi) eta0) from the wave's decay, per window, beside the DSMC's value at
the same gas and k lambda (interpolated to the row's delta'): their difference is the part beyond the
Boltzmann-Enskog equation.
"""

import numpy as np
import pandas as pd

from theory import dsmc, dsmc_space
from theory.chapman_enskog import exact_elastic
from theory.collision import delta_prime_reduced
from theory.laws import ConstantLaw, ExactLaw
from theory.statistics import standard_error
from theory.transport import reduced_coefficient
from theory.transport_quadrature import first_sonine, first_sonine_zeta_at

from ..analysis.cooling_coefficient import zeta_from_temperature
from ..config.settings import transport_gas_dimension as gas_dimension
from .shear_wave_fit import decay_fit

__all__ = [
    "RUN_KEYS",
    "exact_elastic_value",
    "run_settings",
    "COEFFICIENTS",
    "run_sets",
    "run_set_name",
    "run_set",
    "dem_run_sets",
    "dem_run_name",
    "dem_seeds",
    "dem_rows",
    "coefficients",
    "plot",
]

#: What every run set of a gas uses (its mode, k lambda and amplitude are the rule's wildcards).
RUN_KEYS = ("dimension", "particles", "seeds", "t_max", "cells_per_mfp", "step", "polarization")
#: The Chapman-Enskog coefficient each table coefficient's elastic limit is (the others: 0).
_EXACT_KIND = {"eta": "eta", "kappa_heat_mode": "kappa", "kappa": "kappa"}
#: The coefficients each mode measures: eta / eta0; the heat mode's (kappa + mu (n_k/n)/(T_k/T) n/T) / kappa0,
#: which is kappa / kappa0 in an elastic gas and kappa/kappa0 - mu/(kappa0 T/n) at uniform pressure; from
#: the density mode, whose gradients move apart, kappa / kappa0 and mu / (kappa0 T/n) each; and from the
#: homogeneous gas (``cooling``: the homogeneous DSMC, theory.dsmc, k = 0 and no amplitude) zeta eta0 / (n T).
COEFFICIENTS = {"shear": ("eta",), "heat": ("kappa_heat_mode",), "density": ("kappa", "mu"), "cooling": ("zeta",)}
#: Coefficients that vanish in an elastic gas (their first-Sonine and exact elastic values are 0).
_ZERO_WHEN_ELASTIC = ("mu", "zeta")
#: The k -> 0 line is in (k lambda)^2 (Burnett order), for the density mode in k lambda: its fit's error is of
#: first order (theory.dsmc_space.conduction_fit).
LIMIT_POWER = {"density": 1}
_LABELS = {
    "eta": r"$\eta/\eta_0$",
    "kappa_heat_mode": r"$(\kappa - \mu\,n/T)/\kappa_0$ (heat mode)",
    "kappa": r"$\kappa/\kappa_0$ (density mode)",
    "mu": r"$\mu/(\kappa_0 T/n)$ (density mode)",
    "zeta": r"$\zeta^{(0)}\eta_0/(nT)$ (homogeneous cooling)",
}


def run_settings(transport, name):
    """The settings of :data:`RUN_KEYS` that gas ``name``'s run sets use, with its dimension (a 2D gas's shear
    wave is linear: it has one transverse direction)."""
    dim = gas_dimension(transport, name)
    polarization = transport["polarization"] if dim == 3 else "linear"
    return {**{key: transport[key] for key in RUN_KEYS}, "dimension": dim, "polarization": polarization}


def exact_elastic_value(coefficient, dim):
    """The exact Boltzmann value of a table coefficient for elastic hard d-spheres over the first Sonine one
    (:func:`theory.chapman_enskog.exact_elastic`; 0 for mu and zeta), the elastic limit a DSMC must reach."""
    return exact_elastic(_EXACT_KIND[coefficient], dim) if coefficient in _EXACT_KIND else 0.0


def run_sets(transport):
    """Every run set of the study: (gas, mode, k_lambda, amplitude); the shear mode also at half the
    amplitude at the smallest k lambda, the linearity check; the cooling one (k lambda and amplitude 0) of
    each dissipative gas."""
    sets = []
    for gas in transport["gases"]:
        for mode in transport["modes"]:
            if mode == "cooling":
                sets += [(gas["name"], mode, 0.0, 0.0)] if gas["delta"] > 0 else []
                continue
            sets += [(gas["name"], mode, kl, transport["amplitude"]) for kl in transport["k_lambda"]]
        if "shear" in transport["modes"]:
            sets.append((gas["name"], "shear", min(transport["k_lambda"]), transport["amplitude"] / 2))
    return sets


def dem_run_sets(transport):
    """Every DEM run set (gas, k_lambda, amplitude) of ``transport.dem``; also at half the amplitude at the
    smallest k lambda (linearity)."""
    dem = transport.get("dem")
    if not dem:
        return []
    sets = [(gas, kl, dem["amplitude"]) for gas in dem["gases"] for kl in dem["k_lambda"]]
    return sets + [(gas, min(dem["k_lambda"]), dem["amplitude"] / 2) for gas in dem["gases"]]


def dem_seeds(dem, amplitude):
    """The seeds of a DEM run set: ``seeds``, half as many (at least 2) for the linearity check at U/2."""
    return range(1, (dem["seeds"] if amplitude == dem["amplitude"] else max(2, dem["seeds"] // 2)) + 1)


def dem_run_name(gas, k_lambda, amplitude):
    """results/transport/{name}/seed<n>.csv: the folder of one DEM run set."""
    return f"dem/{gas}/shear_k{k_lambda:.6g}_U{amplitude:.6g}"


def run_set_name(gas, mode, k_lambda, amplitude):
    """results/transport/{name}.csv.gz of a run set."""
    return f"{gas}/{mode}_k{k_lambda:.6g}_U{amplitude:.6g}"


def _law(delta):
    return ConstantLaw(1.0) if delta == 0 else ExactLaw()


def run_set(settings, delta, mode, k_lambda, amplitude):
    """All seeds of one run set (``settings``: :func:`run_settings`): their samples with a column ``seed``
    (1 .. seeds), of :func:`theory.dsmc_space.run`, or for the ``cooling`` mode of the homogeneous
    :func:`theory.dsmc.run` (sampled every ``step``) with the samples' ``delta_prime``."""
    frames = []
    for seed in range(1, settings["seeds"] + 1):
        if mode == "cooling":
            run = dsmc.run(
                delta,
                settings["t_max"],
                settings["particles"],
                seed,
                _law(delta),
                dim=settings["dimension"],
                sample_interval=settings["step"],
            )
            samples = run.samples.assign(delta_prime=delta_prime_reduced(delta, run.samples["T_over_T0"]))
        else:
            samples = dsmc_space.run(
                mode,
                k_lambda,
                amplitude,
                settings["particles"],
                seed,
                _law(delta),
                settings["t_max"],
                delta=delta,
                dim=settings["dimension"],
                cells_per_mfp=settings["cells_per_mfp"],
                step=settings["step"],
                polarization=settings["polarization"] if mode == "shear" else "linear",
            ).samples
        frames.append(samples.assign(seed=seed))
    return pd.concat(frames, ignore_index=True)


def _windows(settings, delta, whole=False):
    """The windows of a gas: one from ``start`` to ``t_max`` if it is elastic (or ``whole``), else ``window``
    long."""
    start, end = settings["start"], settings["t_max"]
    if delta == 0 or whole:
        return [(start, end)]
    edges = np.arange(start, end + 1e-9, settings["window"])
    return list(zip(edges[:-1], edges[1:], strict=True))


def dem_rows(runs, wave, gas, delta, dem):
    """The rows of one DEM run set: eta / (E eta0) per window (:func:`hcs_pipeline.shear_wave.decay_fit`) of
    the seeds' tables ``runs``, for the :class:`hcs_pipeline.shear_wave.ShearWave` ``wave``."""
    rows = []
    for t_start, t_end in _windows(dem, delta):
        value, error, delta_prime = decay_fit(runs, wave, (t_start, t_end))
        T = np.mean([r["T_over_T0"][r["t_over_tauc0"].between(t_start, t_end)].mean() for r in runs])
        rows.append(
            {
                "method": "LIGGGHTS",
                "gas": gas,
                "delta": delta,
                "mode": "shear",
                "coefficient": "eta",
                "amplitude": wave.amplitude,
                "k_lambda": wave.k_lambda,
                "t_start": t_start,
                "t_end": t_end,
                "delta_prime": delta_prime,
                "measured": value,
                "measured_err": error,
                "seeds": len(runs),
                "packing_fraction": wave.case.packing_fraction,
                "restitution": float(wave.restitution(T)[0]),
                "enskog_factor": float(wave.enskog_factor(T)[0]),
                "density_over_temperature_gradient": np.nan,
                "chi2_per_dof": np.nan,
            }
        )
    return rows


def _measured_zeta(window, dim):
    """zeta eta0 / (n T) per seed over ``window``, from its first and last samples
    (:func:`..analysis.cooling_coefficient.zeta_from_temperature`: exact for the homogeneous gas)."""

    def mean(run):
        run = run.sort_values("t_over_tauc0")
        return zeta_from_temperature(run, dim, run["t_over_tauc0"].iloc[0], run["t_over_tauc0"].iloc[-1])

    return window.groupby("seed").apply(mean, include_groups=False)


def _coefficients_in(window, mode, dim):
    """{coefficient: its value per seed} in ``window`` (the samples inside it): the mean of the constitutive
    ratio, the density mode's fit of kappa and mu (:func:`theory.dsmc_space.conduction_fit`), or the
    homogeneous gas's cooling coefficient (:func:`_measured_zeta`)."""
    if mode == "cooling":
        return {"zeta": _measured_zeta(window, dim)}
    if mode == "density":
        fits = {seed: dsmc_space.conduction_fit(run, dim) for seed, run in window.groupby("seed")}
        return {
            name: pd.Series({seed: fit[i] for seed, fit in fits.items()}) for i, name in enumerate(COEFFICIENTS[mode])
        }
    ratio = dsmc_space.constitutive_ratio(window, mode, dim)
    return {COEFFICIENTS[mode][0]: ratio.groupby(window["seed"]).mean()}


def _window_rows(samples, gas, delta, mode, k_lambda, amplitude, transport):
    rows = []
    # the density mode's fit needs the sound waves' swing of the gradients, which takes the whole run
    for t_start, t_end in _windows(transport, delta, whole=mode == "density"):
        window = samples[(samples["t_over_tauc0"] >= t_start) & (samples["t_over_tauc0"] <= t_end)]
        heat = mode == "heat"
        gradients = (-window["density"] / window["temperature"]).groupby(window["seed"]).mean() if heat else None
        for name, per_seed in _coefficients_in(window, mode, gas_dimension(transport, gas)).items():
            rows.append(
                {
                    "method": "DSMC",
                    "gas": gas,
                    "delta": delta,
                    "mode": mode,
                    "coefficient": name,
                    "amplitude": amplitude,
                    "k_lambda": k_lambda,
                    "t_start": t_start,
                    "t_end": t_end,
                    "delta_prime": float(window["delta_prime"].mean()),
                    "measured": float(per_seed.mean()),
                    "measured_err": float(standard_error(per_seed)),
                    "seeds": len(per_seed),
                    "packing_fraction": 0.0,  # dilute: g2 = 1, as Table I
                    "restitution": np.nan,
                    "enskog_factor": 1.0,
                    "density_over_temperature_gradient": float(gradients.mean()) if heat else np.nan,
                    "a2": float(window["a2"].mean()) if mode == "cooling" else np.nan,
                    "chi2_per_dof": np.nan,
                }
            )
    return rows


def _theory(row, coefficient):
    """A theory's value of a row's coefficient at its delta' (the heat mode's with its measured n_k/T_k);
    ``coefficient(name, delta_prime)`` gives eta/eta0, kappa/kappa0 and mu/(kappa0 T/n)."""
    if row["coefficient"] != "kappa_heat_mode":
        return float(coefficient(row["coefficient"], row["delta_prime"]))
    gradients = row["density_over_temperature_gradient"]
    return float(coefficient("kappa", row["delta_prime"]) + gradients * coefficient("mu", row["delta_prime"]))


def _table_I(dim):
    """Table I's coefficients in ``dim`` dimensions."""
    return lambda name, dp: reduced_coefficient(name, dp, dim)


def _first_sonine(delta, dim, delta_prime_max):
    """The first-Sonine coefficients of the gas's own law, without the delta' expansion."""
    law = _law(delta)
    return lambda name, dp: first_sonine(name, dp, law, dim, delta_prime_max)


def _cooling_at_measured_a2(row, deltas):
    """A cooling row's first-Sonine zeta eta0/(nT) at the window's measured a2 instead of the adiabatic one
    (:func:`theory.transport_quadrature.first_sonine_zeta_at`); NaN for the other rows."""
    if row["coefficient"] != "zeta":
        return np.nan
    return float(first_sonine_zeta_at(row["delta_prime"], row["a2"], _law(deltas[row["gas"]]), row["dimension"]))


def _dsmc_same_k(table, main_amplitude):
    """Each LIGGGHTS row's DSMC value (and error) at the same gas, k lambda and the row's delta', interpolated
    between the DSMC's windows; NaN where the DSMC did not run that k lambda or that delta'."""
    dsmc = table[(table["method"] == "DSMC") & (table["coefficient"] == "eta") & (table["amplitude"] == main_amplitude)]
    value, error = np.full(len(table), np.nan), np.full(len(table), np.nan)
    for i, row in enumerate(table.itertuples()):
        if row.method != "LIGGGHTS":
            continue
        same = dsmc[(dsmc["gas"] == row.gas) & np.isclose(dsmc["k_lambda"], row.k_lambda)].sort_values("delta_prime")
        if same.empty:
            continue
        x = same["delta_prime"].to_numpy()
        if len(same) == 1 or x[0] <= row.delta_prime <= x[-1]:
            value[i] = np.interp(row.delta_prime, x, same["measured"])
            error[i] = np.interp(row.delta_prime, x, same["measured_err"])
    return value, error


def coefficients(run_set_samples, transport, dem_rows_=()):
    """The table of results/transport/coefficients.csv from {(gas, mode, k_lambda, amplitude): samples}
    and the LIGGGHTS rows ``dem_rows_`` (:func:`dem_rows`).

    One row per gas, coefficient, amplitude, k lambda and window; rows with ``k_lambda`` 0 are the k -> 0
    limits (main amplitude, where two k lambda or more were run), with the fit's chi2 per degree of
    freedom.  Beside the measurement: ``table_I`` (the paper's expansion at the window's mean delta'; for
    the heat mode kappa + mu times the measured ratio of the density and temperature amplitudes),
    ``first_sonine`` (the same first-Sonine equations solved for the gas's law without the delta'
    expansion, :func:`theory.transport_quadrature.first_sonine`), ``first_sonine_elastic`` (1: the paper's
    eta0, kappa0; 0 for mu and zeta) and ``exact_elastic`` (:func:`exact_elastic_value`); ``delta_truncation``
    (Table I - first Sonine) and ``first_sonine_minus_measured`` (what lies beyond the first Sonine
    approximation) split ``table_I_minus_measured``.  A cooling row (zeta) also has its window's mean ``a2``
    and ``first_sonine_measured_a2`` (:func:`_cooling_at_measured_a2`): first Sonine minus it is the part of
    the gap that the a2 transient makes.  A LIGGGHTS row also has ``dsmc_same_k`` (:func:`_dsmc_same_k`) and
    ``dem_minus_dsmc`` (``dem_minus_dsmc_z`` in the two errors combined): the part beyond Boltzmann-Enskog.
    """
    deltas = {g["name"]: g["delta"] for g in transport["gases"]}
    rows = list(dem_rows_)
    for (gas, mode, k_lambda, amplitude), samples in run_set_samples.items():
        rows += _window_rows(samples, gas, deltas[gas], mode, k_lambda, amplitude, transport)
    table = pd.DataFrame(rows)
    dem_amplitude = (transport.get("dem") or {}).get("amplitude")
    main = table[table["amplitude"] == np.where(table["method"] == "DSMC", transport["amplitude"], dem_amplitude)]
    limits = []
    for _, group in main.groupby(["method", "gas", "coefficient", "t_start"], sort=False):
        if group["k_lambda"].nunique() < 2:
            continue
        first = group.iloc[0]
        power = LIMIT_POWER.get(first["mode"], 2)
        limit, err, _, chi2 = dsmc_space.hydrodynamic_limit(
            group["k_lambda"], group["measured"], group["measured_err"], power
        )
        limits.append(
            {
                **first.to_dict(),
                "k_lambda": 0.0,
                "delta_prime": float(group["delta_prime"].mean()),
                "density_over_temperature_gradient": float(group["density_over_temperature_gradient"].mean()),
                "measured": limit,
                "measured_err": err,
                "seeds": int(group["seeds"].sum()),
                "chi2_per_dof": chi2,
                "limit_power": power,
            }
        )
    table = pd.concat([table, pd.DataFrame(limits)], ignore_index=True)
    dims = {gas: gas_dimension(transport, gas) for gas in deltas}
    table["dimension"] = table["gas"].map(dims)
    top = max(0.5, float(table["delta_prime"].max()))
    table_I = {gas: _table_I(dim) for gas, dim in dims.items()}
    sonine = {gas: _first_sonine(delta, dims[gas], top) for gas, delta in deltas.items()}
    table["table_I"] = [_theory(row, table_I[row["gas"]]) for _, row in table.iterrows()]
    table["first_sonine"] = [_theory(row, sonine[row["gas"]]) for _, row in table.iterrows()]
    table["first_sonine_elastic"] = np.where(table["coefficient"].isin(_ZERO_WHEN_ELASTIC), 0.0, 1.0)
    pairs = zip(table["coefficient"], table["dimension"], strict=True)
    table["exact_elastic"] = [exact_elastic_value(name, dim) for name, dim in pairs]
    table["first_sonine_measured_a2"] = [_cooling_at_measured_a2(row, deltas) for _, row in table.iterrows()]
    table["table_I_minus_measured"] = table["table_I"] - table["measured"]
    table["z"] = table["table_I_minus_measured"] / table["measured_err"]
    # Table I - measured = (Table I - first Sonine: its delta' truncation) + (first Sonine - measured: beyond it)
    table["delta_truncation"] = table["table_I"] - table["first_sonine"]
    table["first_sonine_minus_measured"] = table["first_sonine"] - table["measured"]
    table["first_sonine_z"] = table["first_sonine_minus_measured"] / table["measured_err"]
    table["dsmc_same_k"], table["dsmc_same_k_err"] = _dsmc_same_k(table, transport["amplitude"])
    table["dem_minus_dsmc"] = table["measured"] - table["dsmc_same_k"]
    table["dem_minus_dsmc_z"] = table["dem_minus_dsmc"] / np.hypot(table["measured_err"], table["dsmc_same_k_err"])
    order = ["method", "coefficient", "gas", "amplitude", "k_lambda", "t_start"]
    return table.sort_values(order, ignore_index=True)


def _points(ax, rows, label, **style):
    """Rows' measured values against their delta', with their errors."""
    ax.errorbar(rows["delta_prime"], rows["measured"], yerr=rows["measured_err"], capsize=2, label=label, **style)


def _plot_limits(ax, limits, name, dim):
    rows = limits[limits["coefficient"] == name]
    for gas, group in rows.groupby("gas", sort=False):
        _points(ax, group, f"DSMC, {gas}", fmt="o", ms=4)
    if name != "kappa_heat_mode":
        grid = np.linspace(0, 1.05 * rows["delta_prime"].max(), 100)
        top = max(0.5, grid[-1])
        ax.plot(grid, reduced_coefficient(name, grid, dim), "k-", lw=1, label="Table I")
        ax.plot(grid, first_sonine(name, grid, ExactLaw(), dim, top), "k--", lw=1, label="first Sonine, exact law")
    else:  # the theories at each point: kappa + mu times the point's measured gradient ratio
        ax.plot(rows["delta_prime"], rows["table_I"], "kx", ms=5, label="Table I at the point")
        ax.plot(rows["delta_prime"], rows["first_sonine"], "k+", ms=6, label="first Sonine, exact law")
    ax.axhline(0.0 if name in _ZERO_WHEN_ELASTIC else 1.0, color="grey", ls=":", lw=1, label="first Sonine, elastic")
    ax.plot([0], [exact_elastic_value(name, dim)], "k*", ms=9, label="exact Boltzmann, elastic")
    ax.set_ylabel(_LABELS[name])
    ax.set_title(rf"{dim}D, $k\lambda \to 0$", fontsize=9)


def _plot_dem(ax, table, dim):
    """The LIGGGHTS rows at their k lambda (main amplitude) beside the DSMC's at the same k lambda."""
    dem = table[(table["method"] == "LIGGGHTS") & (table["k_lambda"] > 0)]
    dem = dem[dem["amplitude"] == dem["amplitude"].max()]
    for (gas, k_lambda), group in dem.groupby(["gas", "k_lambda"], sort=False):
        phi = group["packing_fraction"].iloc[0]
        _points(ax, group, rf"LIGGGHTS, {gas}, $\phi$ = {phi:g}, $k\lambda$ = {k_lambda:g}", fmt="s", ms=5)
        dsmc = table[(table["method"] == "DSMC") & (table["gas"] == gas) & np.isclose(table["k_lambda"], k_lambda)]
        dsmc = dsmc[(dsmc["coefficient"] == "eta") & (dsmc["amplitude"] == dsmc["amplitude"].max())]
        _points(ax, dsmc, rf"DSMC, {gas}, $k\lambda$ = {k_lambda:g}", fmt="o", ms=3, mfc="none")
    grid = np.linspace(0, 1.05 * max(dem["delta_prime"].max(), 0.01), 100)
    ax.plot(grid, reduced_coefficient("eta", grid, dim), "k-", lw=1, label=r"Table I ($k \to 0$)")
    ax.set_ylabel(r"$\eta/(E(\phi)\,\eta_0)$; DSMC: $\eta/\eta_0$")
    ax.set_title("LIGGGHTS against the DSMC at the same $k\\lambda$", fontsize=9)


def plot(table, path):
    """One panel per dimension and coefficient: the DSMC's k -> 0 values against delta' with error bars, Table I and the
    first-Sonine value without the delta' expansion (for the heat mode at each point), and the elastic limits
    (first Sonine: the paper's eta0, kappa0; exact Boltzmann); with LIGGGHTS rows, a panel of them beside
    the DSMC at the same k lambda."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    limits = table[(table["k_lambda"] == 0) & (table["method"] == "DSMC")]
    dims = [int(dim) for dim in sorted(limits["dimension"].unique(), reverse=True)]
    present = {dim: set(limits.loc[limits["dimension"] == dim, "coefficient"]) for dim in dims}
    names = {dim: [name for name in _LABELS if name in present[dim]] for dim in dims}
    has_dem = (table["method"] == "LIGGGHTS").any()  # the LIGGGHTS shear wave runs in 3D only
    columns = min(3, max([len(n) for n in names.values()] + [has_dem]))
    rows_of = {dim: -(-len(names[dim]) // columns) for dim in dims}  # each dimension starts a row
    rows = sum(rows_of.values()) + has_dem
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.6 * rows), squeeze=False)
    used, first_row = [], 0
    for dim in dims:
        for i, name in enumerate(names[dim]):
            ax = axes[first_row + i // columns, i % columns]
            _plot_limits(ax, limits[limits["dimension"] == dim], name, dim)
            used.append(ax)
        first_row += rows_of[dim]
    if has_dem:
        _plot_dem(axes[-1, 0], table, 3)
        used.append(axes[-1, 0])
    for ax in axes.ravel():
        if ax not in used:
            ax.set_visible(False)
    for ax in used:
        ax.set_xlabel(r"$\delta'(t)$")
        ax.legend(fontsize=6)
    fig.suptitle("Transport coefficients against Table I", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
