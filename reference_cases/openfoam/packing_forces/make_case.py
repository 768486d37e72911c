#!/usr/bin/python3
"""Fills the templates of a copied case/ folder for one resolution.
  make_case.py CASE_DIR SPHERES.csv BOX.json CELLS_PER_D_MIN ITERATIONS
The lattice rule is quicksand's (run_flow.cpp): nx = round(lx n / d_min), dx = lx / nx,
nz = round(lz / dx), so both codes sample the grains at the same spacing at equal n; the block
keeps the exact box (dz = lz / nz differs from dx by < 0.5 / nz)."""
import csv
import json
import sys
from pathlib import Path

DP = 1.0   # kinematic pressure drop p_in - p_out (m^2/s^2); forces are reported over dp A

case, spheres, box_json, n, iters = Path(sys.argv[1]), sys.argv[2], sys.argv[3], float(sys.argv[4]), int(sys.argv[5])
box = json.load(open(box_json))
lx, ly, lz = box["box"]
sph = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(spheres, newline=""))]
nx = max(1, round(lx * n / box["d_min"]))
dx = lx / nx
ny, nz = round(ly / dx), round(lz / dx)
geometry = "\n".join(f"    grain{k} {{ type searchableSphere; centre ({s['x']:.9e} {s['y']:.9e} {s['z']:.9e}); "
                     f"radius {s['d'] / 2:.9e}; }}" for k, s in enumerate(sph))
refsurf = "\n".join(f"        grain{k} {{ level (0 0); patchInfo {{ type wall; }} }}" for k in range(len(sph)))
forces = "\n".join(f"    force{k} {{ type forces; libs (\"libforces.so\"); patches (grain{k}); rho rhoInf; rhoInf 1; "
                   f"CofR ({s['x']:.9e} {s['y']:.9e} {s['z']:.9e}); writeControl timeStep; writeInterval 25; log false; }}"
                   for k, s in enumerate(sph))
# a point of the bottom fluid layer at irrational fractions of a cell: never on a face
loc = f"{0.37139 * dx:.9e} {0.41421 * dx:.9e} {(0.5 * box['buffer'] // dx + 0.31623) * dx:.9e}"
subs = {"@LX@": f"{lx:.12e}", "@LY@": f"{ly:.12e}", "@LZ@": f"{lz:.12e}", "@NX@": str(nx), "@NY@": str(ny),
        "@NZ@": str(nz), "@ITER@": str(iters), "@GEOMETRY@": geometry, "@REFSURF@": refsurf, "@FORCES@": forces,
        "@LOC@": loc, "@DP@": f"{DP:g}"}
for f in list((case / "system").iterdir()) + list((case / "0.orig").iterdir()):
    t = f.read_text()
    for k, v in subs.items():
        t = t.replace(k, v)
    f.write_text(t)
json.dump({"cells_per_d_min": n, "nx": nx, "ny": ny, "nz": nz, "dx": dx, "iterations": iters, "dp_kinematic": DP},
          open(case / "grid.json", "w"), indent=1)
print(f"n = {n:g}: {nx} x {ny} x {nz} block cells, dx = {dx:.4g} m")
