#!/usr/bin/python3
"""The critical gradient over an ensemble of packings (validation/quick_ensemble.py's CSV): the
slice-line intersection against the classical value per packing, one colour per sample.top (where
the sample is taken to end), read in the mean gradient (circles) and, where the CSV has them, in
the bulk band's own gradient (triangles) and as Terzaghi's bottom-slice zero crossing (squares);
the +-1 % band shaded and each series' mean dashed.

    fig_ensemble.py --validation validation/out --out reports/out
"""
import argparse
import statistics
from pathlib import Path

from qsreport import load, style
from qsreport.html import Section

REQUIRED = ("seed", "sample_top", "intersection_vs_classical")
LABEL = {"bulk_equivalent": "dL = bulk equivalent", "mean_surface": "dL = mean free surface",
         "highest_grain": "dL = top of the highest grain"}
# (column, marker, what it is): the intersection in the mean gradient, then the optional series.
SERIES = (("intersection_vs_classical", "o", "intersection"), ("band_vs_classical", "^", "intersection in the band's gradient"),
          ("terzaghi_vs_classical", "s", "bottom slice (Terzaghi)"))


def draw(validation_dir, out_dir, title_suffix="", stem="quick_ensemble"):
    """stem: the CSV's and the figure's name (quick_ensemble.py --tag T writes quick_ensemble_T)."""
    sec = Section(f"Critical gradient over packings ({stem})")
    try:
        t = load.read_csv(Path(validation_dir) / f"{stem}.csv", required=REQUIRED)
    except load.MissingInput as e:
        sec.notes.append(f"ensemble plot skipped (`make ensemble` has not written its table): {e}")
        return sec
    seeds = sorted({int(s) for s in t["seed"]})
    tops = [x for x in ("mean_surface", "highest_grain") if x in set(t["sample_top"])]
    tops += sorted(set(t["sample_top"]) - set(tops))
    fig, ax = style.figure(size=(6.4, 4.0))
    ax.axhspan(-1, 1, color="0.9", label="within 1 % of the classical value")
    ax.axhline(0, color="0.4", lw=0.7)
    rows = []
    for k, top in enumerate(tops):
        m = t["sample_top"] == top
        xs = [int(s) for s in t["seed"][m]]
        for col, marker, what in SERIES:
            if col not in t:
                continue
            ys = [100 * float(e) for e in t[col][m]]
            mean = statistics.mean(ys)
            sd = statistics.stdev(ys) if len(ys) > 1 else 0.0
            ls = "--" if marker == "o" else ":"
            ax.plot(xs, ys, marker, color=style.color(k), label=f"{LABEL.get(top, top)}: {what} (mean {mean:+.2f} %)")
            ax.axhline(mean, color=style.color(k), ls=ls, lw=0.9)
            rows.append([top, what, len(ys), mean, sd, sd / len(ys) ** 0.5, min(ys), max(ys)])
    ax.set_xticks(seeds)
    ax.set_xlabel("packing (grains.seed)")
    ax.set_ylabel("detector / classical $i_c$ - 1 (%)")
    ax.set_title("Critical gradient over packings" + title_suffix)
    ax.legend(loc="best", fontsize=8)
    png = style.save(fig, Path(out_dir) / f"{stem}.png")
    sec.figures.append((png, "The slice-line intersection against Terzaghi's classical i_c, one deposited "
                             "packing per seed: the systematic offset depends on where dL ends, the spread "
                             "is the sample-to-sample scatter."))
    sec.tables.append(("detector / classical - 1 (%)", ["sample.top", "detector", "packings", "mean", "sd", "SE", "min", "max"], rows))
    return sec


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--validation", default="validation/out")
    ap.add_argument("--out", default="reports/out")
    a = ap.parse_args()
    draw(a.validation, a.out).print_outputs()


if __name__ == "__main__":
    main()
