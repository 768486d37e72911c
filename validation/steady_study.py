#!/usr/bin/python3
"""Issue 14: steady state in fewer LBM steps, measured against a reference solved to a window
residual of 1e-10.

Two cases (tests/unit/coupling/steady_study.cpp, the driver, builds them):
  paper  the quick condition's reference solve on the paper scene at 8 nodes per d_min (48 x 48 x
         119, the body force in the slab at the automatic reference gradient), on the packing at
         rest that `quicksand run scenes/quick/paper-200.toml` writes (spheres.csv);
  sc     the simple cubic array c = 0.125 at 32 nodes per diameter (52^3, periodic, body force).
Forces are in units of the drive (F_k / G, lattice units: tau-independent with TRT at fixed
Lambda), so every trial is compared with the tau = 1 reference:
  total  |sum F - sum F_ref| / |sum F_ref|
  worst  max_k |F_k - F_ref,k| / mean_k |F_ref,k|   (vector norms; the mean over the objects)
  flux   |q - q_ref| / |q_ref|, q = nu sum u_z / (G cells) (the permeability's numerator)
"steps to 1e-4" is the step after which max(total, worst) stays below 1e-4 (sampled every 10
steps); "x" is the same for the extrapolated (Aitken) forces of lbm::SteadyMonitor, sampled at
window ends; "rule" is where a stop rule fires and the true error there.

  /usr/bin/python3 validation/steady_study.py [--bin build/bin] [--out validation/out/steady_study]
      [--spheres out/paper-200/spheres.csv] [--case paper,sc] [--reuse] [--table-only]

Long: the two tau = 1 references take ~40 000 and ~19 000 steps (about an hour each on a loaded
2-core machine); every trial is recorded (forces every 10 steps) and analysed afterwards, so
--reuse redoes only the table. Writes OUT/steady_study.csv and OUT/steady_study.md.
"""
import argparse
import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

# (label, driver arguments). The first trial of a case is "today".
TRIALS = {
    "paper": {
        "old_tol": 1e-5,  # the quick condition's flow.tolerance before issue 14 (window rule)
        "ref": ["tau=1"],
        "trials": [
            ("today: tau 1, from rest", ["tau=1"]),
            ("tau 0.6", ["tau=0.6", "keep_re=1"]),
            ("tau 0.55", ["tau=0.55", "keep_re=1"]),
            ("tau 0.52", ["tau=0.52", "keep_re=1"]),
            ("tau 0.55, fixed drive (Re x 100)", ["tau=0.55"]),
            ("tau 0.55, Kozeny-Carman start", ["tau=0.55", "keep_re=1", "start=darcy"]),
        ],
    },
    "sc": {
        "old_tol": 1e-7,  # validation/sc_drag_c0125's run.tolerance (window rule)
        "ref": ["tau=1"],
        "trials": [
            ("today: tau 5, from rest", ["tau=5"]),
            ("tau 7", ["tau=7"]),
            ("tau 10", ["tau=10"]),
            ("tau 20", ["tau=20"]),
            ("tau 5, Kozeny-Carman start", ["tau=5", "start=darcy"]),
            ("tau 10, force-balance rescale x3", ["tau=10", "rescale=3"]),
            ("tau 10, force-balance rescale 10 x 26 steps", ["tau=10", "rescale=10", "rescale_every=26"]),
        ],
    },
}
CASE_ARGS = {"paper": ["case=paper", "nodes=8"], "sc": ["case=sc", "nodes=32", "fraction=0.125"]}


def slug(args):
    return "_".join(a.replace("=", "") for a in args) or "default"


def read_ref(path):
    q, f = None, []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        if line.startswith("q,"):
            q = float(line[2:])
        else:
            f.append([float(x) for x in line.split(",")])
    return q, np.array(f)


def read_record(path):
    raw = open(path, "rb").read()
    n = int(np.frombuffer(raw[16:24], dtype=np.int64)[0])
    dt = np.dtype([("step", np.int64), ("kind", np.int64), ("n", np.int64), ("q", np.float64), ("f", np.float64, (n, 3))])
    return np.frombuffer(raw, dtype=dt)


def errors(rec, q_ref, f_ref):
    tot = np.linalg.norm(rec["f"].sum(axis=1) - f_ref.sum(axis=0), axis=1) / np.linalg.norm(f_ref.sum(axis=0))
    worst = np.linalg.norm(rec["f"] - f_ref[None], axis=2).max(axis=1) / np.linalg.norm(f_ref, axis=1).mean()
    flux = np.abs(rec["q"] - q_ref) / abs(q_ref)
    return tot, worst, flux


def steps_to(steps, err, tol):
    """The step of the first sample after the last one at or above tol (None: never below)."""
    above = np.nonzero(err >= tol)[0]
    if len(above) == 0:
        return 0
    i = above[-1] + 1
    return int(steps[i]) if i < len(steps) else None


def run_driver(exe, args, cwd, log):
    cwd.mkdir(parents=True, exist_ok=True)
    print("  " + " ".join([Path(exe).name] + args), flush=True)
    with open(cwd / log, "w") as out:
        subprocess.run([str(exe)] + args, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, check=True)


