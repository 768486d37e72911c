#!/usr/bin/python3
"""Beyond creeping flow (issue 19): what the linear-force model of the quick condition costs at the
physical gradient, on the paper's sand and on coarser ones.

Per scene, three quick-condition runs on the same deposited packing (same seed):
  inertial  flow.regime = "inertial": besides the Stokes reference, solves at 0.25, 0.5, 1 and 1.5
            x the classical i_c at the true Reynolds number (result.json regime.solves: Re, Mach,
            each grain's and each slice's departure from the scaled reference);
  stokes    the same scene on the linear model (one solve, scaled);
  null      the linear model again with the reference solved at another (still creeping)
            gradient: its forces agree with stokes' to ~1e-6, so the change of its critical
            gradients is what the DEM's sensitivity alone gives, the uncertainty of a difference.
Writes validation/out/inertial_study.csv (one row per inertial solve) and
inertial_study_ic.csv (one row per scene: the detectors on both paths and the null), fits the
slice-load departure against Re as delta = c Re^p, prints both tables and the fit, and draws
validation/out/inertial_study.png. --store copies the solves' table to
validation/inertial_small30/solves.csv with its sha256 (provenance.json), which the validation
case inertial_small30 and coupling::predicted_linear_error's constants come from.

  /usr/bin/python3 validation/inertial_study.py [--bin build/bin/quicksand] [--only NAME,...]
      [--reuse] [--store] [--out validation/out] [--seeds 1-5]

--seeds: the ensemble instead: per scene and grains.seed, the inertial and the stokes run on that
seed's packing; writes inertial_study_ensemble.csv and prints, per scene and detector, the mean,
standard deviation and standard error of the inertial path's difference over the packings (the
uncertainty of the difference that one packing's null run cannot give).

Long: the coarse scene's inertial solves run at tau 0.51 and take about 15 minutes on 2 cores, the
others 1-3 minutes each; a progress line per run.
"""
import argparse
import csv
import hashlib
import json
import math
import sys
from pathlib import Path

import metrics  # the harness's gates: the same fit the validation case refits
import qsrun

ROOT = Path(__file__).resolve().parents[1]
STORE = ROOT / "validation" / "inertial_small30"

# name: (scene, sets, what it stands for)
SCENES = {
    "paper200_n8": ("scenes/quick/paper-200.toml", {}, "the paper's sample, 0.4-0.8 mm, 8 nodes per d_min"),
    "small30_n6": ("scenes/quick/small-30.toml", {}, "30 grains, 0.4-0.8 mm, 6 nodes per d_min"),
    "medium30_n8": ("scenes/quick/small-30.toml",
                    {"grains.d_min": 0.6e-3, "grains.d_max": 1.2e-3, "box.lx": 1.8e-3, "box.ly": 1.8e-3,
                     "lattice.nodes_per_d_min": 8, "flow.max_steps": 200000},
                    "30 grains, 0.6-1.2 mm (the column 1.5x larger), 8 nodes per d_min: Re at i_c near the threshold's"),
    "coarse30_n12": ("scenes/quick/small-30.toml",
                     {"grains.d_min": 1e-3, "grains.d_max": 2e-3, "box.lx": 3e-3, "box.ly": 3e-3,
                      "lattice.nodes_per_d_min": 12, "flow.max_steps": 200000},
                     "30 grains, 1-2 mm (the same column 2.5x larger), 12 nodes per d_min"),
}
DETECTORS = (("intersection", lambda j: j["critical_gradient"]),
             ("band", lambda j: (j.get("bulk_band") or {}).get("critical_gradient_local", math.nan)),
             ("terzaghi", lambda j: j.get("critical_gradient_terzaghi") or math.nan),
             ("motion", lambda j: j.get("critical_gradient_motion") or math.nan))


