"""Collect the finite-Reynolds simple cubic runs into summary.json.

Per run (solid fraction c, cells per edge N, body force f): the superficial velocity U, the drag
K = F / (6 pi mu a U) with F = G V_cell (as ../sc_array: rho = nu = 1, V_cell = 1, G = f), the
Reynolds number Re = U d / nu on the diameter d = 2a, and the inertial increase
K(f) / K(f = 1) - 1 on the same mesh (f = 1 is Re 0.014: Stokes to 1e-4). Per drive, the
increase on the two meshes and its order-2 Richardson estimate of the 48^3 error,
|inc_48 - inc_32| / ((48/32)^2 - 1).
"""
import json
import math
import re
import sys
from pathlib import Path

work, here = Path(sys.argv[1]), Path(sys.argv[2])


def last_vec(path):
    rows = [l for l in path.read_text().splitlines() if l.strip() and not l.startswith("#")]
    nums = lambda l: [float(v) for v in re.findall(r"[-+0-9.eE]+", l.replace("(", " ").replace(")", " "))]
    return nums(rows[-1]), [nums(l) for l in rows]


runs = []
for line in (work / "runs.csv").read_text().split():
    c, n, iters, f, r, wall = line.split(",")
    d = work / ("c%s_n%s_f%s" % (c, n, f))
    c, n, iters, f, r, wall = float(c), int(n), int(iters), float(f), float(r), float(wall)
    flow, hist = last_vec(next((d / "postProcessing" / "flowRate").glob("*/volFieldValue.dat")))
    force, _ = last_vec(next((d / "postProcessing" / "sphereForce").glob("*/force.dat")))
    U = flow[1]
    u_hist = {int(h[0]): h[1] for h in hist}
    prev = u_hist.get(max(u_hist) - 100)
    v_fluid = float(re.search(r"Total volume = ([-+0-9.eE]+?)\.?\s", (d / "log.checkMesh").read_text()).group(1))
    runs.append({
        "solid_fraction": c, "cells_per_edge": n, "body_force": f, "iterations": iters, "radius": r,
        "superficial_velocity": U, "K": f / (6 * math.pi * r * U), "reynolds": U * 2 * r,
        # with a body force the sphere carries f V_fluid (the fluid takes the rest of G V_cell itself)
        "patch_force_over_f_V_fluid": force[1] / (f * v_fluid),
        "relative_change_U_last_100_iterations": abs(U - prev) / U if prev else None,
        "wall_time_s": wall,
    })

stokes = {(k["solid_fraction"], k["cells_per_edge"]): k["K"] for k in runs if k["body_force"] == 1}
for k in runs:
    k0 = stokes.get((k["solid_fraction"], k["cells_per_edge"]))
    k["increase"] = k["K"] / k0 - 1 if k0 else None

drives = []
for c, f in sorted({(k["solid_fraction"], k["body_force"]) for k in runs if k["body_force"] != 1}):
    by_n = {k["cells_per_edge"]: k for k in runs if k["solid_fraction"] == c and k["body_force"] == f}
    e = {"solid_fraction": c, "body_force": f}
    if 32 in by_n and 48 in by_n and by_n[48]["increase"] is not None and by_n[32]["increase"] is not None:
        i32, i48 = by_n[32]["increase"], by_n[48]["increase"]
        e.update({"reynolds": by_n[48]["reynolds"], "K": by_n[48]["K"], "increase": i48, "increase_32": i32,
                  "increase_error_48": abs(i48 - i32) / ((48 / 32) ** 2 - 1)})
    drives.append(e)

summary = {
    "case": "Steady Navier-Stokes flow through a simple cubic array of spheres at Re_d 1 to 10, one sphere per periodic cell",
    "tool": "OpenFOAM v1912: blockMesh, snappyHexMesh (level 0), simpleFoam (SIMPLEC, div(phi,U) bounded Gauss linear)",
    "normalization": "K = F / (6 pi mu a U), F = G V_cell, U superficial; Re = U d / nu; increase = K(f) / K(f = 1) - 1 on the same mesh; "
                     "drive: body force f (rho = nu = 1, unit cell), i.e. f = G L^3 / (rho nu^2)",
    "runs": runs,
    "drives": drives,
}
(here / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
for k in runs:
    print("c=%.3f N=%d f=%g Re=%.3f K=%.4f increase=%s patch/fVf=%.6f dU100=%.1e wall=%.0f s" % (
        k["solid_fraction"], k["cells_per_edge"], k["body_force"], k["reynolds"], k["K"],
        "%.5f" % k["increase"] if k["increase"] is not None else "-", k["patch_force_over_f_V_fluid"],
        k["relative_change_U_last_100_iterations"] or -1, k["wall_time_s"]))
for e in drives:
    print("drive", e)
