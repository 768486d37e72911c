"""Collect the finite-Re packing runs into summary.json.
  extract.py WORK HERE

Per run (cells per d_min n, kinematic drop dp): the superficial velocity U = (1/V_box) int U_z dV
(function object flowRate), the Reynolds number on d_min, Re = U d_min / nu, the force balance
sum F_z / (dp A) (must be 1: finite volumes conserve momentum), each grain's force over dp A, and
the convergence of the fixed iteration count (relative change of U over the last 100).
Per drive on each mesh, against the dp = 1 run of the same mesh (Re 1e-4, creeping flow):
  drag increase  (dp / U) / (dp_1 / U_1) - 1, the packing's resistance rising with Re (the
                 Forchheimer term; the mesh's surface error is common to both runs and cancels);
  slice shares   each of SLICES z-slabs' sum F_z over dp A, minus the creeping flow's: how the
                 fixed total is redistributed over the column.
Per drive, the finer mesh's increase with its uncertainty: Roache's grid convergence index for
two grids, FS |inc_12 - inc_8| / (r^p - 1) with the safety factor FS = 3 of a two-grid study, r =
1.5 and the scheme's formal order p = 2 (the level-0 snapped mesh is not shown to be in the
asymptotic range, ../packing_forces/README.md, so no observed order is used)."""
FS_TWO_GRIDS, ORDER = 3.0, 2.0
import csv
import json
import re
import sys
from pathlib import Path

import numpy as np

SLICES = 4
work, here = Path(sys.argv[1]), Path(sys.argv[2])
base = here.parent / "packing_forces"
box = json.loads((base / "box.json").read_text())
lx, ly, lz = box["box"]
A, V = lx * ly, lx * ly * lz
sph = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(base / "spheres.csv", newline=""))]
nu = float(re.search(r"^nu\s+([-+0-9.eE]+);", (base / "case/constant/transportProperties").read_text(), re.M).group(1))
nums = lambda l: [float(v) for v in re.findall(r"[-+0-9.eE]+", l.replace("(", " ").replace(")", " "))]
zc = np.array([s["z"] for s in sph])
edges = np.linspace(box["grain_bottom"], box["grain_top"], SLICES + 1)
slice_of = np.clip(np.searchsorted(edges, zc, side="right") - 1, 0, SLICES - 1)


def table(path):
    return np.array([nums(l) for l in path.read_text().splitlines() if l.strip() and not l.startswith("#")])


runs = []
for line in (work / "runs.csv").read_text().split():
    n, iters, dp, wall = line.split(",")
    d = work / f"n{n}_dp{dp}"
    n, iters, dp = float(n), int(iters), float(dp)
    flow = table(next((d / "postProcessing" / "flowRate").glob("*/volFieldValue.dat")))
    if int(flow[-1, 0]) != iters:
        sys.exit(f"{d}: flowRate ends at iteration {int(flow[-1, 0])}, not {iters}")
    U = flow[-1, 3] / V
    i100 = int(np.argmin(np.abs(flow[:, 0] - (flow[-1, 0] - 100))))
    f = np.array([table(d / "postProcessing" / f"force{k}" / "0" / "force.dat")[-1, 1:4] for k in range(len(sph))]) / (dp * A)
    runs.append({"cells_per_d_min": n, "dp_kinematic": dp, "iterations": iters, "superficial_velocity": U,
                 "reynolds_d_min": U * box["d_min"] / nu, "sum_fz_over_dp_A": float(f[:, 2].sum()),
                 "slice_fz_over_dp_A": [float(f[slice_of == s, 2].sum()) for s in range(SLICES)],
                 "relative_change_U_last_100_iterations": abs(U - flow[i100, 3] / V) / abs(U), "wall_time_s": float(wall)})

for r in runs:
    b = next((q for q in runs if q["cells_per_d_min"] == r["cells_per_d_min"] and q["dp_kinematic"] == 1), None)
    r["drag_increase"] = (r["dp_kinematic"] / r["superficial_velocity"]) / (1 / b["superficial_velocity"]) - 1 if b else None
    r["slice_share_change"] = [a - c for a, c in zip(r["slice_fz_over_dp_A"], b["slice_fz_over_dp_A"])] if b else None

drives = []
for dp in sorted({r["dp_kinematic"] for r in runs if r["dp_kinematic"] != 1}):
    rs = sorted((r for r in runs if r["dp_kinematic"] == dp and r["drag_increase"] is not None), key=lambda r: r["cells_per_d_min"])
    if len(rs) < 2:
        continue
    fine, coarse = rs[-1], rs[-2]
    drives.append({"dp_kinematic": dp, "drive_number": dp * box["d_min"] ** 2 / nu ** 2, "reynolds_d_min": fine["reynolds_d_min"],
                   "cells_per_d_min": fine["cells_per_d_min"], "drag_increase": fine["drag_increase"],
                   "drag_increase_coarser": coarse["drag_increase"],
                   "drag_increase_uncertainty": FS_TWO_GRIDS * abs(fine["drag_increase"] - coarse["drag_increase"])
                   / ((fine["cells_per_d_min"] / coarse["cells_per_d_min"]) ** ORDER - 1),
                   "slice_share_change": fine["slice_share_change"],
                   "slice_share_change_uncertainty": [FS_TWO_GRIDS * abs(a - c) / ((fine["cells_per_d_min"] / coarse["cells_per_d_min"]) ** ORDER - 1)
                                                      for a, c in zip(fine["slice_share_change"], coarse["slice_share_change"])]})

summary = {
    "case": "openfoam/packing_forces_inertial: the 24-grain packing of ../packing_forces at Re 3 and 9 on d_min",
    "tool": "OpenFOAM v1912: blockMesh, snappyHexMesh (level 0), simpleFoam (SIMPLEC, div(phi,U) bounded Gauss linear)",
    "normalization": "drive_number = dp d_min^2 / (rho nu^2) (kinematic dp here, rho = 1): the number a quicksand scene matches; "
                     "drag_increase = (dp/U)/(dp_1/U_1) - 1 on one mesh; slice shares: sum F_z over dp A per z-slab",
    "nu": nu, "d_min": box["d_min"], "slices": SLICES, "slice_edges": edges.tolist(),
    "runs": runs, "drives": drives,
}
(here / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
for r in runs:
    print("n=%g dp=%g Re=%.3f U=%.4e inc=%s sumFz=%.6f dU100=%.1e wall=%.0f s" % (
        r["cells_per_d_min"], r["dp_kinematic"], r["reynolds_d_min"], r["superficial_velocity"],
        "%.5f" % r["drag_increase"] if r["drag_increase"] is not None else "-", r["sum_fz_over_dp_A"],
        r["relative_change_U_last_100_iterations"], r["wall_time_s"]))
for e in drives:
    print("drive", {k: v for k, v in e.items() if not isinstance(v, list)})
