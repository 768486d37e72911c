#!/usr/bin/python3
"""The critical gradient against the height of a homogeneous column: does the paper's estimator
(the slice-line intersection) converge to Terzaghi's classical value as the sample grows?

FCC columns of 30-grain cross-section density (scenes/quick/fcc-30.toml: 0.6 mm grains, two per
layer, 11 nodes per d) with --layers layers each (scenes/quick/make_fcc_column.py writes them).
The bulk of a crystal is homogeneous, so the classical value holds there exactly; the two end
layers carry less seepage force than a bulk grain (half their pores are open fluid), and the gap
between the intersection (which reads the bulk) and the classical value of the whole column
should then fall as 1/height. The script fits gap = a + c/layers over the columns of at least
--fit-from layers and reports a, the gap of an infinitely tall column.

Writes validation/out/quick_column_height.csv (per column: layers, grains, dL, porosity lattice
and geometric, classical i_c, intersection, zero-crossing mean, motion, the gap, the bulk band's
own comparison, the end layers' seepage force over a bulk grain's, wall time) and draws
reports/fig_column_height.py's figure.

  /usr/bin/python3 validation/quick_column_height.py [--bin build/bin/quicksand]
      [--layers 8,15,30,60] [--fit-from 15] [--out validation/out] [--reuse] [--plot-only]

Long: about 9 min on one core for the default columns (the 60-layer one 5 min). A line per column.

Up to 60 layers. A taller column settles under its own weight by ~1 % of a lattice spacing before
it is voxelized, and the crystal being aligned with the lattice, whole layers of grains flip
voxels together: at 100 layers (57 min) the lower half's grains take 1.07-1.09 and the upper
half's 0.94-1.01 of the median seepage force, lattice porosity 0.2664 against the geometric
0.2626, and the intersection lands at +1.6 %: no longer a homogeneous sample on the lattice.
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import qsrun

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "scenes/quick/fcc-30.toml"
GENERATOR = ROOT / "scenes/quick/make_fcc_column.py"
sys.path.insert(0, str(ROOT / "reports"))  # the figure and its fit live in the reports


def layers_arg(text):
    try:
        out = sorted({int(x) for x in text.split(",") if x.strip()})
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': a comma-separated list of integers")
    if not out or out[0] < 3:
        raise argparse.ArgumentTypeError("give layer counts >= 3 (the bulk needs a grain away from both ends)")
    return out


def end_shares(forces_csv):
    """Seepage force per unit weight of the lowest and the highest layer over the median grain's."""
    rows = list(csv.DictReader(open(forces_csv)))
    z = sorted({round(float(r["z"]), 9) for r in rows})
    ratio = sorted(float(r["fz_over_weight"]) for r in rows)
    bulk = ratio[len(ratio) // 2]
    lo = [float(r["fz_over_weight"]) for r in rows if round(float(r["z"]), 9) == z[0]]
    hi = [float(r["fz_over_weight"]) for r in rows if round(float(r["z"]), 9) == z[-1]]
    return sum(lo) / len(lo) / bulk, sum(hi) / len(hi) / bulk


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "build/bin/quicksand"))
    ap.add_argument("--layers", type=layers_arg, default=layers_arg("8,15,30,60"))
    ap.add_argument("--fit-from", type=int, default=15, help="fit the columns with at least this many layers")
    ap.add_argument("--out", default=str(ROOT / "validation/out"))
    ap.add_argument("--plot-only", action="store_true", help="redraw the figure from the CSV in --out")
    ap.add_argument("--reuse", action="store_true",
                    help="take a column's result.json from an earlier run in --out where there is one")
    a = ap.parse_args()
    out = Path(a.out)
    if a.plot_only:
        if not (out / "quick_column_height.csv").is_file():
            sys.exit(f"{out / 'quick_column_height.csv'}: not found (run the study first)")
        print(f"wrote {plot(out, a.fit_from)}")
        return
    if not Path(a.bin).is_file():
        sys.exit(f"{a.bin}: not found (make build)")
    runs = out / "quick_column_height_runs"
    runs.mkdir(parents=True, exist_ok=True)
    rows = []
    for n in a.layers:
        grains = runs / f"fcc_{n}layers.csv"
        qsrun.call(sys.executable, [GENERATOR, "--layers", n, "--out", grains], check=True, what=f"{GENERATOR.name}")
        run_dir = runs / f"L{n}"
        # LBM steps grow with the column (the pressure diffuses over its height): 60 layers need ~6e4.
        sets = [f"grains.file={grains}", f"flow.max_steps={max(100000, 2000 * n)}"]
        done = run_dir / "result.json"
        if a.reuse and done.is_file() and json.loads(done.read_text()).get("grains") == 2 * n:
            print(f"  {n} layers: reusing {done}", file=sys.stderr)
        else:
            r = qsrun.run(a.bin, SCENE, run_dir, sets)
            if not r.ok:
                sys.exit(f"{n} layers: exit {r.returncode}\n{r.stderr}")
        j = json.loads(done.read_text())
        if not j["reference_flow"]["converged"]:
            print(f"  warning: {n} layers: the reference flow did not converge", file=sys.stderr)
        ic = j["critical_gradient_analytic"]
        floor, top = end_shares(run_dir / "forces.csv")
        row = {"layers": n, "grains": j["grains"], "sample_length_m": j["sample_length"],
               "porosity_lattice": j["porosity_lattice"], "porosity_geometric": j["porosity_geometric"],
               "classical": ic, "intersection": j["critical_gradient"],
               "zero_crossing": j["critical_gradient_zero_crossing"], "motion": j["critical_gradient_motion"],
               "intersection_vs_classical": j["critical_gradient"] / ic - 1,
               "bulk_band_vs_classical": j["bulk_band"]["relative_difference"] if j.get("bulk_band") else None,
               "floor_layer_share": floor, "top_layer_share": top,
               "lbm_steps": j["reference_flow"]["lbm_steps"], "wall_time_s": j["wall_time_s"]}
        rows.append(row)
        print(f"[{len(rows)}/{len(a.layers)}] {n:3d} layers ({row['grains']} grains): dL {1e3 * row['sample_length_m']:.2f} mm, "
              f"n {row['porosity_lattice']:.4f}, classical {ic:.4f}, intersection {row['intersection']:.4f} "
              f"({100 * row['intersection_vs_classical']:+.2f} %), end layers {floor:.3f} / {top:.3f} of a bulk grain, "
              f"{row['wall_time_s']:.0f} s", flush=True)
    path = out / "quick_column_height.csv"
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    from qsreport.analysis import height_fit  # the figure's fit, one implementation
    c0, c1, _ = height_fit([r["layers"] for r in rows], [100 * r["intersection_vs_classical"] for r in rows], a.fit_from)
    if c0 is not None:
        print(f"\nintersection / classical - 1 = {c0:+.2f} % {c1:+.1f} % / layers (columns of >= {a.fit_from} layers): "
              f"an infinitely tall column gives {c0:+.2f} %")
    print(f"wrote {path}")
    png = plot(out, a.fit_from)
    if png:
        print(f"wrote {png}")


def plot(out_dir, fit_from):
    """reports/fig_column_height.py draws the CSV (the reports own the figures)."""
    try:
        import fig_column_height
    except ImportError as e:  # matplotlib missing: the table and the CSV are the result
        print(f"no plot ({e})")
        return None
    sec = fig_column_height.draw(out_dir, out_dir, fit_from)
    return sec.figures[0][0] if sec.figures else None


if __name__ == "__main__":
    main()
