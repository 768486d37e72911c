"""One look for every figure. Import this before pyplot anywhere: it selects the Agg backend."""
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402,F401  (style.matplotlib.ticker for the scripts)

DPI = 130
SIZE = (6.4, 4.4)
WIDE = (9.6, 4.4)

plt.rcParams.update({
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "font.size": 10,
    "axes.titlesize": 10.5,
    "axes.labelsize": 10,
    "legend.fontsize": 8.5,
    "legend.framealpha": 0.9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "lines.linewidth": 1.4,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "savefig.bbox": "tight",
})

# Colour-blind-safe cycle (Okabe & Ito), in a fixed order so a slice or case keeps its colour.
COLORS = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442", "#000000"]
plt.rcParams["axes.prop_cycle"] = matplotlib.cycler(color=COLORS)
REGRESSION = "#D00000"


def color(k):
    return COLORS[k % len(COLORS)]


def figure(size=SIZE, **kw):
    return plt.subplots(figsize=size, **kw)


def save(fig, path):
    """Write fig as PNG at path (folders made) and close it; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def log_labels(ax):
    """Label the 2 and 5 minor ticks of log axes spanning under two decades, where matplotlib
    would otherwise leave one or no number on the axis."""
    for axis in (ax.xaxis, ax.yaxis):
        if axis.get_scale() == "log":
            axis.set_minor_formatter(matplotlib.ticker.LogFormatterSciNotation(
                labelOnlyBase=False, minor_thresholds=(2, 0.5)))
