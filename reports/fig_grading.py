#!/usr/bin/python3
"""Fig. 4b of the paper: grading curve of the generated sample (cumulative volume fraction
passing against diameter, from spheres.csv) against the target beta law of the reduced
diameter, with d_min, d_max, a, b read from the run's scene.

    fig_grading.py --run out/<name> [--out reports/out]
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from qsreport import analysis, load, style
from qsreport.html import Section

plt = style.plt


def draw(run_dir, result, out_dir):
    run_dir, out_dir = Path(run_dir), Path(out_dir)
    name = result.get("name", run_dir.name)
    sec = Section(f"Grading curve (Fig. 4b): {name}")
    try:
        sp = load.read_csv(run_dir / "spheres.csv", required=("d",))
    except load.MissingInput as e:
        sec.notes.append(f"grading curve skipped: {e}")
        return sec
    law = None
    try:
        law = load.size_distribution(load.read_scene(load.resolve_scene(result, run_dir)))
    except load.MissingInput as e:
        sec.notes.append(f"target beta law not drawn: {e}")

    d, F = analysis.grading_curve(sp["d"])
    fig, ax = style.figure()
    mm = 1e3
    # a grain passes its own sieve: the curve jumps at each diameter, from 0 below the smallest
    ax.step(np.concatenate([[d[0]], d]) * mm, np.concatenate([[0.0], F]) * 100, where="post",
            color=style.color(0), lw=1.6, label=f"generated sample ({len(d)} grains)")
    if law:
        lo, hi = law["d_min"], law["d_max"]
        dd = np.linspace(lo, hi, 300)
        ax.plot(dd * mm, analysis.beta_cdf(dd, lo, hi, law["a"], law["b"]) * 100, "--",
                color=style.color(3), lw=1.6,
                label=f"target: beta CDF, a = {law['a']:g}, b = {law['b']:g}")
        ax.set_xlim(lo * mm - 0.05 * (hi - lo) * mm, hi * mm + 0.05 * (hi - lo) * mm)
        ks = analysis.ks_distance(sp["d"], law)
        sec.tables.append(("Grading against the target", ["quantity", "value"], [
            ["scene table", law["key"]], ["d_min (mm)", lo * mm], ["d_max (mm)", hi * mm],
            ["beta a", law["a"]], ["beta b", law["b"]], ["grains", len(d)],
            ["largest gap |F_sample - F_target| (volume fraction)", ks]]))
    ax.set_xlabel("grain diameter d (mm)")
    ax.set_ylabel("cumulative volume passing (%)")
    ax.set_ylim(0, 102)
    ax.set_title(f"Grading curve of the deposited sample ({name})")
    ax.legend(loc="upper left")
    png = style.save(fig, out_dir / f"{name}_grading.png")
    sec.figures.append((png, "cumulative volume fraction of grains smaller than d (step) and the "
                             "target cumulative beta law of the reduced diameter (d - d_min)/(d_max - d_min)."))
    return sec


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", required=True, help="run folder with result.json and spheres.csv")
    p.add_argument("--out", default="reports/out")
    a = p.parse_args(argv)
    result = load.read_json(Path(a.run) / "result.json")
    sec = draw(a.run, result, a.out)
    for n in sec.notes:
        print("note:", n, file=sys.stderr)
    for f, _ in sec.figures:
        print(f)


if __name__ == "__main__":
    main()
