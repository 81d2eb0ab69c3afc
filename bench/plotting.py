"""What every benchmark plot does alike: matplotlib without a display, labelled log grids, and
saving into the docs folder."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "tests", "tools"))
from hooke_tools import need  # noqa: E402

matplotlib = need("matplotlib")
matplotlib.use("Agg")
plt = need("matplotlib.pyplot")  # re-exported for the benchmarks


def style(ax, xlabel, ylabel, legend_size=8):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=legend_size)


def save(fig, folder, name, top=1.0):
    """`top`: the fraction of the figure's height the panels may fill (a figure legend above)."""
    fig.tight_layout(rect=(0, 0, 1, top))
    fig.savefig(os.path.join(folder, name), dpi=110)
    plt.close(fig)
