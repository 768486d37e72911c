#!/usr/bin/python3
"""Writes spheres.csv for the flow scenes of the LBM cross-checks on a deposited packing: the
input packing shifted up by SHIFT (room for the fluid layer below the grains that the Zou-He
inlet needs), same rows in the same order (row index = PFV's grain id), and prints the box
lz = top of the highest grain + SHIFT above it.
  make_spheres.py IN.csv OUT.csv [SHIFT_m]"""
import csv
import sys

src, dst = sys.argv[1], sys.argv[2]
shift = float(sys.argv[3]) if len(sys.argv) > 3 else 2.0e-4
rows = list(csv.DictReader(open(src, newline="")))
top = 0.0
with open(dst, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["x", "y", "z", "d"])
    for r in rows:
        x, y, z, d = (float(r[k]) for k in ("x", "y", "z", "d"))
        w.writerow([f"{x:.9e}", f"{y:.9e}", f"{z + shift:.9e}", f"{d:.9e}"])
        top = max(top, z + shift + d / 2)
print(f"{len(rows)} spheres, floor at z = {shift:.6g}, top {top:.9g}, lz = {top + shift:.9g}")
