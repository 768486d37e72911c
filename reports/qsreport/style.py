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
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    return path


def log_labels(ax):
    """Plain numbers (0.002, 5, 20) on log axes spanning under two decades, with the 2 and 5
    minor ticks labelled, where matplotlib would leave one power of ten or write 6x10^0."""
    import math

    def minor(v, _):
        m = v / 10 ** math.floor(math.log10(v)) if v > 0 else 0
        return f"{v:g}" if round(m) in (2, 5) else ""

    for axis in (ax.xaxis, ax.yaxis):
        if axis.get_scale() != "log":
            continue
        lo, hi = sorted(axis.get_view_interval())
        if lo > 0 and hi / lo < 100:
            axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
            axis.set_minor_formatter(matplotlib.ticker.FuncFormatter(minor))
