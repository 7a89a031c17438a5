"""The instability study's figures: one panel per box, the measured growth against the theories'; and each box's
coarse-grained flow at the mode's peak and at the end."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.interpolate import interp1d  # noqa: E402

from .flow_field import mode_and_rest, snapshot  # noqa: E402

__all__ = ["plot_growth", "plot_flow"]

_THEORY = {"table_I": ("Table I", "C1"), "first_sonine": ("first Sonine", "C2")}


def plot_growth(growth, summary, path):
    """G against the scaled time tau (the DEM's band, each theory along its own cooling (solid) and with its
    viscosity along the measured T (dashed)), t* of each viscoelastic theory marked."""
    boxes = list(summary["box"])
    columns = min(3, len(boxes))
    rows = -(-len(boxes) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(4.4 * columns, 3.4 * rows), squeeze=False)
    for ax, row in zip(axes.ravel(), summary.itertuples(), strict=False):
        table = growth[growth["box"] == row.box]
        tau = table["tau"].to_numpy()
        g, err = table["growth"].to_numpy(), table["growth_err"].to_numpy()
        ax.fill_between(tau, g - err, g + err, color="0.6", alpha=0.6, lw=0, label="LIGGGHTS (1 s.e.)")
        at_time = interp1d(table["t_over_tauc0"], tau, bounds_error=False, fill_value=np.nan)
        for name, (label, colour) in _THEORY.items():
            if f"growth_{name}" not in table or table[f"growth_{name}"].isna().all():
                continue  # a constant restitution has no Table I (and the study's table its column for others)
            ax.plot(tau, table[f"growth_{name}"], color=colour, lw=1.2, label=label)
            ax.plot(tau, table[f"growth_{name}_along"], color=colour, lw=1.0, ls="--")
            t_star = getattr(row, f"t_star_{name}")
            if np.isfinite(t_star) and t_star <= table["t_over_tauc0"].iloc[-1]:
                ax.axvline(at_time(t_star), color=colour, lw=0.8, ls=":")
        viscoelastic = row.law == "viscoelastic"
        size = f"{row.size_table_I:.3g} L_c(0) (Table I)" if viscoelastic else f"{row.size_first_sonine:.3g} L_c"
        ax.set_title(f"{row.box}: L = {size}, N = {row.particles}", fontsize=8)
        ax.set_xlabel(r"scaled time $\tau$ (collisions / those at $T_0$)")
        ax.set_ylabel(r"$G = \langle A\rangle / (U\sqrt{T/T_0})$ from $t = 5\,\tau_c(0)$")
        ax.legend(fontsize=6)
    for ax in axes.ravel()[len(boxes) :]:
        ax.set_visible(False)
    fig.suptitle("The seeded shear mode of boxes above the critical size", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _flow_panel(ax, snap, T_over_T0, title):
    """One snapshot: u_y / v_T(t) in colour, the in-plane flow (u_x, u_y) as arrows, x along the mode."""
    bins = int(snap["ix"].max()) + 1
    scale = np.sqrt(T_over_T0)
    grid = {c: np.full((bins, bins), np.nan) for c in ("ux", "uy")}
    for c in grid:
        grid[c][snap["iy"].to_numpy(), snap["ix"].to_numpy()] = snap[c].to_numpy() / scale  # rows: y
    centres = (np.arange(bins) + 0.5) / bins
    image = ax.imshow(grid["uy"], origin="lower", extent=(0, 1, 0, 1), cmap="RdBu_r", vmin=-0.6, vmax=0.6)
    ax.quiver(centres, centres, grid["ux"], grid["uy"], angles="xy", scale_units="xy", scale=2.5, width=0.006)
    ax.set_title(title, fontsize=7)
    ax.set_xlabel("x / L", fontsize=7)
    ax.set_ylabel("y / L", fontsize=7)
    ax.tick_params(labelsize=6)
    return image


def plot_flow(fields, runs, summary, path):
    """Each box's first seed: its coarse-grained flow (pencils along z) at the snapshots the summary's flow
    columns take (nearest the measured peak, and the last), over the thermal speed then."""
    boxes = list(summary.itertuples())
    fig, axes = plt.subplots(len(boxes), 2, figsize=(8.6, 3.5 * len(boxes)), squeeze=False, layout="constrained")
    for row, pair in zip(boxes, axes, strict=True):
        field, run = fields[row.box][0], runs[row.box][0]
        for ax, (when, t) in zip(pair, (("peak", row.flow_t_peak), ("end", row.flow_t_end)), strict=True):
            snap, at = snapshot(field, t)
            T = float(np.interp(at, run["t_over_tauc0"], run["T_over_T0"]))
            mode, rest = mode_and_rest(snap, T)
            title = (
                f"{row.box}, seed {int(run['seed'].iloc[0])}, {when}: t = {at:.0f} τc(0), T/T0 = {T:.3g}\n"
                f"seeded mode {mode:.2f}, rest {rest:.2f} (rms) v_T(t)"
            )
            image = _flow_panel(ax, snap, T, title)
        fig.colorbar(image, ax=pair.tolist(), shrink=0.8, label=r"$u_y / v_T(t)$")
    fig.suptitle("The coarse-grained flow (8 × 8 pencils along z) at the mode's peak and at the end", fontsize=9)
    fig.savefig(path, dpi=100)
    plt.close(fig)
