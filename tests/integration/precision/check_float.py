#!/usr/bin/python3
"""Float storage against double on a quick condition (issue 14: the paper scene runs in float).

Runs scenes/quick/small-30.toml twice, lattice.precision = double and float, and compares the
reference flow's grain forces and the critical gradients. Error model: each solve stops within
the stop rule's tolerance tol of its own steady state (forces relative to the mean grain force,
reported as reference_flow.steady_estimate.tolerance), and the two steady states differ by the
float round-off of the shifted populations (1e-6 relative: tests/unit/lbm/test_float_shift.cpp).
So every grain force and every detector (linear in the forces) may differ by at most
2 tol + 1e-5, relative. The same bound on the permeability.
usage: check_float.py QUICKSAND [--float-set KEY=VALUE ...]  (extra --set for the float run:
       a planted defect, e.g. lattice.magic=0.19 (1.3 % off 3/16), must fail)
"""
import csv
import math
import sys
import tempfile
from pathlib import Path

root = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(root / "validation"))
import qsrun  # noqa: E402

binary = sys.argv[1]
extra = [a for a in sys.argv[2:] if a != "--float-set"]  # KEY=VALUE overrides of the float run
ROUND_OFF = 1e-5  # float's own steady state against double's, relative (test_float_shift: 1e-6, x10)


def run(out, prec, sets=()):
    r = qsrun.run(binary, root / "scenes/quick/small-30.toml", out, [f"lattice.precision={prec}", *sets])
    if not r.ok:
        sys.exit(f"FAIL {prec} run: {r.stderr.strip()[-400:]}")
    j = r.result()
    with open(out / "forces.csv") as f:
        fz = [float(row["fz"]) for row in csv.DictReader(f)]
    return j, fz


failures = 0


def check(name, err, bound):
    global failures
    ok = math.isfinite(err) and err <= bound
    failures += not ok
    print(f"{'PASS' if ok else 'FAIL'} {name}: {err:.3g} (bound {bound:.3g})")


with tempfile.TemporaryDirectory() as tmp:
    jd, fd = run(Path(tmp) / "d", "double")
    jf, ff = run(Path(tmp) / "f", "float", extra)
    if jf["precision"] != "float" or jd["precision"] != "double":
        sys.exit("FAIL the runs did not use the precisions asked for")
    for name, j in (("double", jd), ("float", jf)):
        if not j["reference_flow"]["converged"]:
            failures += 1
            print(f"FAIL the {name} reference flow did not converge")
    tol_d = jd["reference_flow"]["steady_estimate"]["tolerance"]
    bound = 2 * tol_d + ROUND_OFF  # from the double run's stop rule: what the float run must match
    mean = sum(abs(x) for x in fd) / len(fd)
    check("grain forces, worst |fz float - fz double| / mean |fz|", max(abs(a - b) for a, b in zip(ff, fd)) / mean, bound)
    check("permeability", abs(jf["reference_flow"]["permeability"] / jd["reference_flow"]["permeability"] - 1), bound)
    for k in ("critical_gradient", "critical_gradient_terzaghi", "critical_gradient_force_balance"):
        check(k, abs(jf[k] / jd[k] - 1), bound)
    print(f"stop tolerance {tol_d:g} (float run {jf['reference_flow']['steady_estimate']['tolerance']:g}); "
          f"bound 2 tol + {ROUND_OFF:g}")
print(f"{failures} failed")
sys.exit(1 if failures else 0)
