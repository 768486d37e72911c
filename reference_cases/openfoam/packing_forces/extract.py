"""Collect the packing runs into forces.csv and summary.json: per-grain force vectors over dp A at
each resolution, extrapolated to the zero-spacing limit, with an uncertainty per grain.
  extract.py WORK HERE

Forces: each grain patch's `forces` object (pressure + viscous, rho = 1 so kinematic p), the last
iteration, divided by dp A (dp the kinematic drop, A = lx ly): in Stokes flow at a fixed drop
this is a property of the geometry alone (independent of nu), and sum_k f_z,k = 1 is the force
balance. Extrapolation: f_k(h) = f_k,inf + C_k h^p, one observed order p common to every
component of every grain (least squares over the resolutions, p scanned), h = dx. Uncertainty
per grain: Roache's grid convergence index of the finest run, FS |f_k(finest) - f_k,inf| (the
vector difference; safety factor FS = 1.25 for an order observed on three or more grids), or,
where larger, the last change |f_k(finest) - f_k(next coarser)| (the Richardson estimate is only
credible in the asymptotic range; here the order from the norms of the changes, 1.7, and the
least-squares order, 2.4, disagree, and some slice sums change more from 12 to 16 than from 8 to
12), or, with four or more resolutions, the spread |f_k,inf - f_k,inf of the three finest alone|.
Slices: grains by centre height in SLICES equal slabs of the grain column."""
import csv
import json
import math
import re
import sys
from pathlib import Path

import numpy as np

SLICES = 4
FS = 1.25   # Roache (1997) GCI safety factor, three or more grids
work, here = Path(sys.argv[1]), Path(sys.argv[2])
box = json.loads((here / "box.json").read_text())
lx, ly, lz = box["box"]
A = lx * ly
sph = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(here / "spheres.csv", newline=""))]
ng = len(sph)
nums = lambda l: [float(v) for v in re.findall(r"[-+0-9.eE]+", l.replace("(", " ").replace(")", " "))]


def force_history(d, k):
    rows = [nums(l) for l in (d / "postProcessing" / f"force{k}" / "0" / "force.dat").read_text().splitlines()
            if l.strip() and not l.startswith("#")]
    return np.array(rows)  # iteration, total xyz, pressure xyz, viscous xyz


runs = []
for line in (work / "runs.csv").read_text().split():
    n, iters, mesh_s, wall_s = line.split(",")
    d = work / f"n{n}"
    grid = json.loads((d / "grid.json").read_text())
    dp = grid["dp_kinematic"]
    hist = [force_history(d, k) for k in range(ng)]
    it = hist[0][:, 0]
    if int(it[-1]) != int(iters):
        sys.exit(f"n = {n}: forces end at iteration {int(it[-1])}, not {iters}: the run did not finish")
    f = np.array([h[-1, 1:4] for h in hist]) / (dp * A)
    f_pres = np.array([h[-1, 4:7] for h in hist]) / (dp * A)
    i100 = int(np.argmin(np.abs(it - (it[-1] - 100))))
    f100 = np.array([h[i100, 1:4] for h in hist]) / (dp * A)
    mag = np.linalg.norm(f, axis=1)
    cm = (d / "log.checkMesh").read_text()
    runs.append({
        "cells_per_d_min": float(n), "dx": grid["dx"], "block": [grid["nx"], grid["ny"], grid["nz"]],
        "cells": int(re.search(r"cells:\s+(\d+)", cm).group(1)),
        "fluid_volume_mesh": float(re.search(r"Total volume = ([-+0-9.eE]+?)\.?\s", cm).group(1)),
        "mesh_ok": "Mesh OK." in cm, "iterations": int(iters),
        "sum_fz_over_dp_A": float(f[:, 2].sum()),
        "pressure_share_of_sum_fz": float(f_pres[:, 2].sum() / f[:, 2].sum()),
        "max_change_last_100_iterations_over_mean_f": float(np.max(np.linalg.norm(f - f100, axis=1)) / mag.mean()),
        "mesh_wall_s": float(mesh_s), "solve_wall_s": float(wall_s),
        "_f": f,
    })
