#!/usr/bin/python3
"""Validation figures: the summary against tolerances, grid convergence (log-log error against
nodes per diameter with the observed order), channel profiles against the exact solution and
OpenFOAM, sphere-array drag against Zick & Homsy (1982), and YADE against quicksand packings
and forces. Each part is skipped with a note when its input is missing.

    fig_validation.py --validation validation/out [--runs out] [--out reports/out]
        [--zick-homsy reference_cases/literature/zick-homsy-1982-simple-cubic.csv]
        [--openfoam reference_cases/openfoam/poiseuille/profile.csv] [--yade reference_cases/yade]
"""
import argparse
import json
import re
import sys
from pathlib import Path

import numpy as np

from qsreport import analysis, load, style
from qsreport.html import Section

plt = style.plt
ZH_NAME = "zick-homsy-1982-simple-cubic.csv"


# ---- summary ------------------------------------------------------------------------------

def summary(validation_dir, out_dir):
    sec = Section("Validation summary")
    try:
        s = load.read_json(Path(validation_dir) / "summary.json")
    except load.MissingInput as e:
        sec.notes.append(f"no validation summary: {e}")
        return sec, None
    cases = s.get("cases") or []
    sec.intro = (f"commit {s.get('commit', '?')}, {s.get('date', '?')}, machine {s.get('machine', '?')}, "
                 f"mode {s.get('mode', '?')}: {sum(bool(c.get('pass')) for c in cases)} of {len(cases)} pass.")
    rows = []
    for c in cases:
        ok = bool(c.get("pass"))
        rows.append([c.get("case"), c.get("metric"), c.get("value"), c.get("reference"), c.get("error"),
                     c.get("tolerance"), ("pass" if ok else "FAIL", "pass" if ok else "fail"),
                     c.get("wall_time_s"), c.get("reference_source"), c.get("why")])
        if not ok:
            sec.flags.append(f"{c.get('case')} / {c.get('metric')}: error {c.get('error')} over tolerance {c.get('tolerance')}")
    sec.tables.append(("Cases", ["case", "metric", "value", "reference", "error", "tolerance", "result",
                                 "wall time (s)", "reference source", "why this tolerance"], rows))
    usable = [c for c in cases if isinstance(c.get("error"), (int, float)) and c.get("tolerance")]
    if usable:
        fig, ax = style.figure(size=(6.8, 0.9 + 0.32 * len(usable)))
        ratio = [abs(c["error"]) / c["tolerance"] for c in usable]
        y = np.arange(len(usable))[::-1]
        ax.barh(y, ratio, color=[style.color(2) if c.get("pass") else style.REGRESSION for c in usable])
        ax.axvline(1.0, color="k", ls="--", lw=1, label="tolerance")
        ax.set_yticks(y, [f"{c['case']} ({c['metric']})" for c in usable])
        ax.set_xlabel("|error| / tolerance (–)")
        ax.set_xlim(0, max(1.15, max(ratio) * 1.1))
        ax.set_title("Validation cases: error as a fraction of the tolerance")
        ax.legend(loc="lower right")
        sec.figures.append((style.save(fig, Path(out_dir) / "validation_summary.png"),
                            "each case's error over its tolerance; red bars fail."))
    return sec, s


# ---- scheme verdicts and the mutation table -------------------------------------------------

def schemes(validation_dir, s):
    """One row per solid boundary the scheme matrix ran (summary.json['schemes']), and the
    mutation table (validation/out/mutants/mutation_table.json, make validate) when present."""
    sec = Section("Scheme verdicts")
    verdicts = (s or {}).get("schemes") or {}
    if not verdicts:
        sec.notes.append("no scheme verdicts in the summary (the matrix cases did not run)")
    rows = []
    for name, v in verdicts.items():
        ok = v.get("verdict") == "pass"
        orders = ", ".join(f"{k} {x:.2f}" if isinstance(x, (int, float)) else f"{k} -" for k, x in v.get("orders", {}).items())
        rows.append([name, v.get("claimed_order"), ("pass" if ok else "FAIL", "pass" if ok else "fail"),
                     f"{v.get('checks', 0) - len(v.get('failed', []))}/{v.get('checks', 0)}", orders,
                     "; ".join(v.get("failed", [])) or "-", "; ".join(v.get("flags", [])) or "-"])
        if not ok:
            sec.flags.append(f"scheme {name} fails: {', '.join(v.get('failed', []))}")
    if rows:
        sec.intro = ("Every solid boundary through the scheme matrix (validation/scheme_* cases) at its card's tau, "
                     "gated by the order it claims.")
        sec.tables.append(("Verdicts", ["scheme", "claimed order", "verdict", "checks passed", "observed orders",
                                        "failed", "flags"], rows))
    mt = Path(validation_dir) / "mutants" / "mutation_table.json"
    if mt.exists():
        m = json.loads(mt.read_text())
        mrows = [[r["mutant"], r["what"], ("caught" if r["caught"] else "MISSED", "pass" if r["caught"] else "fail"),
                  ", ".join(r["caught_by"]) or "-", "passes" if r["control_passes"] else "FAILS"] for r in m]
        for r in m:
            if not r["caught"]:
                sec.flags.append(f"planted defect {r['mutant']} not caught")
        sec.tables.append(("Planted defects (tests/mutants)", ["mutant", "defect", "result", "caught by", "control"], mrows))
    else:
        sec.notes.append(f"no mutation table at {mt} (make validate writes it)")
    return sec


