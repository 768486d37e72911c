#!/usr/bin/python3
"""Writes fcc-30.csv: a homogeneous sample for the quick-condition tests (tests/integration,
validation/quick_condition_fcc30).

A face-centred cubic crystal of equal spheres with a cube axis vertical: layers of two grains in
an a x a periodic cell (a = d sqrt 2, the cube edge), stacked a/2 apart, each grain resting in the
hollow of four below; the lowest layer touches the floor z = 0. Every grain but those of the two
end layers sees the same pore space, so the seepage force per unit weight is uniform through the
bulk and the classical critical gradient holds slice by slice, which a random 30-grain column
(porosity +-15 % with depth) cannot show. Porosity 1 - pi/(3 sqrt 2) = 0.2595 in the bulk.

  make_fcc_column.py [--layers 15] [--d 0.6e-3] [--out fcc-30.csv]
The box of the scene is lx = ly = a (printed).
"""
import argparse
import math
from pathlib import Path

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--layers", type=int, default=15)
ap.add_argument("--d", type=float, default=0.6e-3, help="grain diameter, m")
ap.add_argument("--out", type=Path, default=Path(__file__).with_name("fcc-30.csv"))
a = ap.parse_args()
if a.layers < 1 or not a.d > 0:
    ap.error("--layers must be >= 1 and --d > 0")
edge = a.d * math.sqrt(2)
lines = ["x,y,z,d"]
for k in range(a.layers):
    z = a.d / 2 + k * edge / 2
    cell = [(0.0, 0.0), (0.5, 0.5)] if k % 2 == 0 else [(0.5, 0.0), (0.0, 0.5)]
    for u, v in cell:  # a quarter-cell shift keeps the grains off the periodic seams
        lines.append(f"{(u + 0.25) * edge:.17g},{(v + 0.25) * edge:.17g},{z:.17g},{a.d:.17g}")
a.out.write_text("\n".join(lines) + "\n")
print(f"wrote {a.out}: {2 * a.layers} grains, box lx = ly = {edge:.17g} m, top of the highest grain "
      f"{a.d + (a.layers - 1) * edge / 2:.6g} m")