runs.sort(key=lambda r: r["cells_per_d_min"])
h = np.array([r["dx"] for r in runs])
F = np.array([r["_f"] for r in runs])        # resolution, grain, component
hn = h / h[-1]                               # spacing over the finest spacing: a well-scaled basis


def fit(p, first=0):
    """Least squares f = f_inf + C (h/h_fine)^p per component over runs[first:]; returns
    (f_inf, C, residual rms)."""
    M = np.stack([np.ones_like(hn[first:]), hn[first:] ** p], 1)
    y = F[first:].reshape(len(runs) - first, -1)
    coef, *_ = np.linalg.lstsq(M, y, rcond=None)
    res = y - M @ coef
    return coef[0].reshape(ng, 3), coef[1].reshape(ng, 3), float(np.sqrt(np.mean(res ** 2)))


complete = len(runs) >= 3
extra = {}
f_inf = f3 = F[-1]
spread = np.zeros(ng)
if complete:
    ps = np.linspace(0.5, 4.0, 701)
    p_obs = float(ps[int(np.argmin([fit(p)[2] for p in ps]))])
    f_inf, C, res_rms = fit(p_obs)
    f3 = f_inf
    if len(runs) >= 4:   # the same fit on the three finest runs alone: how far the limit moves
        first = len(runs) - 3
        p3 = float(ps[int(np.argmin([fit(p, first)[2] for p in ps]))])
        f3 = fit(p3, first)[0]
        spread = np.linalg.norm(f3 - f_inf, axis=1)
        extra["observed_order_three_finest"] = p3
    # the order from the norms of the changes between the three finest runs, as a check
    d1 = np.linalg.norm(F[-2] - F[-3])
    d2 = np.linalg.norm(F[-1] - F[-2])
    g = lambda p: d1 / d2 - (h[-3] ** p - h[-2] ** p) / (h[-2] ** p - h[-1] ** p)
    try:
        from scipy.optimize import brentq
        p_norm = float(brentq(g, 0.2, 8.0))
    except Exception:
        p_norm = None
    extra.update({"observed_order": p_obs,
                  "observed_order_rule": "least squares over all resolutions and all components, one p",
                  "fit_residual_rms_over_mean_f": res_rms / float(np.mean(np.linalg.norm(f_inf, axis=1))),
                  "observed_order_from_norms_three_finest": p_norm})
gci = FS * np.linalg.norm(F[-1] - f_inf, axis=1)
last = np.linalg.norm(F[-1] - F[-2], axis=1) if len(runs) >= 2 else np.zeros(ng)
unc = np.maximum(np.maximum(gci, spread), last)
mean_mag = float(np.mean(np.linalg.norm(f_inf, axis=1)))
extra.update({"gci_rms_over_mean_f": float(np.sqrt(np.mean(gci ** 2)) / mean_mag),
              "extrapolation_spread_rms_over_mean_f": float(np.sqrt(np.mean(spread ** 2)) / mean_mag),
              "last_change_rms_over_mean_f": float(np.sqrt(np.mean(last ** 2)) / mean_mag)})

# slices of the grain column by centre height
z0, z1 = box["grain_bottom"], box["grain_top"]
edges = [z0 + (z1 - z0) * i / SLICES for i in range(SLICES + 1)]
slice_of = [min(SLICES - 1, int((s["z"] - z0) / (z1 - z0) * SLICES)) for s in sph]
slices = []
for j in range(SLICES):
    ids = [k for k in range(ng) if slice_of[k] == j]
    slices.append({"slice": j, "z_min": edges[j], "z_max": edges[j + 1], "grains": ids,
                   "sum_fz_per_resolution": {f"{r['cells_per_d_min']:g}": float(r["_f"][ids, 2].sum()) for r in runs},
                   "sum_fz_extrapolated": float(f_inf[ids, 2].sum()),
                   "uncertainty": float(max(FS * abs(F[-1][ids, 2].sum() - f_inf[ids, 2].sum()),
                                            abs(f3[ids, 2].sum() - f_inf[ids, 2].sum()),
                                            abs(F[-1][ids, 2].sum() - F[-2][ids, 2].sum()) if len(runs) >= 2 else 0.0))})