def analyse(case, label, d, q_ref, f_ref, old_tol):
    rec = read_record(d / "record.bin")
    summ = json.load(open(d / "summary.json"))
    raw, ext = rec[rec["kind"] == 0], rec[rec["kind"] == 1]
    t, w, fl = errors(raw, q_ref, f_ref)
    fw = np.maximum(t, w)
    xt, xw, xfl = errors(ext, q_ref, f_ref)
    trace = list(csv.DictReader(open(d / "trace.csv")))
    at = {int(s): i for i, s in enumerate(raw["step"])}

    def err_at(step):
        return float(fw[at[step]]) if step is not None and step in at else math.nan

    # the stop rules, from the monitor's windows: the window rule at old_tol, the extrapolated at 1e-4
    old = next((int(r["step"]) for r in trace if float(r["residual"]) < old_tol), None)
    new = summ["new_stop"] if summ["new_stop"] > 0 else None
    new_est = summ["new_estimate"] if new else math.nan
    return {
        "case": case, "measure": label, "tau": summ["tau"], "window": summ["window"],
        "steps_fw_1e-4": steps_to(raw["step"], fw, 1e-4), "steps_flux_1e-4": steps_to(raw["step"], fl, 1e-4),
        "steps_x_fw_1e-4": steps_to(ext["step"], np.maximum(xt, xw), 1e-4),
        "old_rule_steps": old, "old_rule_error": err_at(old),
        "new_rule_steps": new, "new_rule_error": err_at(new), "new_rule_estimate": new_est,
        "final_steps": int(raw["step"][-1]), "final_fw": float(fw[-1]), "final_flux": float(fl[-1]),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "build/bin"))
    ap.add_argument("--out", default=str(ROOT / "validation/out/steady_study"))
    ap.add_argument("--spheres", default=str(ROOT / "out/paper-200/spheres.csv"),
                    help="the paper scene's packing at rest (quicksand run scenes/quick/paper-200.toml writes it)")
    ap.add_argument("--case", default="paper,sc")
    ap.add_argument("--reuse", action="store_true", help="keep every run whose summary.json exists")
    ap.add_argument("--table-only", action="store_true")
    a = ap.parse_args()
    exe = Path(a.bin) / "steady_study"
    out = Path(a.out)
    rows = []
    for case in a.case.split(","):
        spec = TRIALS[case]
        base = CASE_ARGS[case] + ([f"spheres={Path(a.spheres).resolve()}"] if case == "paper" else [])
        refdir = out / case / ("ref_" + slug(spec["ref"]))
        if not a.table_only and not (a.reuse and (refdir / "ref.csv").exists()):
            run_driver(exe, base + spec["ref"] + ["ref_out=ref.csv", "record=record.bin", f"old_tol={spec['old_tol']}"],
                       refdir, "log.txt")
        q_ref, f_ref = read_ref(refdir / "ref.csv")
        rows.append(analyse(case, "reference (tau 1, residual 1e-10)", refdir, q_ref, f_ref, spec["old_tol"]))
        for label, args in spec["trials"]:
            d = refdir if args == spec["ref"] else out / case / slug(args)  # today's paper run is the reference's start
            if not a.table_only and not (a.reuse and (d / "summary.json").exists()):
                # to a residual of 1e-9: the tail shows each trial's own steady answer against the reference's
                run_driver(exe, base + args + ["residual=1e-9", "record=record.bin", f"old_tol={spec['old_tol']}"], d,
                           "log.txt")
            rows.append(analyse(case, label, d, q_ref, f_ref, spec["old_tol"]))
    # factors against today (the first trial of each case), steps to 1e-4
    for case in {r["case"] for r in rows}:
        today = next(r for r in rows if r["case"] == case and r["measure"].startswith("today"))
        for r in rows:
            if r["case"] == case:
                for k in ("steps_fw_1e-4", "steps_x_fw_1e-4", "new_rule_steps", "old_rule_steps"):
                    r["factor_" + k] = today["steps_fw_1e-4"] / r[k] if r.get(k) else math.nan
    out.mkdir(parents=True, exist_ok=True)
    keys = list(rows[0].keys())
    with open(out / "steady_study.csv", "w", newline="") as fh:
        wr = csv.DictWriter(fh, fieldnames=keys)
        wr.writeheader()
        wr.writerows(rows)
    lines = ["| case | measure | steps to 1e-4 (F) | x today | flux | Aitken | window rule (steps, error) | "
             "extrapolated rule 1e-4 (steps, error, estimate) | answer vs ref (F, flux) |",
             "|---|---|---|---|---|---|---|---|---|"]
    fmt = lambda v: "-" if v is None or (isinstance(v, float) and math.isnan(v)) else (f"{v:.2e}" if isinstance(v, float) else str(v))
    for r in rows:
        lines.append(f"| {r['case']} | {r['measure']} | {fmt(r['steps_fw_1e-4'])} | {r['factor_steps_fw_1e-4']:.2f} | "
                     f"{fmt(r['steps_flux_1e-4'])} | {fmt(r['steps_x_fw_1e-4'])} | {fmt(r['old_rule_steps'])}, "
                     f"{fmt(r['old_rule_error'])} | {fmt(r['new_rule_steps'])}, {fmt(r['new_rule_error'])}, "
                     f"{fmt(r['new_rule_estimate'])} | {fmt(r['final_fw'])}, {fmt(r['final_flux'])} |")
    (out / "steady_study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
