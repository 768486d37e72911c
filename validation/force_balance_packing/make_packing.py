#!/usr/bin/python3
"""Writes spheres.csv (x,y,z,d in m): a seeded random non-overlapping loose packing for the
force-balance case. Random sequential addition in a box periodic in x and y (minimum-image
distances), centres kept d/2 + GAP away from z = 0 and z = lz so that the Zou-He faces see fluid.

    /usr/bin/python3 validation/force_balance_packing/make_packing.py   (rewrites spheres.csv)
"""
import math
import random
from pathlib import Path

SEED = 20261212
BOX = (1.6e-3, 1.6e-3, 2.4e-3)   # m; scene.toml geometry.box
D_MIN, D_MAX = 0.4e-3, 0.6e-3    # m, uniform in d
GAP = 0.15e-3                    # m of fluid kept above and below (2.25 dx at 6 nodes per d_min)
TARGET = 28                      # spheres (solid fraction 0.24)
TRIES = 200000


def overlaps(c, d, placed):
    for q, e in placed:
        dx = [c[k] - q[k] for k in range(3)]
        for k in (0, 1):  # periodic x, y
            dx[k] -= BOX[k] * round(dx[k] / BOX[k])
        if math.sqrt(sum(v * v for v in dx)) < 0.5 * (d + e) * 1.02:  # 2 % clearance: no contact
            return True
    return False


def main():
    rng = random.Random(SEED)
    placed = []
    for _ in range(TRIES):
        if len(placed) == TARGET:
            break
        d = rng.uniform(D_MIN, D_MAX)
        z0, z1 = d / 2 + GAP, BOX[2] - d / 2 - GAP
        c = (rng.uniform(0, BOX[0]), rng.uniform(0, BOX[1]), rng.uniform(z0, z1))
        if not overlaps(c, d, placed):
            placed.append((c, d))
    vol = sum(math.pi / 6 * d ** 3 for _, d in placed) / (BOX[0] * BOX[1] * BOX[2])
    out = Path(__file__).resolve().parent / "spheres.csv"
    with open(out, "w") as f:
        f.write("x,y,z,d\n")
        for c, d in placed:
            f.write(f"{c[0]:.9e},{c[1]:.9e},{c[2]:.9e},{d:.9e}\n")
    print(f"{out}: {len(placed)} spheres, solid fraction {vol:.3f}")


if __name__ == "__main__":
    main()
