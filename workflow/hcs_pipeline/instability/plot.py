"""The instability study's figure: one panel per box, the measured growth against the theories'."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.interpolate import interp1d  # noqa: E402

__all__ = ["plot_growth"]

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
