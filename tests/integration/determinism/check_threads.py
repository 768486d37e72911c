#!/usr/bin/python3
"""Determinism across thread counts: a DEM packing and an LBM flow large enough to take the
parallel paths, each run with OMP_NUM_THREADS = 1 and 2.

    check_threads.py QUICKSAND WORKDIR

Same bits expected (docs/architecture.md, Determinism): the DEM sums pair forces per grain
serially in pair order, every LBM node's update reads only the previous state, and the momentum
exchange sums links serially. The figures that go through an OpenMP reduction (the LBM moments:
mean velocity, hence permeability and the steady residual) may differ in the last bits: they
are bounded by 1e-12 relative (a sum of ~1e5 terms reordered moves it by ~1e5 eps at most).
"""
import random
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2] / "validation"))
import qsrun  # noqa: E402

REORDERED_SUM = 1e-12


def run(qs, scene, out, threads, extra=()):
    p = qsrun.run(qs, scene, out, args=extra, env={"OMP_NUM_THREADS": str(threads), "OMP_DYNAMIC": "false"},
                  timeout=900)
    if not p.ok:
        sys.exit(f"{' '.join(p.cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    return p.result()


def spheres(path, n=48, count=60, seed=3):
    """Random non-overlapping spheres in an n^3 periodic box (lattice units), diameters 8-12."""
    rng = random.Random(seed)
    placed = []
    while len(placed) < count:
        d = rng.uniform(8, 12)
        x = [rng.uniform(0, n) for _ in range(2)] + [rng.uniform(d, n - d)]
        ok = True
        for (y, e) in placed:
            dist2 = sum(min(abs(a - b), n - abs(a - b)) ** 2 for a, b in zip(x, y))
            if dist2 < ((d + e) / 2 + 0.5) ** 2:
                ok = False
                break
        if ok:
            placed.append((x, d))
        if len(placed) < count and rng.random() < 1e-4:
            break
    path.write_text("x,y,z,d\n" + "".join(f"{x[0]!r},{x[1]!r},{x[2]!r},{d!r}\n" for x, d in placed))
    return len(placed)


def main():
    qs, work = sys.argv[1], Path(sys.argv[2])
    work.mkdir(parents=True, exist_ok=True)
    failures = []
    # DEM
    a = run(qs, HERE / "packing-5000.toml", work / "packing-1", 1)
    b = run(qs, HERE / "packing-5000.toml", work / "packing-2", 2)
    s1, s2 = (work / "packing-1" / "spheres.csv").read_bytes(), (work / "packing-2" / "spheres.csv").read_bytes()
    print(f"DEM {a['grains']['count']} grains: spheres.csv {'identical' if s1 == s2 else 'DIFFERENT'} with 1 and 2 threads")
    if s1 != s2:
        failures.append("DEM positions differ between 1 and 2 threads")
    # LBM
    scene_dir = work / "flow"
    scene_dir.mkdir(exist_ok=True)
    n = spheres(scene_dir / "spheres.csv")
    scene = scene_dir / "flow-packing.toml"
    scene.write_text((HERE / "flow-packing.toml").read_text())
    a = run(qs, scene, work / "flow-1", 1)
    b = run(qs, scene, work / "flow-2", 2)
    f1, f2 = (work / "flow-1" / "forces.csv").read_bytes(), (work / "flow-2" / "forces.csv").read_bytes()
    print(f"LBM {n} spheres, 48^3: forces.csv {'identical' if f1 == f2 else 'DIFFERENT'} with 1 and 2 threads")
    if f1 != f2:
        failures.append("LBM grain forces differ between 1 and 2 threads")
    k1, k2 = a["permeability"], b["permeability"]
    rel = abs(k1 - k2) / abs(k1)
    print(f"LBM permeability (an OpenMP reduction): relative difference {rel:.2e} (bound {REORDERED_SUM:g})")
    if not rel <= REORDERED_SUM:
        failures.append(f"permeability differs by {rel:.2e} > {REORDERED_SUM:g}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
