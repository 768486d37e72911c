#!/usr/bin/python3
"""Stability at the extremes (issue 7, part 2): each scene either finishes with an error this
script bounds, or stops early (exit 2: bad input, 3: divergence) with a message naming the
parameter to change. Never a silent wrong number.

usage: run_stability.py QUICKSAND [--slow] [--keep DIR]
"""
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
SCENES = os.path.join(ROOT, "scenes", "flow")
ZICK_HOMSY_C0125 = 4.292  # K for the sc array at solid fraction 0.125 (Zick & Homsy 1982)


def run(binary, scene, sets, out):
    cmd = [binary, "run", scene, "--out", out, "--quiet"]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    res = None
    path = os.path.join(out, "result.json")
    if p.returncode == 0 and os.path.exists(path):
        with open(path) as f:
            res = json.load(f)
    return p.returncode, p.stderr, res


def write_packing(tmp, name, spheres, box, extra=""):
    csv = os.path.join(tmp, name + ".csv")
    with open(csv, "w") as f:
        f.write("x,y,z,d\n")
        for s in spheres:
            f.write(",".join(f"{v:.9g}" for v in s) + "\n")
    toml = os.path.join(tmp, name + ".toml")
    with open(toml, "w") as f:
        f.write(f'''kind = "flow"
name = "{name}"
[fluid]
density = 1000.0
kinematic_viscosity = 1.0e-6
[lattice]
collision = "trt"
tau = 1.0
[geometry]
type = "packing"
file = "{csv}"
box = [{box[0]:.9g}, {box[1]:.9g}, {box[2]:.9g}]
nodes_per_d_min = 8
[drive]
{extra if extra else "body_force = 10.0"}
[run]
max_steps = 20000
tolerance = 1.0e-6
''')
    return toml


def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__)
        return 2
    binary, slow = args[0], "--slow" in args
    tmp = tempfile.mkdtemp(prefix="qs-stability-")
    sc = os.path.join(SCENES, "sc-0125.toml")
    ch = os.path.join(SCENES, "channel.toml")
    d = 1e-3
    cases = []  # (name, scene, sets, check(rc, stderr, res) -> (ok, text))

    def expect_exit(code, *words):
        def check(rc, err, res):
            ok = rc == code and all(w in err for w in words)
            return ok, f"exit {rc}; " + err.strip().splitlines()[-1][:200] if err.strip() else f"exit {rc}"
        return check

    def bounded(metric, ref, tol, also=None):
        def check(rc, err, res):
            if rc != 0 or res is None:
                return False, f"exit {rc}: {err.strip()[:200]}"
            v = res[metric]
            e = (v - ref) / ref if ref else v
            ok = math.isfinite(v) and abs(e) <= tol and res.get("converged", True)
            return ok, f"{metric} = {v:.5g}, error {e:+.3%} (bound {tol:.0%})"
        return check

    def finite_profile(tol):
        def check(rc, err, res):
            if rc != 0 or res is None:
                return False, f"exit {rc}: {err.strip()[:200]}"
            e = res["profile_l2_error"]
            return math.isfinite(e) and e <= tol, f"profile L2 error {e:.3g} (bound {tol:g})"
        return check

    cases += [
        ("tau_0.5_refused", ch, {"lattice.tau": 0.5}, expect_exit(2, "lattice.tau")),
        # TRT with Lambda = 3/16 makes the channel parabola exact for any tau: round-off plus the
        # run.tolerance 1e-10 residual, amplified by the diffusion time; 1e-6 is far above both.
        ("tau_0.51_channel", ch, {"lattice.tau": 0.51, "geometry.nodes_per_width": 8}, finite_profile(1e-6)),
        ("tau_0.501_channel", ch, {"lattice.tau": 0.501, "geometry.nodes_per_width": 8, "run.max_steps": 2000000},
         finite_profile(1e-6)),
        # Staircase spheres of 3-4 nodes have no convergence order; measured +6.3% and +9.6% (TRT,
        # halfway bounce-back): the bound 15% is that plus half again, and catches a wrong sign or a blow-up.
        ("sc_3_nodes", sc, {"geometry.nodes_per_diameter": 3}, bounded("drag_K", ZICK_HOMSY_C0125, 0.15)),
        ("sc_4_nodes", sc, {"geometry.nodes_per_diameter": 4}, bounded("drag_K", ZICK_HOMSY_C0125, 0.15)),
        # Needs app::refuse_zero_drive called in run_flow.cpp (without it: exit 1, "non-finite value
        # in result at 'drag_K'", which does not name the key).
        ("zero_drive", sc, {"geometry.nodes_per_diameter": 6, "drive.pressure_drop": 0.0},
         expect_exit(2, "drive.pressure_drop")),
    ]
    results = []
    for name, scene, sets, check in cases:
        out = os.path.join(tmp, name)
        rc, err, res = run(binary, scene, sets, out)
        ok, text = check(rc, err, res)
        results.append((name, ok, text))
        print(f"{'PASS' if ok else 'FAIL'}  {name:22s} {text}", flush=True)
    return 0 if all(r[1] for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