# ---- convergence --------------------------------------------------------------------------

def convergence(validation_dir, out_dir):
    sec = Section("Grid convergence")
    try:
        c = load.read_csv(Path(validation_dir) / "convergence.csv",
                          required=("case", "scheme", "nodes_per_diameter", "error"))
    except load.MissingInput as e:
        sec.notes.append(f"convergence plot skipped: {e}")
        return sec
    # One panel per case, one colour and marker per scheme, with first- and second-order guides:
    # a single crowded panel repeated colours across cases and hid points under its legend.
    plt = style.matplotlib.pyplot
    cases = sorted(set(c["case"]))
    schemes = sorted(set(c["scheme"]))
    ncol = min(3, len(cases))
    nrow = int(np.ceil(len(cases) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.4 * nrow), squeeze=False)
    rows = []
    markers = "osD^v"
    for a, case in enumerate(cases):
        ax = axes[a // ncol][a % ncol]
        alln = []
        for k, scheme in enumerate(schemes):
            m = (c["case"] == case) & (c["scheme"] == scheme)
            if not m.any():
                continue
            n, e = c["nodes_per_diameter"][m], np.abs(c["error"][m])
            o = np.argsort(n)
            n, e = n[o], e[o]
            alln.extend(n)
            fit = analysis.observed_order(n, e)
            lab = scheme + (f" (p = {fit[0]:.2f})" if fit else "")
            ax.loglog(n, e, markers[k % len(markers)] + "-", color=style.color(k), label=lab, lw=1)
            rows.append([case, scheme, int(m.sum()), f"{n.min():g}–{n.max():g}", fit[0] if fit else None])
        if alln:
            n0, n1 = min(alln), max(alln)
            nn = np.geomspace(n0, n1, 10)
            e0 = ax.get_ylim()[1] / 2
            ax.loglog(nn, e0 * (nn / n0) ** -1, ":", color="0.5", lw=1, label="order 1")
            ax.loglog(nn, e0 * (nn / n0) ** -2, "--", color="0.5", lw=1, label="order 2")
            ticks = np.unique(alln)
            if len(ticks) <= 8:
                ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
                ax.xaxis.set_minor_formatter(style.matplotlib.ticker.NullFormatter())
        ax.set_title(case, fontsize=10)
        ax.set_xlabel("nodes per diameter (or channel width)")
        ax.set_ylabel("|relative error| (–)")
        ax.legend(fontsize=7, loc="best")
    for a in range(len(cases), nrow * ncol):
        axes[a // ncol][a % ncol].set_visible(False)
    fig.suptitle("Grid convergence against the reference (p: least-squares observed order)")
    fig.tight_layout()
    sec.figures.append((style.save(fig, Path(out_dir) / "validation_convergence.png"),
                        "observed order p from a least-squares fit of log|error| = c - p log N."))
    sec.tables.append(("Observed orders", ["case", "scheme", "points", "nodes per diameter", "observed order"], rows))
    return sec


# ---- channel profiles ---------------------------------------------------------------------

def _profile_files(dirs):
    found = []
    for d in dirs:
        if d and Path(d).is_dir():
            found += sorted(Path(d).rglob("profile.csv"))
    seen, out = set(), []
    for p in found:
        if p.resolve() not in seen:
            seen.add(p.resolve())
            out.append(p)
    return out


def _normalized(x, u, u_ref):
    """Position across the channel over its width, velocity over the peak, walls from the
    parabola through u_ref (the exact solution where known, else the profile itself)."""
    walls = analysis.parabola_walls(x, u_ref)
    if walls is None:
        return None
    x0, x1 = walls
    umax = np.max(np.polyval(np.polyfit(x, u_ref, 2), np.linspace(x0, x1, 201)))
    return (np.asarray(x) - x0) / (x1 - x0), np.asarray(u) / umax, umax


def profiles(validation_dir, runs_dir, openfoam, out_dir):
    sec = Section("Channel profiles")
    files = _profile_files([validation_dir, runs_dir])
    of = None
    if openfoam:
        try:
            of = load.read_csv(openfoam)
            names = list(of)
            xk = next((k for k in ("x", "y", "z") if k in of), names[0])
            uk = next((k for k in ("u", "Ux", "U", "u_x") if k in of), names[1] if len(names) > 1 else None)
            if uk is None:
                raise load.MissingInput(f"{openfoam}: need a position and a velocity column")
            of = (of[xk], of[uk], of.get("u_exact"))
        except load.MissingInput as e:
            sec.notes.append(f"OpenFOAM profile not drawn: {e}")
            of = None
    else:
        sec.notes.append("no OpenFOAM profile given")
    if not files:
        sec.notes.append("no profile.csv found under the validation or run folders")
        return sec
    rows = []
    for k, p in enumerate(files):
        try:
            pr = load.read_csv(p, required=("x", "u", "u_exact"))
        except load.MissingInput as e:
            sec.notes.append(str(e))
            continue
        nq = _normalized(pr["x"], pr["u"], pr["u_exact"])
        if nq is None:
            sec.notes.append(f"{p}: u_exact is not a parabola with two walls; profile skipped")
            continue
        xi, uq, umax = nq
        _, ue, _ = _normalized(pr["x"], pr["u_exact"], pr["u_exact"])
        fig, (ax, ax2) = style.plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True,
                                           gridspec_kw={"height_ratios": [2.2, 1]})
        xx = np.linspace(0, 1, 200)
        ax.plot(xx, 4 * xx * (1 - xx), "-", color="k", lw=1, label="exact (plane Poiseuille)")
        ax.plot(xi, uq, "o", color=style.color(0), ms=4, label=f"quicksand ({len(xi)} nodes)")
        ax2.plot(xi, uq - ue, "o-", color=style.color(0), ms=3, lw=0.8, label="quicksand")
        if of is not None:
            ref = of[2] if of[2] is not None else of[1]
            oq = _normalized(of[0], of[1], ref)
            if oq:
                ax.plot(oq[0], oq[1], "s", mfc="none", color=style.color(1), ms=4,
                        label=f"OpenFOAM ({len(oq[0])} cells)")
                if of[2] is not None:
                    ax2.plot(oq[0], oq[1] - _normalized(of[0], of[2], of[2])[1], "s-", mfc="none",
                             color=style.color(1), ms=3, lw=0.8, label="OpenFOAM")
                elif "OpenFOAM profile has no u_exact column: only its shape is compared" not in sec.notes:
                    sec.notes.append("OpenFOAM profile has no u_exact column: only its shape is compared")
        ax.set_ylabel(r"$u / u_{max}$ (exact) (–)")
        ax.set_title(f"{p.parent.name}: velocity across the channel ($u_{{max}}$ = {umax * 1e3:.3g} mm/s)")
        ax.legend(loc="lower center")
        ax2.axhline(0, color="k", lw=0.6)
        ax2.set_xlabel("position across the channel, wall to wall, $x / h$ (–)")
        ax2.set_ylabel(r"$(u - u_{exact}) / u_{max}$ (–)")
        ax2.set_xlim(0, 1)
        name = re.sub(r"[^A-Za-z0-9_.-]", "_", p.parent.name)
        sec.figures.append((style.save(fig, Path(out_dir) / f"profile_{name}_{k}.png"),
                            f"{p}: positions scaled by the wall distance and velocities by the exact "
                            "peak (OpenFOAM by its own), so grids of any size compare."))
        l2 = float(np.sqrt(np.sum((pr["u"] - pr["u_exact"]) ** 2) / np.sum(pr["u_exact"] ** 2)))
        rows.append([str(p), len(xi), l2, float(np.max(np.abs(uq - ue)))])
    sec.tables.append(("Profile errors", ["file", "nodes", "L2 relative error", "max |u - u_exact| / u_max"], rows))
    return sec


# ---- sphere-array drag ----------------------------------------------------------------------

def _solid_fraction(case, validation_dir):
    if isinstance(case.get("solid_fraction"), (int, float)):
        return float(case["solid_fraction"])
    try:
        r = load.read_json(Path(validation_dir) / str(case.get("case")) / "result.json")
        if isinstance(r.get("solid_fraction"), (int, float)):
            return float(r["solid_fraction"])
    except load.MissingInput:
        pass
    m = re.search(r"c(0\d+)", str(case.get("case", "")))  # sc_drag_c0125 -> 0.125
    return float("0." + m.group(1)[1:]) if m else None


def drag(summary_json, validation_dir, runs, zh_path, out_dir):
    sec = Section("Drag on simple cubic arrays against Zick & Homsy (1982)")
    try:
        zh = load.read_csv(zh_path, required=("solid_fraction", "K"))
    except load.MissingInput as e:
        sec.notes.append(f"drag plot skipped, no Zick & Homsy table: {e}")
        return sec
    pts = []  # (solid fraction, K, label)
    for c in (summary_json or {}).get("cases", []):
        if c.get("metric") == "drag_K" and isinstance(c.get("value"), (int, float)):
            phi = _solid_fraction(c, validation_dir)
            if phi is not None:
                pts.append((phi, float(c["value"]), "validation"))
    for run_dir, r in runs:
        if r.get("kind") == "flow" and "drag_K" in r and isinstance(r.get("solid_fraction"), (int, float)):
            k = r["drag_K"]
            k = float(np.mean(k)) if isinstance(k, list) else float(k)
            pts.append((float(r["solid_fraction"]), k, "runs"))
    if not pts:
        sec.notes.append("no drag_K results (validation cases or flow runs) to compare")
        return sec
    lphi, lk = np.log(zh["solid_fraction"]), np.log(zh["K"])
    fig, (ax, ax2) = style.plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True,
                                       gridspec_kw={"height_ratios": [2.2, 1]})
    ax.semilogy(zh["solid_fraction"], zh["K"], "k-", lw=0.8)
    ax.semilogy(zh["solid_fraction"], zh["K"], "ks", mfc="none", label="Zick & Homsy (1982)")
    rows = []
    for k, src in enumerate(("validation", "runs")):
        sel = [p for p in pts if p[2] == src]
        if not sel:
            continue
        phi = np.array([p[0] for p in sel])
        K = np.array([p[1] for p in sel])
        ref = np.exp(np.interp(np.log(phi), lphi, lk))  # log-log between tabulated fractions
        mk = dict(marker="o", ms=7) if src == "validation" else dict(marker="D", ms=4)
        ax.semilogy(phi, K, ls="none", color=style.color(k), label=f"quicksand ({src})", **mk)
        ax2.plot(phi, (K - ref) / ref * 100, ls="none", color=style.color(k), **mk)
        rows += [[src, a, b, c, (b - c) / c] for a, b, c in zip(phi, K, ref)]
    tol = [c.get("tolerance") for c in (summary_json or {}).get("cases", []) if c.get("metric") == "drag_K"]
    if tol and all(isinstance(t, (int, float)) for t in tol) and len(set(tol)) == 1:
        ax2.axhspan(-tol[0] * 100, tol[0] * 100, color=style.color(2), alpha=0.15, label="tolerance")
        ax2.legend(loc="lower left")
    ax2.axhline(0, color="k", lw=0.6)
    ax.set_ylabel(r"dimensionless drag $K = F / (6\pi\mu a U)$ (–)")
    ax.set_title("Drag per sphere in a simple cubic array (U superficial)")
    ax.legend(loc="upper left")
    ax2.set_xlabel(r"solid fraction $c$ (–)")
    ax2.set_ylabel(r"$(K - K_{ZH}) / K_{ZH}$ (%)")
    ax.yaxis.set_major_formatter(style.matplotlib.ticker.ScalarFormatter())
    ax.yaxis.set_minor_formatter(style.matplotlib.ticker.NullFormatter())
    ax.set_yticks([v for v in (1, 2, 5, 10, 20, 50, 100) if zh["K"].min() / 1.5 <= v <= zh["K"].max() * 1.5])
    sec.figures.append((style.save(fig, Path(out_dir) / "validation_drag.png"),
                        f"reference read from {zh_path}; between tabulated fractions it is interpolated "
                        "linearly in log K against log c."))
    sec.tables.append(("Drag", ["source", "solid fraction", "K (quicksand)", "K (Zick & Homsy)", "relative difference"], rows))
    return sec