with open(here / "forces.csv", "w", newline="") as fh:
    w = csv.writer(fh)
    tags = [f"{r['cells_per_d_min']:g}" for r in runs]
    w.writerow(["id", "x", "y", "z", "d"] + [f"f{c}_n{t}" for t in tags for c in "xyz"] +
               ["fx_inf", "fy_inf", "fz_inf", "uncertainty"])
    for k, s in enumerate(sph):
        w.writerow([k] + [f"{s[c]:.9e}" for c in "xyzd"] + [f"{v:.8e}" for r in runs for v in r["_f"][k]] +
                   [f"{v:.8e}" for v in f_inf[k]] + [f"{unc[k]:.8e}"])

for r in runs:
    del r["_f"]
nu = float(re.search(r"nu\s+([-+0-9.eE]+);", (here / "case/constant/transportProperties").read_text()).group(1))
summary = {
    "case": "openfoam/packing_forces: Stokes flow through a small deposited packing, per-grain force vectors",
    "tool": "OpenFOAM v1912: blockMesh, snappyHexMesh (level 0 castellation + snapping), simpleFoam (SIMPLEC, laminar)",
    "complete": bool(complete),
    "force_unit": "dp A: every force in forces.csv and here is F / (dp A), dp = p_in - p_out (the drop along +z, "
                  "flow upward), A = lx ly; a property of the geometry in Stokes flow",
    "dp_kinematic": 1.0, "rho": 1.0, "nu": nu, "mu": nu * 1.0, "A": A, "box": box["box"],
    "shrink": box["shrink"], "buffer": box["buffer"], "grains": ng, "d_min": box["d_min"], "d_max": box["d_max"],
    "grain_bottom": z0, "grain_top": z1,
    "min_gap_between_grains": box["min_gap_between_grains"], "min_gap_to_lateral_faces": box["min_gap_to_lateral_faces"],
    "fluid_volume_nominal": lx * ly * lz - box["solid_volume"],
    "runs": runs,
    "sum_fz_over_dp_A": {f"{r['cells_per_d_min']:g}": r["sum_fz_over_dp_A"] for r in runs},
    **extra,
    "sum_fz_extrapolated": float(f_inf[:, 2].sum()),
    "mean_grain_force_magnitude_extrapolated": mean_mag,
    "uncertainty_rule": "per grain max(1.25 |f(finest) - f_inf| (Roache GCI), |f(finest) - f(next coarser)| (last change), |f_inf - f_inf of the three finest runs| (4+ runs)), vectors; slices the same on the sums of f_z",
    "uncertainty_rms_over_mean_f": float(np.sqrt(np.mean(unc ** 2)) / mean_mag),
    "uncertainty_max_over_mean_f": float(unc.max() / mean_mag),
    "slices": slices,
}
(here / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
for r in runs:
    print("n=%g cells=%d sumFz/(dpA)=%.6f dF100=%.1e mesh %.0f s solve %.0f s" % (
        r["cells_per_d_min"], r["cells"], r["sum_fz_over_dp_A"], r["max_change_last_100_iterations_over_mean_f"],
        r["mesh_wall_s"], r["solve_wall_s"]))
print("order", extra.get("observed_order"), "norm order", extra.get("observed_order_from_norms_three_finest"),
      "u_rms/|f| %.4f" % summary["uncertainty_rms_over_mean_f"], "complete", complete)
