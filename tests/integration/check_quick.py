#!/usr/bin/python3
"""Integration test of the quick-condition pipeline on a small sample (issue 4).

Runs `quicksand run scenes/quick/small-30.toml` and checks the physics the pipeline must honour:
  1. at i = 0 each slice's sigma_zz equals the submerged weight of the grains above it per unit
     area (static equilibrium with periodic sides: no wall friction), within 2 %;
  2. each used slice's stress falls linearly with i over the fitted points, those static and
     converged (R^2 > 0.999: the forces are scaled linearly and the contacts stay elastic);
  3. the seepage force total equals i gamma_w dL A (LBM momentum balance) within 1 %, and equals
     the sample's submerged weight (the grains' volume below dL, the mean free surface) at the
     classical i_c (geometric porosity) within 1 %;
  4. each slice's zero crossing equals the gradient at which the seepage force on the grains
     above the slice balances their submerged weight (Terzaghi's effective stress with the
     actual force distribution from forces.csv), within 2 %;
  5. the detectors, reported against the classical i_c. In a 30-grain column two or three
     grains wide the seepage force per unit weight varies with depth by +-15 % (porosity
     fluctuations), so the slices cross zero up to ~7 % apart and the issue's 3 % / 5 % bounds
     need a homogeneous sample (the FCC column scenes/quick/fcc-30.toml, ctest
     quick_condition_homogeneous and validation/quick_condition_fcc30, holds them);
     here the bottom slice (which carries nearly the whole sample) and the intersection are held
     to 5 % of the classical value and to each other (six 30-grain packings: intersection/classical
     - 1 from -6.5 % to +1.5 %, this scene's seed +1.5 %), and the motion detector is reported.
Exit status 0 when every check passes; prints one line per check.
"""
import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

root = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(root / "validation"))
from metrics import bulk_band_line, effective_stress_zero  # noqa: E402  (the one implementation, shared with the harness)
binary = sys.argv[1] if len(sys.argv) > 1 else str(root / "build/bin/quicksand")
# Tolerances (relative), each with its reason:
HYDROSTATIC = 0.02   # DEM equilibrium tolerance (unbalanced force ratio 1e-3) on slice averages
LINEAR_R2 = 0.999    # linear elastic response to linearly scaled forces
FORCE_BALANCE = 0.01  # steady-state momentum balance of the LBM (measured 1.2e-3)
PREDICTED_ZERO = 0.02  # fit of static points vs a sum over grains: both exact up to the DEM tolerance
CLASSICAL = 0.05      # bottom slice and intersection vs classical i_c at 30 grains (see 5.)

failures = 0


def check(name, ok, detail):
    global failures
    failures += not ok
    print(f"{'PASS' if ok else 'FAIL'} {name}: {detail}")


import os

with tempfile.TemporaryDirectory() as tmp:
    # QS_CHECK_QUICK_DIR: check an existing run of the same scene instead (development only).
    out = Path(os.environ.get("QS_CHECK_QUICK_DIR", Path(tmp) / "q"))
    if "QS_CHECK_QUICK_DIR" not in os.environ:
        r = subprocess.run([binary, "run", str(root / "scenes/quick/small-30.toml"), "--out", str(out), "--quiet", "--overwrite"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stderr)
            sys.exit(1)
    j = json.loads((out / "result.json").read_text())
    rows = list(csv.DictReader(open(out / "stress.csv")))
    forces = list(csv.DictReader(open(out / "forces.csv")))

rest = [row for row in rows if float(row["i"]) == 0.0]
for row in rest:
    s, w = float(row["sigma_zz"]), float(row["weight_above"])
    if w > 0.1 * float(rest[0]["weight_above"]):
        check(f"hydrostatic slice {row['slice']}", abs(s / w - 1) < HYDROSTATIC, f"sigma_zz/weight_above = {s / w:.5f}")

fits = {f["slice"]: f for f in j["slice_fits"]}
i_ref = j["reference_gradient"]
for k, f in fits.items():
    if not f["used"]:
        continue
    pts = [(float(r["i"]), float(r["sigma_zz_normalized"])) for r in rows if int(r["slice"]) == k and r["fitted"] == "1"]
    xs, ys = zip(*pts)
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in pts)
    syy = sum((y - my) ** 2 for y in ys)
    r2 = sxy * sxy / (sxx * syy)
    check(f"linear slice {k}", r2 > LINEAR_R2, f"R^2 = {r2:.6f} over {len(pts)} fitted (static, converged) points")
    predicted = effective_stress_zero(f["z_min"], f["z_max"], forces, i_ref)
    check(f"zero crossing slice {k}", abs(f["zero_crossing"] / predicted - 1) < PREDICTED_ZERO,
          f"{f['zero_crossing']:.4f} vs {predicted:.4f} from the force distribution "
          f"(classical {j['critical_gradient_analytic_geometric']:.4f})")

ref = j["reference_flow"]
check("force balance", ref["force_balance_error"] < FORCE_BALANCE, f"|sum Fz - dp A|/(dp A) = {ref['force_balance_error']:.2e}")
fb, ic = j["critical_gradient_force_balance"], j["critical_gradient_analytic_geometric"]
check("force = weight at classical i_c", abs(fb / ic - 1) < FORCE_BALANCE, f"{fb:.4f} vs {ic:.4f}")
ic = j["critical_gradient_analytic_geometric"]
bottom = fits[0]["zero_crossing"]
check("bottom slice vs classical", abs(bottom / ic - 1) < CLASSICAL, f"{bottom:.4f} vs {ic:.4f}")
check("intersection vs classical", abs(j["critical_gradient"] / ic - 1) < CLASSICAL,
      f"{j['critical_gradient']:.4f} vs {ic:.4f}")
check("intersection vs bottom slice", abs(j["critical_gradient"] / bottom - 1) < CLASSICAL,
      f"{j['critical_gradient']:.4f} vs {bottom:.4f}")
motion = j["critical_gradient_motion"]  # null when the ramp never reached onset
print("INFO detectors: intersection {:.4f}, zero crossing {:.4f}, motion {}; classical {:.4f} (lattice n), "
      "{:.4f} (geometric n)".format(j["critical_gradient"], j["critical_gradient_zero_crossing"],
                                    "none" if motion is None else f"{motion:.4f}", j["critical_gradient_analytic"], ic))
if j.get("bulk_band"):
    print("INFO " + bulk_band_line(j["bulk_band"]))
sys.exit(1 if failures else 0)
