#!/usr/bin/python3
"""Issue 17: the quick condition warns (and writes null, not a sentinel) where its numbers would
mislead: a ramp that never reaches onset, a free surface that reaches the floor, a lattice porosity
off the geometric one. The small 30-grain scene, which has none of these, must print no warning.
usage: check_warnings.py QUICKSAND OUT_DIR"""
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT / "validation"))
import qsrun  # noqa: E402

qs, out = sys.argv[1], pathlib.Path(sys.argv[2])
failures = 0


def run(name, scene, *sets):
    p = qsrun.run(qs, scene, out / name, sets, timeout=600)
    if not p.ok:
        sys.exit(f"FAIL {name}: exit {p.returncode}: {p.stderr.strip()}")
    return p.stderr, p.result()


def check(name, ok, detail):
    global failures
    print(("PASS " if ok else "FAIL ") + name + ": " + detail)
    failures += 0 if ok else 1


small = ROOT / "scenes/quick/small-30.toml"
err, j = run("no_onset", small, "gradient.max=0.5", "gradient.steps=6")
check("ramp below onset warns and names gradient.max", "raise gradient.max" in err, err.strip()[:200])
check("ramp below onset: motion figures are null",
      j["critical_gradient_motion"] is None and j["first_grain_motion_gradient"] is None
      and j["critical_gradient_motion_bracket"] is None,
      f"{j['critical_gradient_motion']}, {j['first_grain_motion_gradient']}, {j['critical_gradient_motion_bracket']}")

err, j = run("sc_column", HERE / "sc_column.toml")
check("open channels to the floor warn and name sample.top", "sample.top" in err and "reaches the floor" in err,
      f"{100 * j['sample']['surface']['open_fraction']:.3g} % of the floor open")
check("lattice vs geometric porosity warns", "lattice porosity" in err,
      f"{j['porosity_lattice']:.4f} vs {j['porosity_geometric']:.4f}")

err, j = run("small", small, "gradient.steps=6", "gradient.max=1.5")
check("a random packing prints no warning", err.strip() == "", err.strip()[:300] or "none")
sys.exit(1 if failures else 0)
