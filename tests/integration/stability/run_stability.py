#!/usr/bin/python3
"""Stability at the extremes (issue 7, parts 2 and 3): each scene either finishes with an error
this script bounds, or stops early (exit 2: bad input, 3: divergence) with a message naming the
parameter to change. Never a silent wrong number.

usage: run_stability.py QUICKSAND [--slow]
"""
import csv
import math
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "validation"))
import qsrun  # noqa: E402

SCENES = os.path.join(ROOT, "scenes", "flow")
ZICK_HOMSY_C0125 = qsrun.zick_homsy()[0.125]  # K for the sc array at solid fraction 0.125 (Zick & Homsy 1982)


def run(binary, scene, sets, out):
    p = qsrun.run(binary, scene, out, sets, timeout=300)
    res = p.result() if p.ok and os.path.exists(os.path.join(out, "result.json")) else None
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
nodes_per_d_min = 8
[geometry]
type = "packing"
file = "{csv}"
box = [{box[0]:.9g}, {box[1]:.9g}, {box[2]:.9g}]
[drive]
{extra if extra else "body_force = 10.0"}
[run]
max_steps = 20000
tolerance = 1.0e-6
''')
    return toml


def warned(err, word):
    return any(l.startswith("warning:") and word in l for l in err.splitlines())


def forces(out):
    with open(os.path.join(out, "forces.csv")) as f:
        return list(csv.DictReader(f))


def group(binary, tmp, name, runs, check):
    """Several runs judged together: runs = [(label, scene, sets)]; check(dict label -> (rc, err,
    res, out)) -> list of (ok, text)."""
    got = {}
    for label, scene, sets in runs:
        out = os.path.join(tmp, f"{name}-{label}")
        rc, err, res = run(binary, scene, sets, out)
        got[label] = (rc, err, res, out)
    try:
        return check(got)
    except (KeyError, TypeError, ValueError, OSError) as e:  # a run that failed leaves res None
        bad = {k: (v[0], v[1].strip()[-200:]) for k, v in got.items() if v[0] != 0}
        return [(False, f"{name}: {type(e).__name__} {e}; failed runs {bad}")]


def mach_sweep(binary, tmp, name, scene, sets, base_drop, metric):
    """The drive that gives each Mach number is scaled from a low-Mach calibration run (the flow is
    Stokes-linear there). metric(res, ref_res) -> the error at that Mach."""
    rc, err, res = run(binary, scene, dict(sets, **{"drive.pressure_drop": base_drop}), os.path.join(tmp, name + "-cal"))
    if rc != 0:
        return [(False, f"{name}: calibration run exit {rc}: {err.strip()[-200:]}")]
    m0 = res["mach"]
    runs = [(f"{ma:g}", scene, dict(sets, **{"drive.pressure_drop": base_drop * ma / m0})) for ma in MACH]
    return group(binary, tmp, name, runs, lambda got: judge_mach(name, got, metric))


# Mach numbers of issue 7; 0.01 is the low-Mach reference.
MACH = (0.01, 0.05, 0.1, 0.2, 0.3)


def judge_mach(name, got, metric):
    """Bounds, each with its reason:
    - the error at Ma is at most Ma^2 (1% at Ma = 0.1, 9% at 0.3): the scale the Mach guard prints
      for the compressibility error. Measured: the pressure-driven channel's profile error is
      0.62-0.65 Ma^2, the sc drag's shift 0.10-0.12 Ma^2, so the printed scale is an upper bound;
    - the error grows as Ma^2: the observed order between Ma 0.1 and 0.3 lies in [1.7, 2.3]
      (measured 1.96 channel, 1.87 sc: Ma^4 terms and the Re^2 inertia of the sc array, also
      quadratic at fixed tau); a first-order error (a forcing or boundary inconsistency) gives 1;
    - no divergence up to 0.3 (stable to 0.5 measured), converged, finite;
    - the guard warned at 0.2 and 0.3 (its estimate is the Poiseuille peak for the channel and,
      for the sc array, Kozeny-Carman, which overestimates u by ~4x: it warns from Ma ~ 0.03)."""
    out = []
    ref = got["0.01"][2]
    if ref is None:
        return [(False, f"{name}: reference run exit {got['0.01'][0]}: {got['0.01'][1].strip()[-200:]}")]
    errs = {}
    for ma in MACH[1:]:
        rc, err, res, _ = got[f"{ma:g}"]
        ok = rc == 0 and res is not None and res.get("converged", False)
        if not ok:
            out.append((False, f"{name} Ma {ma:g}: exit {rc}, {err.strip()[-200:]}"))
            continue
        e = metric(res, ref)
        errs[ma] = e
        w = warned(err, "Mach")
        ok = math.isfinite(e) and abs(e) <= ma * ma and (w or ma < 0.2)
        out.append((ok, f"{name} Ma {res['mach']:.3f}: error {e:.3e} (bound Ma^2 = {ma * ma:.3g}), "
                        f"force balance {res['force_balance_error']:.2e}, guard {'warned' if w else 'silent'}"))
    if 0.1 in errs and 0.3 in errs and errs[0.1] > 0:
        p = math.log(abs(errs[0.3]) / abs(errs[0.1])) / math.log(3)
        out.append((1.7 <= p <= 2.3, f"{name}: observed order of the Mach error {p:.2f} (bound [1.7, 2.3])"))
    w0 = warned(got["0.01"][1], "Mach")
    out.append((not w0, f"{name}: no Mach warning at Ma 0.01"))
    return out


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
            if tol >= 1e-3:
                return ok, f"{metric} = {v:.5g}, error {e:+.3%} (bound {tol:.0%})"
            return ok, f"{metric} = {v:.12g}, error {e:+.2e} (bound {tol:.0e})"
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
        ("sc_3_nodes", sc, {"lattice.nodes_per_d_min": 3}, bounded("drag_K", ZICK_HOMSY_C0125, 0.15)),
        ("sc_4_nodes", sc, {"lattice.nodes_per_d_min": 4}, bounded("drag_K", ZICK_HOMSY_C0125, 0.15)),
        # Needs app::refuse_zero_drive called in run_flow.cpp (without it: exit 1, "non-finite value
        # in result at 'drag_K'", which does not name the key).
        ("zero_drive", sc, {"lattice.nodes_per_d_min": 6, "drive.pressure_drop": 0.0},
         expect_exit(2, "drive.pressure_drop")),
    ]
    cases += [
        # Under 3 nodes a grain is 1-8 voxels (the drag then off by tens of percent; figures in
        # docs/measurement-log.md): refused by the guard, naming the key.
        ("sc_2_nodes_refused", sc, {"lattice.nodes_per_d_min": 2}, expect_exit(2, "lattice.nodes_per_d_min")),
        # A sphere cut by the periodic boundary: a shift by whole nodes (6 of the 13-node cell moves
        # the centre from the cell's middle to its corner, cut by all three periodic faces) is an
        # exact symmetry of the lattice problem; only the order of sums changes. Bound 1e-9
        # relative (measured 2.5e-15); a wrong periodic image in voxelization, links or forces
        # shifts K by O(1/N) ~ 10%.
        ("sc_cut_by_periodic_faces", sc, {"lattice.nodes_per_d_min": 8, "geometry.offset": "[6.0, 6.0, 6.0]"},
         bounded("drag_K", None, 1e-9)),
    ]
    results = []

    def report(name, ok, text):
        results.append((name, ok, text))
        print(f"{'PASS' if ok else 'FAIL'}  {name:26s} {text}", flush=True)

    for name, scene, sets, check in cases:
        if check is None:
            continue
        if name == "sc_cut_by_periodic_faces":  # its reference: the uncut sphere
            rc0, err0, res0 = run(binary, scene, dict(sets, **{"geometry.offset": "[0.0, 0.0, 0.0]"}),
                                  os.path.join(tmp, name + "-ref"))
            if res0 is None:
                report(name, False, f"reference exit {rc0}: {err0.strip()[-200:]}")
                continue
            check = bounded("drag_K", res0["drag_K"], 1e-9)
        out = os.path.join(tmp, name)
        rc, err, res = run(binary, scene, sets, out)
        ok, text = check(rc, err, res)
        report(name, ok, text)

    # ---- Mach 0.05 to 0.3 (judge_mach has the bounds and why)
    chp = os.path.join(tmp, "channel-pressure.toml")
    with open(ch) as f, open(chp, "w") as g:
        g.write(f.read().replace("body_force = 10.0", "pressure_drop = 1.0e-3"))
    # Pressure faces (Zou-He), 4 widths long: against the exact parabola at mid-length.
    for ok, text in mach_sweep(binary, tmp, "mach_channel", chp, {"geometry.length": 4e-3}, 1e-3,
                               lambda r, ref: r["profile_l2_error"]):
        report("mach_channel", ok, text)
    # sc array at 8 nodes (periodic, the pressure drop applied as a body force): drag K against the
    # same array at Ma 0.01 (the staircase's own -6.5% is not a Mach error).
    for ok, text in mach_sweep(binary, tmp, "mach_sc", sc, {"lattice.nodes_per_d_min": 8}, 1e-4,
                               lambda r, ref: r["drag_K"] / ref["drag_K"] - 1):
        report("mach_sc", ok, text)

    # ---- grains: size ratio 5, touching, 1 % overlap, a one-node throat (packing scenes, body force)
    pk = {"lattice.tau": 5.0, "drive.body_force": 1e-3}  # TRT + halfway BB: steady state independent of tau
    big = [(3e-3, 3e-3, 3e-3, 5e-3)]
    small = [(0.5e-3, 0.5e-3, z * 1e-3, d) for z in (0.5, 1.75, 3.0, 4.25)] + \
            [(3e-3, 0.5e-3, 0.5e-3, d), (0.5e-3, 3e-3, 0.5e-3, d)]
    ratio = write_packing(tmp, "ratio5", big + small, (6e-3, 6e-3, 6e-3))

    def judge_ratio(got):
        """d_max/d_min = 5 at 4 and 6 nodes per d_min (the big grain at 20 and 30). Staircase
        spheres are first order: the validation envelope |e| <= 1.24/N (sc drag, c = 0.027-0.343),
        so two resolutions differ by at most 1.24/N1 + 1.24/N2: 10.3% for the big grain (measured
        2.4%), 52% for each small one and for the permeability (measured <= 13.6% and 5.2%).
        Force balance 1e-6: exact in the scheme at steady state, run.tolerance 1e-6 (measured
        3e-9). The small grains' 4 nodes must be warned about, naming the key."""
        r4, r6 = got["4"][2], got["6"][2]
        f4, f6 = forces(got["4"][3]), forces(got["6"][3])
        out = []
        for lab in ("4", "6"):
            r = got[lab][2]
            out.append((r["converged"] and r["force_balance_error"] <= 1e-6,
                        f"ratio5 N={lab}: force balance {r['force_balance_error']:.2e} (bound 1e-6)"))
        eb = float(f4[0]["fz"]) / float(f6[0]["fz"]) - 1
        out.append((abs(eb) <= 1.24 / 20 + 1.24 / 30, f"ratio5: big grain F_z, 4 vs 6 nodes/d_min: {eb:+.2%} (bound 10.3%)"))
        es = max((abs(float(a["fz"]) / float(b["fz"]) - 1) for a, b in zip(f4[1:], f6[1:])))
        out.append((es <= 1.24 / 4 + 1.24 / 6, f"ratio5: small grains F_z, worst {es:.2%} (bound 52%)"))
        ek = r4["permeability"] / r6["permeability"] - 1
        out.append((abs(ek) <= 1.24 / 4 + 1.24 / 6, f"ratio5: permeability {ek:+.2%} (bound 52%)"))
        out.append((warned(got["4"][1], "lattice.nodes_per_d_min"), "ratio5: under-resolution warning names the key"))
        return out

    for ok, text in group(binary, tmp, "ratio5", [(str(n), ratio, dict(pk, **{"lattice.nodes_per_d_min": n}))
                                                  for n in (4, 6)], judge_ratio):
        report("size_ratio_5", ok, text)

    def pair(name, sep):  # two spheres side by side across the flow, mirror images about x = 1.5 mm
        return write_packing(tmp, name, [(1.5e-3 - sep * d / 2, 0.75e-3, 0.75e-3, d),
                                         (1.5e-3 + sep * d / 2, 0.75e-3, 0.75e-3, d)], (3e-3, 1.5e-3, 1.5e-3))

    def judge_touch(got):
        """Touching (gap 0) and overlapping by 1% of d, 8 nodes per d. The plane x = 1.5 mm is a
        lattice mirror plane and the pair its mirror images: F_z equal to 1e-9 (round-off; measured
        identical). Force balance 1e-6 as above (measured 7e-9). The 1% overlap moves each surface
        by 0.04 dx, so at most one layer of staircase nodes changes: F_z within 1/N = 12.5%
        (measured identical: no node changes side)."""
        out = []
        for lab in ("touch", "overlap"):
            r, f = got[lab][2], forces(got[lab][3])
            a, b = float(f[0]["fz"]), float(f[1]["fz"])
            out.append((r["converged"] and r["force_balance_error"] <= 1e-6 and abs(a - b) <= 1e-9 * abs(a),
                        f"{lab}: force balance {r['force_balance_error']:.2e} (1e-6), mirror F_z {abs(a - b) / abs(a):.1e} (1e-9)"))
        ft, fo = forces(got["touch"][3]), forces(got["overlap"][3])
        e = float(fo[0]["fz"]) / float(ft[0]["fz"]) - 1
        out.append((abs(e) <= 0.125, f"overlap 1% vs touching: F_z {e:+.2e} (bound 12.5%)"))
        return out

    for ok, text in group(binary, tmp, "pair", [("touch", pair("touch", 1.0), dict(pk, **{"lattice.nodes_per_d_min": 8})),
                                                ("overlap", pair("overlap", 0.99), dict(pk, **{"lattice.nodes_per_d_min": 8}))],
                          judge_touch):
        report("touching_overlapping", ok, text)

    # One-node throat between two spheres: d = 8 dx centred on cell faces 9 dx apart leave exactly
    # the node column x = 8 (and its periodic twin x = 17) between their staircases.
    dx = d / 8
    throat = write_packing(tmp, "throat", [(4 * dx, 4 * dx, 6 * dx, d), (13 * dx, 4 * dx, 6 * dx, d)], (18 * dx, 8 * dx, 12 * dx))

    def judge_throat(got):
        """Finishes, converged, finite permeability > 0; force balance 1e-6 for the body force
        (measured 1e-9) and for Zou-He faces (measured 1.3e-9; the face error at dp = 1e-4 Pa is
        ~Ma^2 ~ 1e-8). Mass conservation at the throat is checked at the lattice level
        (tests/unit/lbm/test_throat.cpp), which result.json cannot show."""
        out = []
        for lab, (rc, err, r, _) in got.items():
            ok = rc == 0 and r["converged"] and r["permeability"] > 0 and r["force_balance_error"] <= 1e-6
            out.append((ok, f"throat ({lab}): k = {r['permeability']:.3e} m^2, force balance {r['force_balance_error']:.2e} (1e-6)"))
        return out

    thp = write_packing(tmp, "throat_p", [(4 * dx, 4 * dx, 6 * dx, d), (13 * dx, 4 * dx, 6 * dx, d)],
                        (18 * dx, 8 * dx, 12 * dx), "pressure_drop = 1.0e-4")
    for ok, text in group(binary, tmp, "throat", [("body force", throat, dict(pk, **{"lattice.nodes_per_d_min": 8})),
                                                  ("pressure", thp, {"lattice.nodes_per_d_min": 8})], judge_throat):
        report("one_node_throat", ok, text)

    # ---- A solid layer of overlapping grains spans the box between the pressure faces. Without
    # the guard (app::refuse_no_fluid_path, called by run_flow.cpp) it ran 20 000 steps and
    # reported a permeability of -4e-20 m^2: it must stop with exit 2 naming the layer and keys.
    if True:
        sp = [((i + 0.5) * 0.5e-3, (j + 0.5) * 0.5e-3, 1.5e-3, 0.8e-3) for i in range(4) for j in range(4)]
        blocked = write_packing(tmp, "blocked", sp, (2e-3, 2e-3, 3e-3), "pressure_drop = 1.0e-3")
        rc, err, res = run(binary, blocked, {"lattice.nodes_per_d_min": 8, "run.max_steps": 2000}, os.path.join(tmp, "blocked"))
        ok, text = expect_exit(2, "no fluid path", "geometry.file")(rc, err, res)
        report("no_fluid_path", ok, text)
    return 0 if all(r[1] for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
