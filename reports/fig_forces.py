#!/usr/bin/python3
"""Fig. 5 of the paper: vertical hydrodynamic force on each grain over its submerged weight
against the hydraulic gradient, with the total over the sample's submerged weight.

forces.csv holds the forces at result.json's reference_gradient; the solver checks that forces
are proportional to i (linearity_deviation), so at gradient i the ratio is
fz_over_weight * i / reference_gradient.

    fig_forces.py --run out/<name> [--out reports/out] [--grains 16]
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from qsreport import analysis, load, style
from qsreport.html import Section

plt = style.plt


def gradient_range(run_dir, result):
    try:
        s = load.read_csv(Path(run_dir) / "stress.csv", required=("i",))
        return float(np.max(s["i"]))
    except load.MissingInput:
        return 1.5 * float(result.get("critical_gradient_analytic") or result.get("critical_gradient") or 1.0)


def draw(run_dir, result, out_dir, n_grains=16):
    run_dir, out_dir = Path(run_dir), Path(out_dir)
    name = result.get("name", run_dir.name)
    sec = Section(f"Hydrodynamic forces (Fig. 5): {name}")
    i_ref = result.get("reference_gradient")
    try:
        f = load.read_csv(run_dir / "forces.csv", required=("d", "fz", "fz_over_weight"))
    except load.MissingInput as e:
        sec.notes.append(f"force figure skipped: {e}")
        return sec
    if not i_ref or i_ref <= 0:
        sec.notes.append("force figure skipped: result.json has no positive reference_gradient")
        return sec
    r = f["fz_over_weight"]
    total = analysis.total_over_weight(r, f["d"])  # at i_ref
    i_cross = i_ref / total if total > 0 else None
    i_max = gradient_range(run_dir, result)
    i = np.linspace(0.0, i_max, 2)

    fig, ax = style.figure()
    # a spread of grains: evenly spaced ranks of the force ratio, smallest to largest
    pick = np.argsort(r)[np.unique(np.linspace(0, len(r) - 1, min(n_grains, len(r))).round().astype(int))]
    for k, j in enumerate(pick):
        ax.plot(i, r[j] * i / i_ref, color="0.55", lw=0.7, alpha=0.8,
                label=f"single grains ({len(pick)} of {len(r)})" if k == 0 else None)
    ax.plot(i, total * i / i_ref, color="k", lw=2.6, label=r"whole sample: $\Sigma F_z\,/\,\Sigma W'$")
    ax.axhline(1.0, color=style.color(3), ls=":", lw=1.2)
    ic = result.get("critical_gradient_analytic")
    if ic:
        ax.axvline(ic, color=style.color(2), ls="--", lw=1.2,
                   label=rf"classical $i_c = (\rho_s-\rho_w)(1-n)/\rho_w$ = {ic:.3f}")
    if i_cross:
        ax.plot([i_cross], [1.0], "o", color=style.color(3), ms=7, zorder=5,
                label=rf"$\Sigma F_z = \Sigma W'$ at $i$ = {i_cross:.3f}")
    ax.set_xlim(0, i_max)
    ax.set_ylim(0, None)
    ax.set_xlabel(r"hydraulic gradient $i = \Delta p\,/\,(\gamma_w \Delta L)$ (–)")
    ax.set_ylabel(r"vertical force / submerged weight $F_z/W'$ (–)")
    ax.set_title(rf"Hydrodynamic force on grains, $W' = (\rho_s-\rho_w)\,V g$ ({name})")
    ax.legend(loc="upper left")
    png = style.save(fig, out_dir / f"{name}_forces.png")
    sec.figures.append((png, f"forces at i_ref = {i_ref:g} scaled linearly in i (linearity deviation "
                             f"{fmt_lin(result)}); thin: a spread of single grains; thick: total over the "
                             "sample's submerged weight, which reaches 1 at the quick condition."))
    sec.tables.append(("Forces", ["quantity", "value"], [
        ["reference gradient i_ref", i_ref], ["grains", len(r)],
        ["ΣF_z / ΣW′ at i_ref", total], ["gradient where ΣF_z = ΣW′", i_cross],
        ["classical i_c (lattice porosity)", ic],
        ["per-grain F_z/W′ at i_ref: min / median / max",
         f"{r.min():.3g} / {np.median(r):.3g} / {r.max():.3g}"]]))
    return sec


def fmt_lin(result):
    ld = result.get("linearity_deviation") or {}
    if not isinstance(ld, dict) or not ld:
        return "not reported"
    return ", ".join(f"{k} {v:.2g}" for k, v in ld.items() if isinstance(v, (int, float)))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", required=True, help="quick_condition run folder (result.json, forces.csv)")
    p.add_argument("--out", default="reports/out")
    p.add_argument("--grains", type=int, default=16, help="how many single grains to draw")
    a = p.parse_args(argv)
    sec = draw(a.run, load.read_json(Path(a.run) / "result.json"), a.out, a.grains)
    for n in sec.notes:
        print("note:", n, file=sys.stderr)
    for f, _ in sec.figures:
        print(f)


if __name__ == "__main__":
    main()
