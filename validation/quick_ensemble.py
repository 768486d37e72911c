#!/usr/bin/python3
"""The critical gradient over an ensemble of packings: how far the paper's estimator (the
slice-line intersection) falls from Terzaghi's classical value sample to sample, and how that
depends on where the sample is taken to end (sample.top).

One quick-condition run per seed and sample.top; each run deposits its own packing (grains.seed),
so the spread is the sample-to-sample scatter of a finite packing at that size, not a numerical
error. Prints a table and writes validation/out/quick_ensemble.csv with, per run: seed, sample.top,
dL, porosity (lattice), classical i_c, the three detectors, the two force balances, and the
intersection's relative difference; then the mean, standard deviation and range per sample.top.

  /usr/bin/python3 validation/quick_ensemble.py [--bin build/bin/quicksand]
      [--scene scenes/quick/paper-200.toml] [--seeds 1-5] [--nodes 6]
      [--tops mean_surface,highest_grain] [--set KEY=VALUE ...] [--tag NAME] [--out validation/out]
      [--plot-only]

--set passes scene overrides to every run (a wider box: --set box.lx=4.8e-3 --set box.ly=4.8e-3
--set grains.count=800); --tag NAME writes quick_ensemble_NAME.csv and its runs apart from the
default ensemble's.

Long: a paper-200 run at 6 nodes per d_min takes about 2 min on 2 cores, so the default ensemble
(5 seeds x 2 definitions) about 20 min. A progress line per run.
"""
import argparse
import csv
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def seeds_arg(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out += list(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    if not out:
        raise argparse.ArgumentTypeError("no seeds")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "build/bin/quicksand"))
    ap.add_argument("--scene", default=str(ROOT / "scenes/quick/paper-200.toml"))
    ap.add_argument("--seeds", type=seeds_arg, default=seeds_arg("1-5"), help="e.g. 1-5 or 1,3,7")
    ap.add_argument("--nodes", type=float, default=6.0, help="lattice.nodes_per_d_min")
    ap.add_argument("--tops", default="mean_surface,highest_grain", help="sample.top values, comma separated")
    ap.add_argument("--out", default=str(ROOT / "validation/out"))
    ap.add_argument("--plot-only", action="store_true", help="redraw quick_ensemble.png from the CSV in --out")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="scene override for every run")
    ap.add_argument("--tag", default="", help="name of a variant ensemble: quick_ensemble_TAG.csv, runs apart")
    a = ap.parse_args()
    for kv in a.set:
        if "=" not in kv or kv.startswith("="):
            sys.exit(f"--set {kv}: expected KEY=VALUE")
    if a.tag and not a.tag.replace("-", "").replace("_", "").isalnum():
        sys.exit(f"--tag {a.tag}: letters, digits, - and _ only")
    stem = "quick_ensemble" + (f"_{a.tag}" if a.tag else "")
    tops = [t for t in a.tops.split(",") if t]
    if a.plot_only:
        path = Path(a.out) / f"{stem}.csv"
        if not path.is_file():
            sys.exit(f"{path}: not found (run the ensemble first)")
        print(f"wrote {plot(Path(a.out), Path(a.scene).name, a.nodes, stem)}")
        return
    for t in tops:
        if t not in ("mean_surface", "highest_grain"):
            sys.exit(f"--tops: unknown sample.top '{t}' (mean_surface, highest_grain)")
    if not Path(a.bin).is_file():
        sys.exit(f"{a.bin}: not found (make build)")
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    n_runs = len(a.seeds) * len(tops)
    for seed in a.seeds:
        for top in tops:
            run_dir = out / f"{stem}_runs" / f"seed{seed}_{top}"
            t0 = time.time()
            cmd = [a.bin, "run", a.scene, "--out", str(run_dir), "--quiet", "--overwrite", "--set", f"grains.seed={seed}",
                   "--set", f"sample.top={top}", "--set", f"lattice.nodes_per_d_min={a.nodes:g}"]
            for kv in a.set:
                cmd += ["--set", kv]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit(f"seed {seed}, {top}: exit {r.returncode}\n{r.stderr}")
            j = json.loads((run_dir / "result.json").read_text())
            ic = j["critical_gradient_analytic"]
            row = {"seed": seed, "sample_top": top, "sample_length_m": j["sample_length"],
                   "porosity_lattice": j["porosity_lattice"], "classical": ic,
                   "intersection": j["critical_gradient"], "zero_crossing": j["critical_gradient_zero_crossing"],
                   "motion": j["critical_gradient_motion"], "force_balance": j["critical_gradient_force_balance"],
                   "assembly_balance": j.get("critical_gradient_assembly_balance"),
                   "intersection_vs_classical": j["critical_gradient"] / ic - 1,
                   "motion_vs_classical": j["critical_gradient_motion"] / ic - 1 if j["critical_gradient_motion"] else None,
                   "wall_time_s": time.time() - t0}
            rows.append(row)
            print(f"[{len(rows)}/{n_runs}] seed {seed} {top:13s}: dL {1e3 * row['sample_length_m']:.3f} mm, "
                  f"n {row['porosity_lattice']:.4f}, classical {ic:.4f}, intersection {row['intersection']:.4f} "
                  f"({100 * row['intersection_vs_classical']:+.2f} %), motion {row['motion']:.4f}, "
                  f"{row['wall_time_s']:.0f} s", flush=True)
    path = out / f"{stem}.csv"
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"\nintersection / classical - 1 over {len(a.seeds)} packings ({Path(a.scene).name}, "
          f"{a.nodes:g} nodes per d_min{''.join(', ' + kv for kv in a.set)}):")
    for top in tops:
        e = [100 * r["intersection_vs_classical"] for r in rows if r["sample_top"] == top]
        sd = statistics.stdev(e) if len(e) > 1 else 0.0
        print(f"  {top:13s}: mean {statistics.mean(e):+.2f} %, sd {sd:.2f} %, range {min(e):+.2f} to {max(e):+.2f} %")
    print(f"wrote {path}")
    png = plot(out, Path(a.scene).name + "".join(", " + kv for kv in a.set), a.nodes, stem)
    if png:
        print(f"wrote {png}")


def plot(out_dir, scene, nodes, stem="quick_ensemble"):
    """reports/fig_ensemble.py draws the CSV (the reports own the figures)."""
    try:
        sys.path.insert(0, str(ROOT / "reports"))
        import fig_ensemble
    except ImportError as e:  # matplotlib missing: the table and the CSV are the result
        print(f"no plot ({e})")
        return None
    sec = fig_ensemble.draw(out_dir, out_dir, f" ({scene}, {nodes:g} nodes per $d_{{min}}$)", stem=stem)
    return sec.figures[0][0] if sec.figures else None


if __name__ == "__main__":
    main()