def run(binary, name, path, scene, sets, reuse):
    out = Path(path)
    if reuse and (out / "result.json").is_file():
        j = json.loads((out / "result.json").read_text())
        if j.get("complete", True) and j.get("regime", {}).get("asked", "stokes") == sets.get("flow.regime", '"auto"').strip('"'):
            print(f"  {name}: reusing {out / 'result.json'}", file=sys.stderr)
            return j
    print(f"  {name}: running {scene} {sets}", file=sys.stderr, flush=True)
    r = qsrun.run(binary, ROOT / scene, out, sets)
    if not r.ok:
        sys.exit(r.error(name))
    return r.result()


def fit_power(rows):
    """metrics.fit_power of the slice-load departure against Kozeny-Carman's Re at the solve's
    gradient (the Re that flow.regime = "auto" has before any solve), over the converged solves:
    c, p, sd of the log residuals."""
    return metrics.inertial_law(rows)


def plot(rows, fit, threshold, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for name in sorted({r["scene"] for r in rows}):
        sub = [r for r in rows if r["scene"] == name]
        for a_, x, y in ((ax[0], "reynolds_kozeny", "slice_load_deviation"), (ax[1], "reynolds", "max_grain_deviation_over_weight")):
            line, = a_.loglog([r[x] for r in sub], [r[y] for r in sub], "-", label=name)
            for r in sub:  # open markers: solves that did not converge (not in the fit)
                a_.loglog([r[x]], [r[y]], "o", color=line.get_color(), mfc=line.get_color() if r["converged"] else "none")
    c, p, _ = fit
    re = [10 ** (k / 10) for k in range(-10, 21)]
    ax[0].loglog(re, [c * x ** p for x in re], "k--", label=f"fit {c:.3g} Re^{p:.2f}")
    ax[0].axhline(threshold, color="r", lw=0.8, label=f"auto threshold {100 * threshold:g} %")
    ax[0].set(xlabel="Re, Kozeny-Carman's estimate at the gradient (superficial velocity, mean d)", ylabel="worst slice-load departure from linear",
              title="slices' seepage loads")
    ax[1].set(xlabel="Re, solved (superficial velocity, mean d)", ylabel="worst grain |F_z - linear| / W'", title="single grains")
    for a in ax:
        a.grid(True, which="both", lw=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    return out


def seed_list(text):
    """'1-5' or '1,3,7' -> [1, 2, 3, 4, 5] / [1, 3, 7]."""
    if "-" in text:
        lo, hi = (int(v) for v in text.split("-"))
        return list(range(lo, hi + 1))
    return [int(v) for v in text.split(",")]


def ensemble(a, out):
    """--seeds: the difference inertial - stokes of every detector over packings."""
    rows = []
    for name in a.only.split(","):
        scene, sets, what = SCENES[name]
        for seed in seed_list(a.seeds):
            base = {**sets, "grains.seed": seed}
            d = out / "inertial_study_runs" / f"{name}_seed{seed}"
            ji = run(a.bin, f"{name} seed {seed} inertial", d / "inertial", scene, {**base, "flow.regime": '"inertial"'}, a.reuse)
            js = run(a.bin, f"{name} seed {seed} stokes", d / "stokes", scene, {**base, "flow.regime": '"stokes"'}, a.reuse)
            row = {"scene": name, "seed": seed, "reynolds_at_ic": ji["reynolds_at_analytic_gradient"],
                   "classical": ji["critical_gradient_analytic_geometric"],
                   "all_converged": int(all(s.get("converged", True) for s in ji["regime"]["solves"]))}
            for det, get in DETECTORS:
                row[f"{det}_stokes"], row[f"{det}_inertial"] = get(js), get(ji)
                row[f"{det}_difference"] = get(ji) / get(js) - 1
            rows.append(row)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "inertial_study_ensemble.csv"
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {path}")
    print("\n| scene | packings | Re at i_c (mean) | detector | mean difference | sd | standard error | range |")
    print("|---|---|---|---|---|---|---|---|")
    for name in a.only.split(","):
        rs = [r for r in rows if r["scene"] == name]
        re_mean = sum(r["reynolds_at_ic"] for r in rs) / len(rs)
        for det, _ in DETECTORS:
            v = [100 * r[f"{det}_difference"] for r in rs if math.isfinite(r[f"{det}_difference"])]
            m = sum(v) / len(v)
            sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else math.nan
            print(f"| {name} | {len(v)} | {re_mean:.3g} | {det} | {m:+.3f} % | {sd:.3f} % | {sd / math.sqrt(len(v)):.3f} % | "
                  f"{min(v):+.3f} .. {max(v):+.3f} % |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "build/bin/quicksand"))
    ap.add_argument("--only", default=",".join(SCENES), help="scenes to run, of: " + ", ".join(SCENES))
    ap.add_argument("--reuse", action="store_true", help="take a run's result.json from --out where there is one")
    ap.add_argument("--store", action="store_true", help="write validation/inertial_small30/solves.csv and its sha256")
    ap.add_argument("--out", default=str(ROOT / "validation/out"))
    ap.add_argument("--seeds", help="the ensemble over these grains.seed values ('1-5' or '1,3,7') instead of the study")
    a = ap.parse_args()
    out = Path(a.out)
    for name in a.only.split(","):
        if name not in SCENES:
            sys.exit(f"--only: unknown scene '{name}' (one of: {', '.join(SCENES)})")
    if a.seeds:
        return ensemble(a, out)
    runs = out / "inertial_study_runs"
    solves, ic = [], []
    for name in a.only.split(","):
        if name not in SCENES:
            sys.exit(f"--only: unknown scene '{name}' (one of: {', '.join(SCENES)})")
        scene, sets, what = SCENES[name]
        ji = run(a.bin, f"{name} inertial", runs / name / "inertial", scene, {**sets, "flow.regime": '"inertial"'}, a.reuse)
        # the linear model asked for by name: "auto" (the default) would take the inertial path
        # for the coarser gradings
        linear = {**sets, "flow.regime": '"stokes"'}
        js = run(a.bin, f"{name} stokes", runs / name / "stokes", scene, linear, a.reuse)
        jn = run(a.bin, f"{name} null", runs / name / "null", scene,
                 {**linear, "gradient.reference": 2 * js["reference_gradient"]}, a.reuse)
        reg = ji["regime"]
        spheres = metrics._spheres(runs / name / "inertial" / "spheres.csv")
        sauter_over_mean = metrics.sauter_diameter(spheres) / (sum(g["d"] for g in spheres) / len(spheres))
        n_bulk = ji["bulk_band"]["porosity"]
        for s in reg["solves"]:
            # The drag at the solve's flux over the creeping flow's: the flux over the scaled
            # reference's is Re over the reference's Re scaled (reynolds_at_analytic_gradient is the
            # reference's at the classical i_c of the lattice porosity), and the force is G V
            # either way, so F(Re) / F0 = 1 / that ratio; Beetstra's and Ergun's on the Sauter
            # diameter at the bulk band's porosity.
            flux = s["reynolds"] / (ji["reynolds_at_analytic_gradient"] * s["i"] / ji["critical_gradient_analytic"])
            re_sauter = s["reynolds"] * sauter_over_mean
            solves.append({"scene": name, "nodes_per_d_min": ji["lattice"]["nodes_per_d_min"], "tau": reg["tau"],
                           "fraction": s["fraction_of_classical"], "i": s["i"], "reynolds": s["reynolds"],
                           # what auto knows before any solve: Kozeny-Carman's Re at this gradient
                           "reynolds_kozeny": reg["reynolds_estimate"] * s["fraction_of_classical"],
                           "mach": s["mach"], "total_ratio": s["total_ratio"],
                           "max_grain_deviation_over_weight": s["max_grain_deviation_over_weight"],
                           "slice_load_deviation": s["slice_load_deviation"], "lbm_steps": s["lbm_steps"],
                           "error_estimate": s["error_estimate"],
                           "reynolds_sauter": re_sauter, "drag_ratio": 1 / flux,
                           "beetstra_drag_ratio": metrics.beetstra_drag_ratio(n_bulk, re_sauter),
                           "ergun_drag_ratio": metrics.ergun_drag_ratio(n_bulk, re_sauter),
                           # met its stop rule (older result files: the estimate within flow.tolerance)
                           "converged": int(s.get("converged", s["error_estimate"] is not None and s["error_estimate"]
                                                    <= ji["reference_flow"]["steady_estimate"]["tolerance"]))})
        row = {"scene": name, "what": what, "reynolds_at_ic": ji["reynolds_at_analytic_gradient"],
               "classical": ji["critical_gradient_analytic_geometric"],
               "interpolation_error_over_weight": reg["interpolation_error_over_weight"]}
        for det, get in DETECTORS:
            row[f"{det}_stokes"], row[f"{det}_inertial"], row[f"{det}_null"] = get(js), get(ji), get(jn)
        ic.append(row)
    out.mkdir(parents=True, exist_ok=True)
    for path, rows in ((out / "inertial_study.csv", solves), (out / "inertial_study_ic.csv", ic)):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {path}")
    fit = fit_power(solves)
    print(f"\nslice-load departure = {fit[0]:.4g} Re_Kozeny^{fit[1]:.3f}, log residual sd {fit[2]:.3f} over the "
          f"{sum(r['converged'] for r in solves)} converged of {len(solves)} solves")
    print("\n| scene | i/i_c | Re (Kozeny) | Re | Mach | worst grain /W' | worst slice load | total ratio - 1 | steps |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in solves:
        print(f"| {r['scene']} | {r['fraction']:.2f} | {r['reynolds_kozeny']:.3g} | {r['reynolds']:.3g} | {r['mach']:.3f} | "
              f"{r['max_grain_deviation_over_weight']:.2e} | {r['slice_load_deviation']:.2e} | "
              f"{r['total_ratio'] - 1:+.1e} | {r['lbm_steps']} |")
    print("\nThe drag at the solve's flux over the creeping flow's, against the correlations (Re on the Sauter diameter):")
    print("| scene | i/i_c | Re (Sauter) | F/F0 - 1 | Beetstra 2007 | Ergun 1952 | converged |")
    print("|---|---|---|---|---|---|---|")
    for r in solves:
        print(f"| {r['scene']} | {r['fraction']:.2f} | {r['reynolds_sauter']:.3g} | {100 * (r['drag_ratio'] - 1):+.2f} % | "
              f"{100 * (r['beetstra_drag_ratio'] - 1):+.2f} % | {100 * (r['ergun_drag_ratio'] - 1):+.2f} % | {r['converged']} |")
    print("\n| scene | Re at i_c | detector | stokes | inertial | difference | null difference |")
    print("|---|---|---|---|---|---|---|")
    for r in ic:
        for det, _ in DETECTORS:
            s, i, n = r[f"{det}_stokes"], r[f"{det}_inertial"], r[f"{det}_null"]
            print(f"| {r['scene']} | {r['reynolds_at_ic']:.3g} | {det} | {s:.4f} | {i:.4f} | {100 * (i / s - 1):+.2f} % | "
                  f"{100 * (n / s - 1):+.2f} % |")
    threshold = 5e-3  # coupling::kInertialThreshold
    print(f"wrote {plot(solves, fit, threshold, out / 'inertial_study.png')}")
    if a.store:
        STORE.mkdir(exist_ok=True)
        dest = STORE / "solves.csv"
        with open(dest, "w", newline="") as f:
            f.write(f"# validation/inertial_study.py --store; fit over the converged solves: slice-load departure = "
                    f"{fit[0]:.10g} Re_Kozeny^{fit[1]:.10g}, log residual sd {fit[2]:.4g}\n")
            w = csv.DictWriter(f, fieldnames=list(solves[0]))
            w.writeheader()
            w.writerows(solves)
        sha = hashlib.sha256(dest.read_bytes()).hexdigest()
        prov = {"outputs": {"solves.csv": {"command": f"validation/inertial_study.py --store --only {a.only}",
                                           "commit": (qsrun.git(["rev-parse", "--short=12", "HEAD"]) or "").strip(),
                                           "sha256": sha}}}
        (STORE / "provenance.json").write_text(json.dumps(prov, indent=1) + "\n")
        print(f"stored {dest} (sha256 {sha[:12]})")


if __name__ == "__main__":
    main()
