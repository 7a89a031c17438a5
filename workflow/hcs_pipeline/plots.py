"""Figures of the report (matplotlib, Agg backend)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

__all__ = ["plot_case", "plot_restitution"]

_STYLE = {"numerical": dict(color="k", ls="-", label="ODE (numerical)"),
          "adiabatic": dict(color="C0", ls="--", label="adiabatic"),
          "linear": dict(color="C3", ls="-.", label="linear theory")}


def plot_case(ensemble, theory, title, short_window, path):
    """T/T0 and a2 against t/tau_c(0) on a short and a long time scale, as in the paper's Figs. 1-4."""
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
    s = ensemble["t_over_tauc0"]
    for col, (lo, hi) in enumerate([(0, short_window), (0, float(s.iloc[-1]))]):
        sel = (s >= lo) & (s <= hi)
        for row, (q, ylabel) in enumerate([("T_over_T0", "T / T0"), ("a2", "a2")]):
            ax = axes[row, col]
            ax.errorbar(s[sel], ensemble[q][sel], yerr=ensemble[f"{q}_err"][sel], fmt="o", ms=2.5,
                        color="0.45", elinewidth=0.8, label=f"LIGGGHTS ({int(ensemble['n_seeds'].iloc[0])} seeds)")
            ts = theory["t_over_tauc0"]
            tsel = (ts >= lo) & (ts <= hi)
            for variant, style in _STYLE.items():
                if f"{q}_{variant}" in theory:
                    ax.plot(ts[tsel], theory[f"{q}_{variant}"][tsel], lw=1.4, **style)
            ax.set_xlabel("t / tau_c(0)")
            ax.set_ylabel(ylabel)
            if q == "T_over_T0" and col == 1:
                ax.set_yscale("log")
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_restitution(df, path):
    """epsilon(g): LIGGGHTS points, exact force-law curve, second-order series; and their relative gaps."""
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True, constrained_layout=True,
                                  gridspec_kw={"height_ratios": [2, 1]})
    g = df["g"].to_numpy()
    ax.plot(g, df["eps_exact"], "k-", label="exact (force law integrated)")
    ax.plot(g, df["eps_series"], "C0--", label="second-order series, Eq. (1)")
    ax.plot(g, df["eps_liggghts"], "o", color="C3", ms=5, label="LIGGGHTS hertz/stiffness")
    ax.set_xscale("log")
    ax.set_ylabel("restitution coefficient")
    ax.legend()
    ax.grid(alpha=0.3)
    ax2.plot(g, np.abs(df["rel_err"]), "o", color="C3", label="|LIGGGHTS / exact - 1|")
    ax2.plot(g, np.abs(df["eps_series"] / df["eps_exact"] - 1), "C0--", label="|series / exact - 1|")
    ax2.set_yscale("log")
    ax2.set_xlabel("normal impact speed g [m/s]")
    ax2.set_ylabel("relative difference")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.savefig(path, dpi=110)
    plt.close(fig)
