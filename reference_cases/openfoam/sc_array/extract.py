"""Collect the simple cubic runs into summary.json: K per solid fraction and resolution,
Richardson extrapolation where three resolutions exist, error against Zick & Homsy (1982).

K = F / (6 pi mu a U), F = G V_cell (the drag per sphere of the pressure-driven problem; the
body force f = G/rho stands in for the mean pressure gradient), U = (1/V_cell) int_fluid u_x dV
(superficial). rho = 1, nu = 1, f = 1, V_cell = 1. Check: the sphere patch force must equal
f V_fluid (with a body force the fluid carries part of the drive itself).
"""
import json
import math
import re
import sys
from pathlib import Path

import numpy as np

work, here = Path(sys.argv[1]), Path(sys.argv[2])
ZH = {round(float(c), 4): float(k) for c, k in
      (l.split(",") for l in (Path(__file__).parent / "zick-homsy-1982-simple-cubic.csv").read_text().split()[1:])}
F_BODY, NU, V_CELL = 1.0, 1.0, 1.0


def last_vec(path):
    rows = [l for l in path.read_text().splitlines() if l.strip() and not l.startswith("#")]
    nums = lambda l: [float(v) for v in re.findall(r"[-+0-9.eE]+", l.replace("(", " ").replace(")", " "))]
    return nums(rows[-1]), [nums(l) for l in rows]


cases = []
for line in (work / "runs.csv").read_text().split():
    c, n, iters, r, wall = line.split(",")
    c, n, iters, r, wall = float(c), int(n), int(iters), float(r), float(wall)
    d = work / ("c%s_n%d" % (line.split(",")[0], n))
    flow, hist = last_vec(next((d / "postProcessing" / "flowRate").glob("*/volFieldValue.dat")))
    force, _ = last_vec(next((d / "postProcessing" / "sphereForce").glob("*/force.dat")))
    U = flow[1] / V_CELL
    # relative change of U over the last 100 iterations: how converged the fixed count is
    u_hist = {int(h[0]): h[1] for h in hist}
    it_last = max(u_hist)
    prev = u_hist.get(it_last - 100)
    du = abs(U - prev / V_CELL) / U if prev else None
    cm = (d / "log.checkMesh").read_text()
    v_fluid = float(re.search(r"Total volume = ([-+0-9.eE]+?)\.?\s", cm).group(1))
    ncells = int(re.search(r"cells:\s+(\d+)", cm).group(1))
    K = F_BODY * V_CELL / (6 * math.pi * NU * r * U)
    cases.append({
        "solid_fraction": c, "cells_per_edge": n, "iterations": iters, "radius": r, "cells": ncells,
        "superficial_velocity": U, "K": K,
        "K_zick_homsy": ZH.get(round(c, 4)), "error_vs_zick_homsy": K / ZH[round(c, 4)] - 1 if round(c, 4) in ZH else None,
        "sphere_patch_force_x": force[1], "patch_force_over_f_V_fluid": force[1] / (F_BODY * v_fluid),
        "fluid_volume_mesh": v_fluid, "fluid_volume_nominal": 1 - c,
        "relative_change_U_last_100_iterations": du,
        "wall_time_s": wall,
    })

richardson = []
for c in sorted({k["solid_fraction"] for k in cases}):
    rs = sorted((k for k in cases if k["solid_fraction"] == c), key=lambda k: k["cells_per_edge"])
    if len(rs) < 3:
        continue
    (n1, k1), (n2, k2), (n3, k3) = [(k["cells_per_edge"], k["K"]) for k in rs[-3:]]
    entry = {"solid_fraction": c, "cells_per_edge": [n1, n2, n3], "K": [k1, k2, k3]}
    # observed order from three grids (ratios need not be equal): solve (k2-k1)/(k3-k2) for p
    h = np.array([1 / n1, 1 / n2, 1 / n3])
    f = lambda p: (k2 - k1) / (k3 - k2) - (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p)
    try:
        from scipy.optimize import brentq
        p = brentq(f, 0.3, 6.0)
        k_inf = k3 + (k3 - k2) * h[2] ** p / (h[1] ** p - h[2] ** p)
        entry.update({"observed_order": p, "K_extrapolated": k_inf})
    except Exception as exc:
        entry["observed_order_error"] = str(exc)
    # with the formal order 2 from the two finest grids
    k2nd = k3 + (k3 - k2) * h[2] ** 2 / (h[1] ** 2 - h[2] ** 2)
    entry["K_extrapolated_order2"] = k2nd
    zh = ZH.get(round(c, 4))
    if zh:
        entry["K_zick_homsy"] = zh
        if "K_extrapolated" in entry:
            entry["error_extrapolated_vs_zick_homsy"] = entry["K_extrapolated"] / zh - 1
        entry["error_extrapolated_order2_vs_zick_homsy"] = k2nd / zh - 1
    richardson.append(entry)

summary = {
    "case": "Stokes flow through a simple cubic array of spheres, one sphere per periodic unit cell",
    "tool": "OpenFOAM v1912: blockMesh, snappyHexMesh (level 0 castellation + snapping), simpleFoam (SIMPLEC)",
    "normalization": "Zick & Homsy 1982: F = 6 pi mu a U K, F = G V_cell the total drag per sphere, "
                     "U superficial velocity; body force f = 1 stands in for G (rho = nu = 1, V_cell = 1)",
    "reference": "zick-homsy-1982-simple-cubic.csv (copy of shared/reference)",
    "cases": cases,
    "richardson": richardson,
    "richardson_note": "needs three resolutions of one solid fraction; absent where fewer were run",
}
(here / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
for k in cases:
    print("c=%.3f N=%d K=%.4f (Z&H %.3f, %+.2f%%) patch/fVf=%.5f dU100=%.1e wall=%.0f s" % (
        k["solid_fraction"], k["cells_per_edge"], k["K"], k["K_zick_homsy"], 100 * k["error_vs_zick_homsy"],
        k["patch_force_over_f_V_fluid"], k["relative_change_U_last_100_iterations"] or -1, k["wall_time_s"]))
for e in richardson:
    print("Richardson", e)
