#!/usr/bin/python3
"""The critical gradient over an ensemble of packings: how far the paper's estimator (the
slice-line intersection) falls from Terzaghi's classical value sample to sample, read in the mean
gradient over dL and in the bulk band's own gradient (result.json bulk_band), and how the former
depends on where the sample is taken to end (sample.top; the scenes use bulk_equivalent).

One quick-condition run per seed and sample.top; each run deposits its own packing (grains.seed),
so the spread is the sample-to-sample scatter of a finite packing at that size, not a numerical
error. Prints a table and writes validation/out/quick_ensemble.csv with, per run: seed, sample.top,
dL, porosity (lattice), classical i_c, the detectors (intersection, zero crossing, Terzaghi's
bottom slice, motion), the two force balances, the bulk band's gradient ratio and its intersection
against its classical value, and the relative differences; then the mean, standard deviation,
standard error and range of each difference per sample.top.

  /usr/bin/python3 validation/quick_ensemble.py [--bin build/bin/quicksand]
      [--scene scenes/quick/paper-200.toml] [--seeds 1-5] [--nodes 6]
      [--tops bulk_equivalent[,mean_surface,highest_grain]] [--set KEY=VALUE ...] [--tag NAME] [--out validation/out]
      [--plot-only]

--set passes scene overrides to every run (a wider box: --set box.lx=4.8e-3 --set box.ly=4.8e-3
--set grains.count=800); --tag NAME writes quick_ensemble_NAME.csv and its runs apart from the
default ensemble's.

Long: a paper-200 run takes 1-3 min on 2 cores (6-16 nodes per d_min), so the default ensemble
(5 seeds) 5-15 min. A progress line per run.
"""
import argparse
import csv
import json
import statistics
import sys
import time
from pathlib import Path

import qsrun

ROOT = Path(__file__).resolve().parents[1]
TOPS = ("bulk_equivalent", "mean_surface", "highest_grain")
# The relative differences summarized per sample.top.
DIFFS = ("intersection_vs_classical", "terzaghi_vs_classical", "motion_vs_classical", "band_vs_classical")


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
    ap.add_argument("--tops", default="bulk_equivalent", help="sample.top values, comma separated")
    ap.add_argument("--out", default=str(ROOT / "validation/out"))
    ap.add_argument("--plot-only", action="store_true", help="redraw quick_ensemble.png from the CSV in --out")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="scene override for every run")
    ap.add_argument("--tag", default="", help="name of a variant ensemble: quick_ensemble_TAG.csv, runs apart")
    ap.add_argument("--store", metavar="CSV", help="also write the table there as a stored reference for a validation "
                    "case ('#' lines: command, commit, date; its sha256 in provenance.json beside it)")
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
        if t not in TOPS:
            sys.exit(f"--tops: unknown sample.top '{t}' ({', '.join(TOPS)})")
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
            r = qsrun.run(a.bin, a.scene, run_dir, [f"grains.seed={seed}", f"sample.top={top}",
                                                     f"lattice.nodes_per_d_min={a.nodes:g}"] + a.set)
            if not r.ok:
                sys.exit(f"seed {seed}, {top}: exit {r.returncode}\n{r.stderr}")
            j = r.result()
            ic = j["critical_gradient_analytic"]
            row = {"seed": seed, "sample_top": top, "sample_length_m": j["sample_length"],
                   "porosity_lattice": j["porosity_lattice"], "classical": ic,
                   "intersection": j["critical_gradient"], "zero_crossing": j["critical_gradient_zero_crossing"],
                   "motion": j["critical_gradient_motion"], "force_balance": j["critical_gradient_force_balance"],
                   "assembly_balance": j.get("critical_gradient_assembly_balance"),
                   "terzaghi": j.get("critical_gradient_terzaghi"),
                   "gradient_ratio": j["bulk_band"]["gradient_ratio"],
                   "band_local": j["bulk_band"]["critical_gradient_local"],
                   "band_classical": j["bulk_band"]["critical_gradient_analytic"],
                   "intersection_vs_classical": j["critical_gradient"] / ic - 1,
                   "terzaghi_vs_classical": j["critical_gradient_terzaghi"] / ic - 1 if j.get("critical_gradient_terzaghi") else None,
                   "motion_vs_classical": j["critical_gradient_motion"] / ic - 1 if j["critical_gradient_motion"] else None,
                   "band_vs_classical": j["bulk_band"]["relative_difference"],
                   "wall_time_s": time.time() - t0}
            rows.append(row)
            print(f"[{len(rows)}/{n_runs}] seed {seed} {top:13s}: dL {1e3 * row['sample_length_m']:.3f} mm, "
                  f"n {row['porosity_lattice']:.4f}, classical {ic:.4f}, intersection {row['intersection']:.4f} "
                  f"({100 * row['intersection_vs_classical']:+.2f} %), band {100 * row['band_vs_classical']:+.2f} %, "
                  f"motion {row['motion']:.4f}, "
                  f"{row['wall_time_s']:.0f} s", flush=True)
    path = out / f"{stem}.csv"
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"\nrelative differences over {len(a.seeds)} packings ({Path(a.scene).name}, "
          f"{a.nodes:g} nodes per d_min{''.join(', ' + kv for kv in a.set)}); SE = sd/sqrt(n):")
    for top in tops:
        for key in DIFFS:
            e = [100 * r[key] for r in rows if r["sample_top"] == top and r[key] is not None]
            if not e:
                continue
            sd = statistics.stdev(e) if len(e) > 1 else 0.0
            print(f"  {top:15s} {key:27s}: mean {statistics.mean(e):+.2f} %, sd {sd:.2f} %, SE {sd / len(e) ** 0.5:.2f} %, "
                  f"range {min(e):+.2f} to {max(e):+.2f} %")
    print(f"wrote {path}")
    if a.store:
        print(f"wrote {store(Path(a.store), rows, sys.argv)}")
    png = plot(out, Path(a.scene).name + "".join(", " + kv for kv in a.set), a.nodes, stem)
    if png:
        print(f"wrote {png}")


def store(path, rows, argv):
    """The table as a stored reference: '#' lines say how it was made (metrics.ensemble_checks
    skips them), and provenance.json beside it records its sha256, which the harness checks."""
    import datetime
    import hashlib
    commit = (qsrun.git(["rev-parse", "--short=12", "HEAD"]) or "").strip() or "unknown"
    dirty = (qsrun.git(["status", "--porcelain", "--untracked-files=no"]) or "").strip()
    cmd = " ".join(["validation/quick_ensemble.py"] + [x if not x.startswith(str(ROOT)) else str(Path(x).relative_to(ROOT))
                                                       for x in argv[1:]])
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        f.write(f"# {cmd}\n# commit {commit}{'-dirty' if dirty else ''}, "
                f"{datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%dT%H:%M:%SZ')}\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    prov_path = path.parent / "provenance.json"
    prov = json.loads(prov_path.read_text()) if prov_path.exists() else {}
    prov.setdefault("outputs", {})[path.name] = {"sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
                                                 "command": cmd, "commit": commit}
    prov_path.write_text(json.dumps(prov, indent=1, sort_keys=True) + "\n")
    return path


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
