#!/usr/bin/python3
"""Fig. 6 of the paper: normalized vertical intergranular stress per slice against the
hydraulic gradient, the fitted lines, their intersection (i_c by the paper's method) and the
classical i_c.

The intersection is recomputed here from stress.csv, independently of the solver: for each
slice a least-squares line through its first points_used points (lowest i; points_used from
result.json's slice_fits), then the point (i*, y*) minimizing sum_k (a_k + b_k i* - y*)^2.
It is compared with result.json's critical_gradient.

    fig_stress.py --run out/<name> [--out reports/out]
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from qsreport import analysis, load, style
from qsreport.html import Section

plt = style.plt

AGREE_REL = 1e-6  # both sides solve the same least squares in double precision


def compute(run_dir, result):
    """(fits, (i*, y*) or None) from stress.csv and result.json's points_used."""
    s = load.read_csv(Path(run_dir) / "stress.csv", required=("i", "slice", "z_min", "z_max", "sigma_zz_normalized"))
    return analysis.fit_slices(s, result.get("slice_fits"))


def draw(run_dir, result, out_dir):
    run_dir, out_dir = Path(run_dir), Path(out_dir)
    name = result.get("name", run_dir.name)
    sec = Section(f"Intergranular stress per slice (Fig. 6): {name}")
    try:
        fits, inter = compute(run_dir, result)
    except (load.MissingInput, ValueError) as e:
        sec.notes.append(f"stress figure skipped: {e}")
        return sec
    if any(f["fallback"] for f in fits):
        sec.notes.append("result.json gives no points_used for some slices: their fit uses the leading "
                         "points above 10 % of the slice's stress at i = 0")
    ic = result.get("critical_gradient_analytic")
    ic_solver = result.get("critical_gradient")
    mm = 1e3
    fig, ax = style.figure(size=(6.8, 4.8))
    i_end = max(f["i"].max() for f in fits)
    for k, f in enumerate(fits):
        c = style.color(k)
        m = f["mask"]
        ax.plot(f["i"][m], f["y"][m], "o", color=c, ms=4,
                label=f"slice {f['slice']}: z = {f['z_min'] * mm:.2f}–{f['z_max'] * mm:.2f} mm")
        ax.plot(f["i"][~m], f["y"][~m], "o", mfc="none", color=c, ms=4, alpha=0.7)
        x_line = np.array([0.0, inter[0] if inter else f["i"][m].max()]) * np.array([1.0, 1.06])
        ax.plot(x_line, f["intercept"] + f["slope"] * x_line, "-", color=c, lw=1.0, alpha=0.9)
    if inter:
        ax.plot([inter[0]], [inter[1]], "*", color="k", mec="w", mew=0.8, ms=13, zorder=6,
                label=rf"intersection of the lines: $i_c$ = {inter[0]:.3f}")
    if ic:
        ax.axvline(ic, color="k", ls="--", lw=1.1, label=rf"classical $i_c = (\rho_s-\rho_w)(1-n)/\rho_w$ = {ic:.3f}")
    ax.axhline(0.0, color="0.4", lw=0.6)
    ax.plot([], [], "o", mfc="none", color="0.4", ms=4, label="not fitted (grains moving or not settled)")
    ax.set_xlim(0, i_end * 1.02)
    ax.set_xlabel(r"hydraulic gradient $i = \Delta p\,/\,(\gamma_w \Delta L)$ (–)")
    ax.set_ylabel(r"$\sigma_{zz}\,/\,\sigma_{zz}$(bottom slice, $i = 0$) (–)")
    ax.set_title(f"Normalized vertical intergranular stress per slice ({name})")
    ax.legend(loc="upper right")
    png = style.save(fig, out_dir / f"{name}_stress.png")
    sec.figures.append((png, "filled: points used for each slice's least-squares line; hollow: the rest "
                             "(after boiling onset); star: the point nearest all lines in least squares; "
                             "dashed: classical i_c from the lattice porosity."))

    rel = None
    if inter and ic_solver:
        rel = abs(inter[0] - ic_solver) / abs(ic_solver)
        if rel > AGREE_REL:
            sec.flags.append(f"intersection recomputed from stress.csv ({inter[0]:.7g}) differs from "
                             f"result.json critical_gradient ({ic_solver:.7g}) by {rel:.2g} relative")
    sec.tables.append(("Critical gradient", ["quantity", "value"], [
        ["i_c, intersection (this report, from stress.csv)", inter[0] if inter else None],
        ["i_c, intersection (result.json critical_gradient)", ic_solver],
        ["relative difference", rel],
        ["intersection value y*", inter[1] if inter else None],
        ["i_c, classical (lattice porosity)", ic],
        ["i_c, classical (geometric porosity)", result.get("critical_gradient_analytic_geometric")],
        ["i_c, mean zero crossing", result.get("critical_gradient_zero_crossing")],
        ["i_c, grain motion", result.get("critical_gradient_motion")],
        ["spread of i_c", result.get("critical_gradient_spread")],
        ["porosity: lattice / geometric",
         f"{load_fmt(result.get('porosity_lattice'))} / {load_fmt(result.get('porosity_geometric'))}"]]))
    given = {int(g["slice"]): g for g in result.get("slice_fits") or [] if "slice" in g}
    rows = []
    for f in fits:
        g = given.get(f["slice"], {})
        rows.append([f["slice"], f"{f['z_min'] * mm:.3f}–{f['z_max'] * mm:.3f}", f["points_used"],
                     f["slope"], g.get("slope"), f["intercept"], g.get("intercept"),
                     -f["intercept"] / f["slope"] if f["slope"] else None, g.get("zero_crossing")])
    sec.tables.append(("Slice fits (report / result.json)",
                       ["slice", "z (mm)", "points used", "slope", "slope (json)", "intercept",
                        "intercept (json)", "zero crossing", "zero crossing (json)"], rows))
    return sec


def load_fmt(v):
    return f"{v:.4g}" if isinstance(v, (int, float)) else "–"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", required=True, help="quick_condition run folder (result.json, stress.csv)")
    p.add_argument("--out", default="reports/out")
    a = p.parse_args(argv)
    sec = draw(a.run, load.read_json(Path(a.run) / "result.json"), a.out)
    for n in sec.notes + sec.flags:
        print("note:", n, file=sys.stderr)
    for f, _ in sec.figures:
        print(f)


if __name__ == "__main__":
    main()
