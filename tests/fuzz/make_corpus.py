#!/usr/bin/python3
"""Writes the fuzz seeds into tests/fuzz/corpus/: every scene of scenes/ ('s' + its text), a few
--set assignments ('o' + text) and spheres CSVs ('c' + text). Run again when the scenes change;
the fuzzer's own finds go to its working corpus (build-fuzz/corpus), and any crash it ever
found is kept in tests/fuzz/crashes/ with the fix."""
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = Path(__file__).resolve().parent / "corpus"
OVERRIDES = ["lattice.tau=0.8", "geometry.nodes_per_width=16", "fluid.density=1e3", "lattice.collision=\"mrt\"",
             "drive.pressure_drop=1.0", "run.max_steps=10", "geometry.width=nan", "lattice.tau=inf",
             "fluid.kinematic_viscosity=-1", "lattice.solid_boundary=bouzidi", "geometry=[1, 2]", "a.b.c.d=1",
             "=", "fluid=", "lattice.tau=\"x\"", "geometry.offset=[0.1, 0.2, 0.3]"]
CSVS = ["x,y,z,d\n0.001,0.001,0.0005,0.001\n", "x,y,z,d\n", "x,y,z,d\n1,2,3\n", "x,y,z,d\n1,2,3,-1\n",
        "x,y,z,d\nnan,0,0,1\n", "a,b\n1,2\n", "x,y,z,d\n1e308,1e308,1e308,1e308\n", "x,y,z,d\n0,0,0,0x10\n"]


def main():
    OUT.mkdir(exist_ok=True)
    n = 0
    for p in sorted(ROOT.glob("scenes/**/*.toml")) + sorted(ROOT.glob("bench/*.toml")):
        (OUT / f"scene-{p.parent.name}-{p.stem}").write_bytes(b"s" + p.read_bytes())
        n += 1
    for k, o in enumerate(OVERRIDES):
        (OUT / f"override-{k:02d}").write_bytes(b"o" + o.encode())
        n += 1
    for k, c in enumerate(CSVS):
        (OUT / f"csv-{k:02d}").write_bytes(b"c" + c.encode())
        n += 1
    print(f"wrote {n} seeds to {OUT}")


if __name__ == "__main__":
    main()
