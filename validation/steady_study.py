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
import re
import sys
from pathlib import Path

import numpy as np

import qsrun  # this folder is on sys.path

ROOT = Path(__file__).resolve().parents[1]

# (label, driver arguments). The trial whose arguments are the reference's is "today" for paper (the
# reference's own start); the label "today" marks it. Paper trials run to a fixed number of steps:
# a slow staggered mode (u_z alternating layer by layer, decay ~1e-4 per step at tau >= 0.7 and
# slower below) keeps the residual from falling fast, so a residual target would run for hours.
TRIALS = {
    "paper": {
        "old_tol": 1e-5,  # the quick condition's flow.tolerance before issue 14 (window rule)
        "vel_tol": 1e-3,  # the quick condition's flux tolerance (10 x flow.tolerance)
        "ref": ["tau=1"],
        "trials": [
            ("today: tau 1, from rest", None),
            ("tau 0.9", ["tau=0.9", "keep_re=1", "max_steps=16000"]),
            ("tau 0.8", ["tau=0.8", "keep_re=1", "max_steps=16000"]),
            ("tau 0.7", ["tau=0.7", "keep_re=1", "max_steps=24000"]),
            ("tau 0.6", ["tau=0.6", "keep_re=1", "max_steps=24000"]),
            ("tau 0.55", ["tau=0.55", "keep_re=1", "max_steps=13800"]),
            ("tau 0.52", ["tau=0.52", "keep_re=1", "max_steps=24000"]),
            ("tau 0.55, Kozeny-Carman start", ["tau=0.55", "keep_re=1", "start=darcy", "max_steps=3000"]),
            # the state extrapolation of the quick condition's solve (lbm/extrapolation.hpp)
            ("tau 0.8, extrapolation 3", ["tau=0.8", "keep_re=1", "extrapolate=3", "max_steps=8000"]),
            ("tau 1, extrapolation 3", ["tau=1", "keep_re=1", "extrapolate=3", "max_steps=8000"]),
            ("tau 0.8, extrapolation 5", ["tau=0.8", "keep_re=1", "extrapolate=5", "max_steps=8000"]),
        ],
    },
    "sc": {
        "old_tol": 1e-7,  # validation/sc_drag_c0125's run.tolerance (window rule)
        "vel_tol": 1e-4,  # K needs the flux as much as the force
        "ref": ["tau=1"],
        "trials": [
            ("today: tau 5, from rest", ["tau=5"]),
            ("tau 7", ["tau=7"]),
            ("tau 10", ["tau=10"]),
            ("tau 20", ["tau=20", "max_steps=3000"]),
            ("tau 5, Kozeny-Carman start", ["tau=5", "start=darcy"]),
            ("tau 5, force-balance rescale 10 x 26 steps", ["tau=5", "rescale=10", "rescale_every=26"]),
            ("tau 10, force-balance rescale x 3 windows", ["tau=10", "rescale=3"]),
            ("tau 10, force-balance rescale 10 x 26 steps", ["tau=10", "rescale=10", "rescale_every=26"]),
            ("tau 5, extrapolation 3", ["tau=5", "extrapolate=3"]),
            ("tau 10, extrapolation 3, window 52", ["tau=10", "extrapolate=3", "window=52"]),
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
    return np.frombuffer(raw[: len(raw) // dt.itemsize * dt.itemsize], dtype=dt)  # a stopped run's last record may be cut


def errors(rec, q_ref, f_ref):
    tot = np.linalg.norm(rec["f"].sum(axis=1) - f_ref.sum(axis=0), axis=1) / np.linalg.norm(f_ref.sum(axis=0))
    worst = np.linalg.norm(rec["f"] - f_ref[None], axis=2).max(axis=1) / np.linalg.norm(f_ref, axis=1).mean()
    flux = np.abs(rec["q"] - q_ref) / abs(q_ref)
    return tot, worst, flux


def steps_to(steps, err, tol):
    """The step of the first sample after the last one at or above tol (None: never below; the first
    sample's step when none is above)."""
    above = np.nonzero(err >= tol)[0]
    if len(above) == 0:
        return int(steps[0])
    i = above[-1] + 1
    return int(steps[i]) if i < len(steps) else None


def mpe(seq, k):
    """Minimal polynomial extrapolation (Cabay & Jackson 1976) of k modes from k + 2 samples."""
    u = np.diff(seq, axis=0)
    c, *_ = np.linalg.lstsq(u[:k].T, -u[k], rcond=None)
    g = np.append(c, 1.0)
    return (g[:, None] * seq[: k + 1]).sum(axis=0) / g.sum()


def mpe_steps(raw, windows, q_ref, f_ref, k, tol=1e-4):
    """Steps after which the MPE of the last k + 2 window-end states (forces and flux) stays within tol."""
    at = {int(s): i for i, s in enumerate(raw["step"])}
    idx = [at[int(s)] for s in windows if int(s) in at]
    w = raw[idx]
    x = np.concatenate([w["f"].reshape(len(w), -1), w["q"][:, None]], axis=1)
    steps, err = [], []
    for n in range(k + 1, len(w)):
        e = mpe(x[n - k - 1 : n + 1], k)
        f = e[:-1].reshape(-1, 3)
        err.append(max(np.linalg.norm(f - f_ref, axis=1).max() / np.linalg.norm(f_ref, axis=1).mean(),
                       np.linalg.norm(f.sum(axis=0) - f_ref.sum(axis=0)) / np.linalg.norm(f_ref.sum(axis=0))))
        steps.append(int(w["step"][n]))
    return steps_to(np.array(steps), np.array(err), tol) if steps else None


def run_driver(exe, args, cwd, log):
    cwd.mkdir(parents=True, exist_ok=True)
    print("  " + " ".join([Path(exe).name] + args), flush=True)
    r = qsrun.call(exe, args, cwd=cwd)
    (cwd / log).write_text(r.stdout + r.stderr)
    r.check(f"{Path(exe).name} in {cwd}")


def analyse(case, label, d, q_ref, f_ref, old_tol, vel_tol):
    rec = read_record(d / "record.bin")
    summ = json.loads(re.sub(r":\s*-?(inf|nan)\b", ": null", (d / "summary.json").read_text()))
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
    # the extrapolated rule as lbm::SteadyMonitor applies it (StopRule::extrapolated): geometric decay,
    # and twice the estimate below the tolerance, the flux's own (the quick condition: 10x) for the flux
    new, new_est = None, math.nan
    for r in trace:
        ef = max(float(r["est_total"]), float(r["est_object"]))
        if int(r.get("geometric", 0)) and 2 * ef < 1e-4 and 2 * float(r["est_velocity"]) < vel_tol:
            new, new_est = int(r["step"]), max(ef, float(r["est_velocity"]))
            break
    return {
        "case": case, "measure": label, "tau": summ["tau"], "window": summ["window"],
        "steps_fw_1e-4": steps_to(raw["step"], fw, 1e-4), "steps_flux_1e-4": steps_to(raw["step"], fl, 1e-4),
        "steps_x_fw_1e-4": steps_to(ext["step"], np.maximum(xt, xw), 1e-4),
        "steps_mpe2_fw_1e-4": mpe_steps(raw, ext["step"], q_ref, f_ref, 2),
        "steps_mpe3_fw_1e-4": mpe_steps(raw, ext["step"], q_ref, f_ref, 3),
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
    exe = (Path(a.bin) / "steady_study").resolve()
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
        if case != "paper":
            rows.append(analyse(case, "reference: tau 1 from rest", refdir, q_ref, f_ref, spec["old_tol"], spec["vel_tol"]))
        for label, args in spec["trials"]:
            d = refdir if args is None else out / case / slug(args)  # today's paper run is the reference's start
            if args is not None and not a.table_only and not (a.reuse and (d / "summary.json").exists()):
                # to a residual of 1e-9 (or max_steps): the tail shows each trial's own steady answer
                run_driver(exe, base + args + ["residual=1e-9", "record=record.bin", f"old_tol={spec['old_tol']}"], d,
                           "log.txt")
            rows.append(analyse(case, label, d, q_ref, f_ref, spec["old_tol"], spec["vel_tol"]))
    # factors against today (the first trial of each case), steps to 1e-4
    for case in {r["case"] for r in rows}:
        today = next(r for r in rows if r["case"] == case and r["measure"].startswith("today"))
        for r in rows:
            if r["case"] == case:
                for k in ("steps_fw_1e-4", "steps_x_fw_1e-4", "steps_mpe2_fw_1e-4", "steps_mpe3_fw_1e-4", "new_rule_steps",
                          "old_rule_steps"):
                    r["factor_" + k] = today["steps_fw_1e-4"] / r[k] if r.get(k) else math.nan
    out.mkdir(parents=True, exist_ok=True)
    keys = list(rows[0].keys())
    with open(out / "steady_study.csv", "w", newline="") as fh:
        wr = csv.DictWriter(fh, fieldnames=keys)
        wr.writeheader()
        wr.writerows(rows)
    lines = ["| case | measure | steps to 1e-4 (F) | factor | flux to 1e-4 | Aitken / MPE-2 / MPE-3 to 1e-4 | "
             "window rule (steps, error) | extrapolated rule 1e-4 (steps, error, estimate) | last (steps, F, flux) |",
             "|---|---|---|---|---|---|---|---|---|"]
    fmt = lambda v: "-" if v is None or (isinstance(v, float) and math.isnan(v)) else (f"{v:.1e}" if isinstance(v, float) else str(v))
    for r in rows:
        lines.append(f"| {r['case']} | {r['measure']} | {fmt(r['steps_fw_1e-4'])} | {r['factor_steps_fw_1e-4']:.2f} | "
                     f"{fmt(r['steps_flux_1e-4'])} | {fmt(r['steps_x_fw_1e-4'])} / {fmt(r['steps_mpe2_fw_1e-4'])} / "
                     f"{fmt(r['steps_mpe3_fw_1e-4'])} | {fmt(r['old_rule_steps'])}, {fmt(r['old_rule_error'])} | "
                     f"{fmt(r['new_rule_steps'])}, {fmt(r['new_rule_error'])}, {fmt(r['new_rule_estimate'])} | "
                     f"{r['final_steps']}, {fmt(r['final_fw'])}, {fmt(r['final_flux'])} |")
    (out / "steady_study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
