#!/usr/bin/python3
"""Deterministic random-sphere packing for the LBM speed benchmark.

Spheres (overlaps allowed) are placed one by one, uniformly in an n^3 fully
periodic box, with diameters uniform in [dmin, dmax] (lattice units), until
the voxelized solid fraction reaches the target (default 0.5).

Units: lattice units written as metres with dx = 1 m, so cell (i, j, k) has
its centre at (i + 0.5, j + 0.5, k + 0.5) and the box spans [0, n)^3.

Voxel rule (shared with quicksand and bench/palabos/plb_bench.cpp): a cell is
solid iff its centre lies strictly inside a sphere or one of its periodic
images, i.e. |centre - (c + n*m)|^2 < (d/2)^2 for some integer vector m.

Output: CSV 'x,y,z,d' with a header line; coordinates written with 17
significant digits so they round-trip exactly to the same doubles.
"""
import argparse
import json
import sys

import numpy as np


def mark_sphere(solid, n, c, d):
    """Set solid[i,j,k] for every cell whose centre is strictly inside the
    sphere (centre c, diameter d) or one of its periodic images."""
    r = 0.5 * d
    r2 = r * r
    idx = []
    for a in range(3):
        lo = int(np.floor(c[a] - r - 0.5))
        hi = int(np.ceil(c[a] + r - 0.5))
        i = np.arange(lo, hi + 1)
        # Offset from the unwrapped cell centre to the sphere centre; wrapping
        # the index into the box is the same as testing the periodic image.
        dist = (i + 0.5) - c[a]
        idx.append((np.mod(i, n), dist))
    (ix, dx), (iy, dy), (iz, dz) = idx
    inside = (dx[:, None, None] ** 2 + dy[None, :, None] ** 2
              + dz[None, None, :] ** 2) < r2
    # d < n (checked in main), so the wrapped indices along each axis are
    # distinct and a plain fancy-index OR-update is exact.
    sub = np.ix_(ix, iy, iz)
    solid[sub] |= inside


def generate(n, dmin, dmax, target, seed):
    rng = np.random.default_rng(seed)
    solid = np.zeros((n, n, n), dtype=bool)
    spheres = []
    total = n ** 3
    count = 0
    while count < target * total:
        c = rng.uniform(0.0, n, size=3)
        d = rng.uniform(dmin, dmax)
        spheres.append((c[0], c[1], c[2], d))
        mark_sphere(solid, n, c, d)
        count = int(solid.sum())
    return spheres, solid


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-n", type=int, default=96, help="box size in cells (default 96)")
    p.add_argument("--dmin", type=float, default=8.0, help="minimum diameter (default 8)")
    p.add_argument("--dmax", type=float, default=16.0, help="maximum diameter (default 16)")
    p.add_argument("--target", type=float, default=0.5,
                   help="stop once the voxelized solid fraction reaches this (default 0.5)")
    p.add_argument("--seed", type=int, default=1, help="RNG seed (default 1)")
    p.add_argument("-o", "--output", default="-", help="CSV output path ('-' = stdout)")
    a = p.parse_args(argv)
    if a.n <= 0 or not (0.0 < a.target < 1.0) or not (0.0 < a.dmin <= a.dmax):
        p.error("need n > 0, 0 < target < 1, 0 < dmin <= dmax")
    if a.dmax + 1 >= a.n:
        p.error("dmax must be smaller than n - 1 (one image per cell)")

    spheres, solid = generate(a.n, a.dmin, a.dmax, a.target, a.seed)
    lines = ["x,y,z,d"] + ["%.17g,%.17g,%.17g,%.17g" % s for s in spheres]
    text = "\n".join(lines) + "\n"
    if a.output == "-":
        sys.stdout.write(text)
        report = sys.stderr
    else:
        with open(a.output, "w") as f:
            f.write(text)
        report = sys.stdout
    nsolid = int(solid.sum())
    total = a.n ** 3
    print(json.dumps({"n": a.n, "seed": a.seed, "spheres": len(spheres),
                      "solid_nodes": nsolid, "fluid_nodes": total - nsolid,
                      "solid_fraction": nsolid / total}), file=report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
