"""gdf.plots: the project's figures from a case's records."""
import os

from . import case as gcase
from . import records


def plot_qi(case, png):
    """Q_i(t) with the steady window, steady Q and the analytical Q; the
    title describes the silo from system/siloParameters.  Returns 0, or an
    error message (for sys.exit) when the case has no record."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    d = records.read_flow(case)
    if d is None:
        return "plotQi: no %s/postProcessing/%s/<time>/orificeMassFlow.dat" \
            % (case, records.NAME)
    steady = records.read_steady(case) or {}
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(d[:, 0], 1e3 * d[:, 1], lw=1, label="$Q_i(t)$ simulated")
    if steady.get("found") == "yes":
        t0, t1, Q = (steady[k] for k in ("tStart", "tEnd", "Q"))
        ax.axvspan(t0, t1, color="0.9", label="steady window")
        ax.hlines(1e3 * Q, t0, t1, colors="C0", linestyles="--",
                  label="steady Q = %.1f g/s" % (1e3 * Q))
    if "QModel" in steady:
        Qm = steady["QModel"]
        ax.axhline(1e3 * Qm, color="C3", ls=":",
                   label="analytical (Eq. 23) = %.1f g/s" % (1e3 * Qm))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("$Q_i$ [g/s]")
    ax.set_ylim(bottom=0)
    title = gcase.describe(gcase.read_parameters(case)) or \
        os.path.basename(os.path.abspath(case))
    ax.set_title(title.replace("Q_air", "Q$_{air}$"), fontsize=9)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("plotQi: wrote %s" % png)
    return 0


def finish_q_plot(fig, ax, xlabel, title, png):
    """The common end of the Q plots of bin/siloSweep and bin/siloMeshStudy:
    labels, grid, legend, title; writes png (120 dpi) and says so."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel("Q [g/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)