# ---- YADE ----------------------------------------------------------------------------------

def _csvs_with(folder, cols):
    out = []
    for p in sorted(Path(folder).rglob("*.csv")):
        try:
            out.append((p, load.read_csv(p, required=cols)))
        except load.MissingInput:
            continue
    return out


def _bulk_force_ratio(f):
    """Per-grain vertical force over submerged weight, divided by the sample's d^3-weighted
    mean, for grains one d_max away from the bottom and top (boundary grains get only part of
    their share in YADE's PFV)."""
    d, z = f["d"], f["z"]
    r = f["fz_over_weight"] if "fz_over_weight" in f else f["fz"] / d ** 3
    keep = (z > z.min() + d.max()) & (z < z.max() - d.max())
    return np.sort(r[keep] / analysis.total_over_weight(r, d))


def yade(yade_dir, runs, out_dir):
    sec = Section("YADE against quicksand")
    if not yade_dir or not Path(yade_dir).is_dir():
        sec.notes.append(f"YADE reference folder {yade_dir} not found: comparison skipped")
        return sec
    packs = _csvs_with(yade_dir, ("x", "y", "z", "d"))
    forces = [(p, f) for p, f in _csvs_with(yade_dir, ("d", "z", "fz"))]
    ours_p = [(rd, load.read_csv(rd / "spheres.csv", required=("d",))) for rd, r in runs
              if (rd / "spheres.csv").is_file()]
    ours_f = [(rd, load.read_csv(rd / "forces.csv", required=("d", "z", "fz"))) for rd, r in runs
              if (rd / "forces.csv").is_file()]
    if packs and ours_p:
        fig, ax = style.figure()
        for k, (p, s) in enumerate(packs[:3]):
            ds, F = analysis.grading_curve(s["d"])
            ax.step(ds * 1e3, F * 100, where="post", color=style.color(k), label=f"YADE: {p.name} ({len(ds)})")
        for k, (rd, s) in enumerate(ours_p[:3]):
            ds, F = analysis.grading_curve(s["d"])
            ax.step(ds * 1e3, F * 100, where="post", ls="--", color=style.color(k + 3),
                    label=f"quicksand: {rd.name} ({len(ds)})")
        ax.set_xlabel("grain diameter d (mm)")
        ax.set_ylabel("cumulative volume passing (%)")
        ax.set_title("Grading of the YADE and quicksand packings")
        ax.legend(loc="upper left")
        sec.figures.append((style.save(fig, Path(out_dir) / "yade_grading.png"), "volume grading curves."))
    else:
        sec.notes.append("no YADE packing (x,y,z,d csv) or no quicksand spheres.csv: packings not compared")
    if forces and ours_f:
        fig, ax = style.figure()
        for k, (p, f) in enumerate(forces[:3]):
            r = _bulk_force_ratio(f)
            ax.plot(r, (np.arange(len(r)) + 0.5) / len(r), "-", color=style.color(k), label=f"YADE PFV: {p.name}")
        for k, (rd, f) in enumerate(ours_f[:3]):
            r = _bulk_force_ratio(f)
            ax.plot(r, (np.arange(len(r)) + 0.5) / len(r), "--", color=style.color(k + 3),
                    label=f"quicksand LBM: {rd.name}")
        ax.set_xlabel(r"grain force ratio over the sample mean, $(F_z/W') / (\Sigma F_z/\Sigma W')$ (–)")
        ax.set_ylabel("fraction of bulk grains (–)")
        ax.set_title("Distribution of per-grain vertical forces (bulk grains)")
        ax.legend(loc="lower right")
        sec.figures.append((style.save(fig, Path(out_dir) / "yade_forces.png"),
                            "per-grain forces over submerged weight, normalized by the sample ratio so that "
                            "the gradient drops out; grains within d_max of either end left out."))
    else:
        sec.notes.append("no YADE forces (csv with d,z,fz) or no quicksand forces.csv: forces not compared")
    return sec


def draw_all(validation_dir, runs_dir, out_dir, zh_path, openfoam, yade_dir):
    runs = load.find_runs(runs_dir) if runs_dir else []
    s_sec, s = summary(validation_dir, out_dir)
    return [s_sec, schemes(validation_dir, s), convergence(validation_dir, out_dir), profiles(validation_dir, runs_dir, openfoam, out_dir),
            drag(s, validation_dir, runs, zh_path, out_dir), yade(yade_dir, runs, out_dir)]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--validation", default="validation/out")
    p.add_argument("--runs", default="out")
    p.add_argument("--out", default="reports/out")
    p.add_argument("--zick-homsy", default=str(load.literature_dir() / ZH_NAME))
    p.add_argument("--openfoam", default=str(load.REPO / "reference_cases/openfoam/poiseuille/profile.csv"))
    p.add_argument("--yade", default=str(load.REPO / "reference_cases/yade"))
    a = p.parse_args(argv)
    for sec in draw_all(a.validation, a.runs, a.out, a.zick_homsy, a.openfoam, a.yade):
        for n in sec.notes + sec.flags:
            print(f"note ({sec.title}):", n, file=sys.stderr)
        for f, _ in sec.figures:
            print(f)


if __name__ == "__main__":
    main()
