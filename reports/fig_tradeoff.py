#!/usr/bin/python3
"""Speed-accuracy plot from validation/out/tradeoff.csv: error against wall time on log-log
axes, one panel per case, the Pareto front (no other setting is both faster and more accurate)
highlighted and labelled with its settings.

    fig_tradeoff.py --validation validation/out [--out reports/out]
"""
import argparse
import re
import sys
from pathlib import Path

import numpy as np

from qsreport import analysis, load, style
from qsreport.html import Section

plt = style.plt
REQUIRED = ("case", "setting", "error", "wall_time_s")


def draw(validation_dir, out_dir):
    sec = Section("Speed against accuracy (trade-off sweep)")
    try:
        t = load.read_csv(Path(validation_dir) / "tradeoff.csv", required=REQUIRED)
    except load.MissingInput as e:
        sec.notes.append(f"trade-off plot skipped (the sweep has not written its table yet?): {e}")
        return sec
    group = "collision" if "collision" in t else None
    if group and "solid_boundary" in t:  # the solid boundary matters as much as the collision
        short = {"halfway_bounce_back": "halfway"}
        t["scheme"] = np.array([f"{short.get(str(s), str(s))}/{c}" for s, c in zip(t["solid_boundary"], t["collision"])],
                               dtype=object)
        group = "scheme"
    for case in sorted(set(t["case"])):
        m = (t["case"] == case) & (np.abs(t["error"]) > 0) & (t["wall_time_s"] > 0)
        if m.sum() == 0:
            sec.notes.append(f"{case}: no point with positive error and wall time")
            continue
        err, wt, setting = np.abs(t["error"][m]), t["wall_time_s"][m], t["setting"][m]
        grp = t[group][m] if group else np.array(["all"] * m.sum(), dtype=object)
        prec = t["precision"][m] if "precision" in t else None
        front = analysis.pareto_front(wt, err)
        fig, ax = style.figure(size=(8.6, 4.8))
        for k, g in enumerate(sorted(set(grp))):
            for pk, pv in enumerate(sorted(set(prec)) if prec is not None else [None]):
                sel = (grp == g) & ((prec == pv) if prec is not None else True)
                if not np.any(sel):
                    continue
                ax.loglog(wt[sel], err[sel], "os^D"[pk % 4], color=style.color(k), ms=6,
                          mfc=style.color(k) if pv in (None, "double") else "none",
                          label=f"{g}" + (f", {pv}" if pv is not None else ""))
        ax.loglog(wt[front], err[front], "-", color="k", lw=1.4, zorder=0, label="Pareto front")
        for level in (0.01, 0.05):  # the accuracy levels the presets are chosen for
            ax.axhline(level, color="0.5", ls="--", lw=0.8, zorder=0)
            ax.annotate(f"{100 * level:g} %", (1, level), xycoords=("axes fraction", "data"), xytext=(-2, 2),
                        textcoords="offset points", ha="right", fontsize=7, color="0.4")
        for j in front:
            ax.annotate(str(setting[j]), (wt[j], err[j]), textcoords="offset points", xytext=(5, 4), fontsize=7)
        style.log_labels(ax)
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel("|relative error| (–)")
        ax.set_title(f"Speed against accuracy: {case}")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
                  title=(group or "") + (" / precision" if prec is not None else ""))
        safe = re.sub(r"[^A-Za-z0-9_.-]", "_", str(case))
        sec.figures.append((style.save(fig, Path(out_dir) / f"tradeoff_{safe}.png"),
                            "filled: double, hollow: other precisions (if given); colour: solid boundary / "
                            "collision; black line: the settings no other setting beats in both wall time and "
                            "error; dashed: the 1 % and 5 % accuracy levels."))
        cols = [c for c in ("setting", "collision", "tau", "precision", "nodes_per_diameter", "error",
                            "wall_time_s", "memory_mib", "mlups") if c in t]
        idx = np.flatnonzero(m)
        sec.tables.append((f"Pareto front: {case}", cols,
                           [[_py(t[c][idx[j]]) for c in cols] for j in front]))
    return sec


def _py(v):
    return v.item() if hasattr(v, "item") else v


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--validation", default="validation/out")
    p.add_argument("--out", default="reports/out")
    a = p.parse_args(argv)
    sec = draw(a.validation, a.out)
    for n in sec.notes:
        print("note:", n, file=sys.stderr)
    for f, _ in sec.figures:
        print(f)


if __name__ == "__main__":
    main()
