#!/usr/bin/python3
"""The critical gradient against column height (validation/quick_column_height.py's CSV): the
slice-line intersection against the classical value of the whole column, plotted against
1/layers with the fit gap = a + c/layers (a: an infinitely tall column), and the bulk band's own
comparison beside it.

    fig_column_height.py --validation validation/out --out reports/out [--fit-from 15]
"""
import argparse
from pathlib import Path

from qsreport import analysis, load, style
from qsreport.html import Section

REQUIRED = ("layers", "intersection_vs_classical")


def draw(validation_dir, out_dir, fit_from=15):
    sec = Section("Critical gradient against column height (quick_column_height)")
    try:
        t = load.read_csv(Path(validation_dir) / "quick_column_height.csv", required=REQUIRED)
    except load.MissingInput as e:
        sec.notes.append(f"column-height plot skipped (`make column-height` has not written its table): {e}")
        return sec
    layers = [int(n) for n in t["layers"]]
    gap = [100 * float(e) for e in t["intersection_vs_classical"]]
    fig, ax = style.figure(size=(6.4, 4.0))
    ax.axhspan(-1, 1, color="0.9", label="within 1 % of the classical value")
    ax.axhline(0, color="0.4", lw=0.7)
    xs = [1.0 / n for n in layers]
    ax.plot(xs, gap, "o", color=style.color(0), label="intersection vs classical $i_c$ of the column")
    if "bulk_band_vs_classical" in t and t["bulk_band_vs_classical"].dtype != object:  # empty where no band
        bb = [100 * float(v) for v in t["bulk_band_vs_classical"]]
        ax.plot(xs, bb, "s", mfc="none", color=style.color(1), label="bulk band: intersection vs its own classical")
    a, c, fitted = analysis.height_fit(layers, gap, fit_from)
    rows = [[n, g] for n, g in zip(layers, gap)]
    if a is not None:
        grid = [0.0, max(xs) * 1.05]
        ax.plot(grid, [a + c * x for x in grid], "--", color=style.color(0), lw=0.9,
                label=f"fit ({fit_from}+ layers): {a:+.2f} % {c:+.0f} % / layers")
        sec.tables.append(("fit gap = a + c / layers (%)", ["a (infinite column)", "c", "columns fitted"], [[a, c, fitted]]))
    for n, x, g in zip(layers, xs, gap):
        ax.annotate(f"{n}", (x, g), textcoords="offset points", xytext=(5, -10), fontsize=8)
    ax.set_xlim(left=0)
    ax.set_xlabel("1 / layers (FCC column, two grains per layer)")
    ax.set_ylabel("relative difference (%)")
    ax.set_title("Slice-line intersection against the classical $i_c$, by column height")
    ax.legend(loc="best", fontsize=8)
    png = style.save(fig, Path(out_dir) / "quick_column_height.png")
    sec.figures.append((png, "A homogeneous (FCC) column: the end layers carry less seepage force than the bulk, "
                             "so the intersection, which reads the bulk, differs from the whole column's classical "
                             "value by a term in 1/height that vanishes for a tall column."))
    sec.tables.append(("intersection / classical - 1 (%)", ["layers", "relative difference"], rows))
    return sec


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--validation", default="validation/out")
    ap.add_argument("--out", default="reports/out")
    ap.add_argument("--fit-from", type=int, default=15)
    a = ap.parse_args()
    draw(a.validation, a.out, a.fit_from).print_outputs()


if __name__ == "__main__":
    main()
