#!/usr/bin/python3
"""quicksand's own discretization error on this case, the error model of case.toml's bounds:
runs the scene at several nodes per d_min (or reads runs already made), extrapolates the per-grain
force vectors to the zero-spacing limit as the OpenFOAM reference does (f(N) = f_inf + C N^-p,
one p for every component of every grain, least squares), and fits the distance of each run to
that limit, e(N) = c N^-q (q the scheme's claimed order, c the envelope of the runs), for the rms per-grain |f(N) - f_inf| / mean |f_inf| and for the worst
z-slice's relative error of sum F_z (the reference's slices).
  qs_convergence.py --bin build-steady/bin/quicksand --out DIR [--scheme S] [--nodes 8 12 16 24]
Runs with OMP_NUM_THREADS as set by the caller; an existing DIR/n<N>_<scheme>/result.json is reused."""
import argparse
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import qsrun  # noqa: E402
REF = HERE.parents[1] / "reference_cases" / "openfoam" / "packing_forces"

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--bin", required=True)
ap.add_argument("--out", required=True)
ap.add_argument("--scheme", default="halfway_bounce_back")
ap.add_argument("--nodes", type=float, nargs="+", default=[8, 12, 16, 24])
a = ap.parse_args()
ns = sorted(a.nodes)
F = []
for n in ns:
    d = Path(a.out) / f"n{n:g}_{a.scheme}"
    if not (d / "result.json").exists() or not json.loads((d / "result.json").read_text()).get("complete", True):
        r = qsrun.run(a.bin, HERE / "scene.toml", d, [f"lattice.nodes_per_d_min={n:g}",
                                                      f'lattice.solid_boundary="{a.scheme}"'], check=True)
        sys.stdout.write(r.stdout)  # what the solver printed (its warnings), as when it wrote to the terminal
        sys.stderr.write(r.stderr)
    r = json.loads((d / "result.json").read_text())
    dpa = r["pressure_drop"] * r["geometry"]["box"][0] * r["geometry"]["box"][1]
    rows = list(csv.DictReader(open(d / "forces.csv", newline="")))
    F.append([[float(x[c]) / dpa for c in ("fx", "fy", "fz")] for x in rows])
    print(f"N = {n:g}: {r['steps']} steps, {r['wall_time_s']:.1f} s, balance error {r['force_balance_error']:.2e}")
F = np.array(F)
hn = ns[-1] / np.array(ns)


def fit(p):
    M = np.stack([np.ones_like(hn), hn ** p], 1)
    y = F.reshape(len(ns), -1)
    coef, *_ = np.linalg.lstsq(M, y, rcond=None)
    return coef[0].reshape(F.shape[1:]), float(np.sqrt(np.mean((y - M @ coef) ** 2)))


ps = np.linspace(0.5, 4.0, 701)
p = float(ps[int(np.argmin([fit(q)[1] for q in ps]))])
f_inf, res = fit(p)
mean_f = float(np.mean(np.linalg.norm(f_inf, axis=1)))
slices = json.loads((REF / "summary.json").read_text())["slices"]
e_rms = [float(np.sqrt(np.mean(np.sum((f - f_inf) ** 2, 1))) / mean_f) for f in F]
e_sl = [max(abs(f[s["grains"], 2].sum() / f_inf[s["grains"], 2].sum() - 1) for s in slices) for f in F]
out = {"scheme": a.scheme, "nodes_per_d_min": ns, "observed_order": p, "fit_residual_rms_over_mean_f": res / mean_f,
       "rms_error": e_rms, "worst_slice_error": e_sl}
# e(N) = c N^-q through all runs but the finest (whose distance to a limit fitted through it is
# small by construction)
for key, e in (("rms_model", e_rms), ("slice_model", e_sl)):
    x, y = np.log(ns[:-1]), np.log(e[:-1])
    q = -float(np.polyfit(x, y, 1)[0])
    c = float(math.exp(np.mean(y + q * x)))
    out[key + "_power_fit"] = [c, q]     # least squares through all runs but the finest
    # what case.toml uses: the scheme's claimed order for curved walls (1 for halfway bounce-back,
    # `quicksand schemes`), with the constant of the envelope of every measured run
    claimed = {"halfway_bounce_back": 1.0, "bouzidi": 2.0}.get(a.scheme, 1.0)
    out[key] = [float(max(ei * n ** claimed for ei, n in zip(e, ns))), claimed]
print(json.dumps(out, indent=1))
