#!/usr/bin/python3
"""The flow geometry of both codes from the YADE deposition: every grain shrunk about its centre
by SHRINK (so that no two grains, and no grain and the floor's plane, touch: snappyHexMesh cannot
mesh a contact point, and quicksand must see the same solid), lifted by BUFFER (the fluid layer
below the grains, above the pressure inlet) and a layer BUFFER above the highest grain.
  make_spheres.py DEPOSIT.csv SPHERES.csv BOX.json
Same rows in the same order (row index = grain id in both codes). BOX.json: box, shrink, buffer,
the smallest (shrunk) diameter, the gaps left."""
import csv
import json
import math
import sys

SHRINK = 0.04        # diameters x (1 - SHRINK): a 4 % gap at every contact (2 % of d per grain)
BUFFER = 0.25e-3     # fluid layer below and above the grains (~ 10 cells at 16 cells per d_min)
L = 1.6e-3           # lateral period, as deposit.py

src, dst, box_json = sys.argv[1:4]
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(src, newline=""))]
out = [(r["x"], r["y"], r["z"] + BUFFER, r["d"] * (1 - SHRINK)) for r in rows]
top = max(z + d / 2 for _, _, z, d in out)
lz = top + BUFFER
with open(dst, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["x", "y", "z", "d"])
    for s in out:
        w.writerow([f"{v:.9e}" for v in s])
gap_pair = min(math.dist(a[:3], b[:3]) - (a[3] + b[3]) / 2 for i, a in enumerate(out) for b in out[i + 1:])
gap_face = min(min(x - d / 2, L - x - d / 2, y - d / 2, L - y - d / 2) for x, y, _, d in out)
info = {"box": [L, L, lz], "shrink": SHRINK, "buffer": BUFFER, "grains": len(out),
        "d_min": min(s[3] for s in out), "d_max": max(s[3] for s in out),
        "grain_top": top, "grain_bottom": min(z - d / 2 for _, _, z, d in out),
        "min_gap_between_grains": gap_pair, "min_gap_to_lateral_faces": gap_face,
        "solid_volume": sum(math.pi / 6 * d ** 3 for *_, d in out)}
json.dump(info, open(box_json, "w"), indent=1)
print(json.dumps(info))
