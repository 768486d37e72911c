#!/usr/bin/python3
"""Speed against accuracy (issue 7, part 1): `make tradeoff`.

Sweeps lattice settings over three cases and writes validation/out/tradeoff.csv (case,setting,
collision,tau,precision,nodes_per_diameter,error,wall_time_s,memory_mib,mlups,...);
reports/fig_tradeoff.py draws the Pareto plot from it. Prints, per case, the cheapest setting
(wall time) that reaches 1 % and 5 %.

Cases:
  sc_drag_c0125         simple cubic array, c = 0.125: drag K against Zick & Homsy (4.292)
  packing_permeability  the small-30 deposited packing (scenes/quick/small-30.toml): the
                        permeability of the reference flow against the finest setting swept
                        (Bouzidi/TRT/double at 24 nodes per d_min); wall time = the LBM stages
  critical_gradient     the same runs: the intersection i_c against the classical value
                        (rho_s - rho_w)(1 - n)/rho_w with that run's lattice porosity;
                        wall time = the whole run (its DEM part, ~8 s, is the same in all).
                        What a user gets, lattice error and the 30-grain sample's physics together
                        (its slices cross zero up to 7 % apart)
  critical_gradient_lattice  the same intersections against the finest setting's: the lattice's
                        own error on i_c, free of the sample's physics
  critical_gradient_regime  flow.regime on a column where it matters (small-30's column of
                        0.6-1.2 mm grains, Re 6 at i_c; validation/inertial_study.py's medium30_n8):
                        the intersection of the linear model and of the inertial path at the Mach
                        bounds 0.1 and 0.2 of its solves against the inertial path's at 0.05, and
                        what each costs (wall time and LBM steps, the inertial solves included)

  /usr/bin/python3 validation/tradeoff.py [--bin build/bin/quicksand] [--full] [--cases sc,small30,regime]

Rows of cases not swept in this call are kept from the existing tradeoff.csv. sc runs are capped
at 20 000 steps x max(1, 0.5/(tau - 1/2)) (steady tolerance 1e-7), small-30 flows at 60 000 (1e-6): runs converge well
before; one that stalls is recorded with converged = False and never counts as an accuracy
level. Float and double share the tolerance (population shifting keeps float's signal). The default grid is the subset this 2-core machine affords; --full adds finer
resolutions for the packing, tau 0.55-1.5 at every resolution and every collision x precision family. Timings are one run each:
relative, not absolute, figures (the machine may be shared).
"""
import argparse
import csv
import itertools
import json
import sys
from pathlib import Path

import inertial_study  # its scenes (this folder is on sys.path)
import qsrun

ROOT = Path(__file__).resolve().parents[1]
ZH = qsrun.zick_homsy()  # Zick & Homsy 1982, Table 2: K by solid fraction
COLS = ["case", "setting", "collision", "tau", "precision", "nodes_per_diameter", "error", "wall_time_s",
        "memory_mib", "mlups", "solid_boundary", "converged", "reference", "value", "lbm_steps"]


def run(binary, scene, sets, out, tol_key, steps_key, max_steps, tol):
    # One steady tolerance for both precisions: with population shifting (the arrays hold
    # f - w rho0) float converges to 1e-8 like double (tests/unit/lbm/test_float_shift.cpp).
    r = qsrun.run(binary, ROOT / scene, out, [f"{tol_key}={tol}", f"{steps_key}={max_steps}"]
                  + [f"{k}={v}" for k, v in sets.items()])
    if not r.ok:
        return None, r.wall_s, r.last_line() or "failed"
    return r.result(), r.wall_s, ""


def summarize(rows):
    """Cheapest setting per case and target. A setting counts only if it and every finer
    resolution of the same family (solid, collision, tau, precision) stay within the target and
    converged: the staircase error changes sign with resolution, and a lucky crossing is not an
    accuracy level. A case's reference run (error 0 by construction) is not a candidate."""
    for case in dict.fromkeys(r["case"] for r in rows):
        fam = {}
        for r in rows:
            if r["case"] == case and str(r.get("reference", "False")) != "True":
                fam.setdefault((r.get("solid_boundary"), r["collision"], str(r["tau"]), r["precision"]), []).append(r)
        for target in (0.01, 0.05):
            ok = []
            for members in fam.values():
                members.sort(key=lambda r: float(r["nodes_per_diameter"]))
                for k, r in enumerate(members):
                    if all(abs(float(x["error"])) <= target and str(x["converged"]) == "True" for x in members[k:]):
                        ok.append(r)
                        break
            if ok:
                best = min(ok, key=lambda r: float(r["wall_time_s"]))
                print(f"{case}: cheapest within {100 * target:g} % (and at every finer resolution swept): "
                      f"{best['setting']} ({100 * float(best['error']):+.2f} %, {float(best['wall_time_s']):.1f} s)")
            else:
                print(f"{case}: no setting within {100 * target:g} % at every finer resolution swept")


def sweep_sc(a, out):
    """Every solid x collision x precision at tau 1 over 6-32 nodes per diameter, and tau 0.55,
    0.8 and 1.5 (double) at 12 and 16 nodes: the tau dependence of BGK and MRT against TRT's
    tau-independent steady state. Low tau costs steps like 1/(tau - 1/2), hence the subset;
    --full sweeps every tau at every resolution."""
    solids, colls = ["halfway_bounce_back", "bouzidi"], ["bgk", "trt", "mrt"]
    if a.full:
        grid = list(itertools.product(solids, colls, [0.55, 0.8, 1.0, 1.5], ["double", "float"],
                                      [6, 8, 12, 16, 24, 32]))
    else:
        grid = list(itertools.product(solids, colls, [1.0], ["double", "float"], [6, 8, 12, 16, 24, 32]))
        grid += list(itertools.product(solids, colls, [0.55, 0.8, 1.5], ["double"], [12, 16]))
    rows = []
    for k, (sb, c, tau, p, n) in enumerate(grid, 1):
        setting = f"{sb}/{c}/tau{tau}/{p}/N{n}"
        sets = {"lattice.solid_boundary": sb, "lattice.collision": c, "lattice.tau": tau,
                "lattice.precision": p, "lattice.nodes_per_d_min": n}
        # The diffusion time grows like 1/(tau - 1/2): the step cap with it.
        cap = int(20000 * max(1.0, 0.5 / (tau - 0.5)))
        j, wall, err = run(a.bin, "scenes/flow/sc-0125.toml", sets, out / "tradeoff_run", "run.tolerance",
                           "run.max_steps", cap, "1e-7")
        if j is None:
            print(f"[sc {k}/{len(grid)}] {setting}: {err}", file=sys.stderr)
            continue
        e = j["drag_K"] / ZH[0.125] - 1
        rows.append({"case": "sc_drag_c0125", "setting": setting, "collision": c, "tau": tau, "precision": p,
                     "nodes_per_diameter": n, "error": e, "wall_time_s": j["wall_time_s"],
                     "memory_mib": max(s["peak_memory_mib"] for s in j["stages"]), "mlups": j["mlups"],
                     "solid_boundary": sb, "converged": j["converged"], "reference": False, "value": j["drag_K"]})
        print(f"[sc {k}/{len(grid)}] {setting}: error {100 * e:+.2f} %, {j['wall_time_s']:.1f} s", file=sys.stderr)
    return rows


# The packing's reference: Bouzidi/TRT/double at 24 nodes per d_min (11 min on 2 cores). Against
# it, 12 and 16 nodes extrapolate (order 2, Richardson) to a limit 3 % below it: the errors of the
# table are against the finest run, as the issue asks, and say so.
SMALL30_REF = ("bouzidi", "trt", 1.0, "double", 24)


def sweep_small30(a, out):
    """One quick-condition run per setting on scenes/quick/small-30.toml gives two rows: the
    reference flow's permeability (against SMALL30_REF) and the intersection i_c (against the
    classical value of the same run)."""
    if a.full:
        fams = [(sb, c, 1.0, p) for sb in ("halfway_bounce_back", "bouzidi") for c in ("bgk", "trt", "mrt")
                for p in ("double", "float")]
    else:
        fams = [("halfway_bounce_back", "trt", 1.0, "double"), ("bouzidi", "trt", 1.0, "double"),
                ("halfway_bounce_back", "mrt", 1.0, "double"), ("halfway_bounce_back", "trt", 1.0, "float")]
    grid = [SMALL30_REF] + [f + (n,) for f in fams for n in (4, 6, 8, 12)]
    grid += [("halfway_bounce_back", "trt", 1.0, "double", 16), ("bouzidi", "trt", 1.0, "double", 16)]
    runs = []
    for k, (sb, c, tau, p, n) in enumerate(grid, 1):
        setting = f"{sb}/{c}/tau{tau}/{p}/N{n}"
        sets = {"lattice.solid_boundary": sb, "lattice.collision": c, "lattice.tau": tau,
                "lattice.precision": p, "lattice.nodes_per_d_min": n}
        if k == 1 and a.small30_reference:  # an earlier run of the reference setting, reused
            j = json.loads(Path(a.small30_reference).read_text())
            lat = j["lattice"]
            if (lat["solid_boundary"], lat["collision"], float(lat["tau"]), lat["precision"],
                    float(lat["nodes_per_d_min"])) != (sb, c, tau, p, float(n)):
                raise SystemExit(f"tradeoff: {a.small30_reference} is not a run of {setting}")
            runs.append(((sb, c, tau, p, n), setting, j))
            print(f"[small30 1/{len(grid)}] {setting}: reused {a.small30_reference}", file=sys.stderr)
            continue
        j, wall, err = run(a.bin, "scenes/quick/small-30.toml", sets, out / "tradeoff_run", "flow.tolerance",
                           "flow.max_steps", 60000, "1e-6")
        if j is None:
            print(f"[small30 {k}/{len(grid)}] {setting}: {err}", file=sys.stderr)
            if k == 1:
                raise SystemExit(f"tradeoff: the reference run {setting} failed: {err}")
            continue
        runs.append(((sb, c, tau, p, n), setting, j))
        print(f"[small30 {k}/{len(grid)}] {setting}: k {j['reference_flow']['permeability']:.4g} m^2, "
              f"i_c {j['critical_gradient']:.4f} (classical {j['critical_gradient_analytic']:.4f}), "
              f"{j['wall_time_s']:.1f} s", file=sys.stderr)
    k_ref = runs[0][2]["reference_flow"]["permeability"]
    ic_ref = runs[0][2]["critical_gradient"]
    rows = []
    for key, setting, j in runs:
        sb, c, tau, p, n = key
        rf = j["reference_flow"]
        lbm = sum(s["wall_time_s"] for s in j["stages"] if s["name"].startswith("lbm"))
        steps = rf["lbm_steps"] + sum(x["lbm_steps"] for x in j.get("linearity_checks", []))
        fluid_nodes = j["porosity_lattice"] * j["sample_area"] * j["sample_length"] / j["units"]["dx"] ** 3
        base = {"setting": setting, "collision": c, "tau": tau, "precision": p, "nodes_per_diameter": n,
                "memory_mib": max(s["peak_memory_mib"] for s in j["stages"]),
                "mlups": fluid_nodes * steps / max(lbm, 1e-9) / 1e6,  # sample slab only: a lower bound
                "solid_boundary": sb, "converged": rf["converged"]}
        rows.append(dict(base, case="packing_permeability", reference=key == SMALL30_REF,
                         error=rf["permeability"] / k_ref - 1, wall_time_s=lbm, value=rf["permeability"]))
        rows.append(dict(base, case="critical_gradient", reference=False,
                         error=j["critical_gradient"] / j["critical_gradient_analytic"] - 1,
                         wall_time_s=j["wall_time_s"], value=j["critical_gradient"]))
        rows.append(dict(base, case="critical_gradient_lattice", reference=key == SMALL30_REF,
                         error=j["critical_gradient"] / ic_ref - 1, wall_time_s=j["wall_time_s"],
                         value=j["critical_gradient"]))
    return rows


# The column of validation/inertial_study.py's medium30_n8.
REGIME_SCENE, REGIME_SETS, _ = inertial_study.SCENES["medium30_n8"]


# (setting label, overrides): the linear model, and the inertial path at three Mach bounds of its
# solves (flow.inertial_mach: the lower, the smaller tau and the more steps); the reference is the
# inertial path at the lowest bound.
REGIME_SETTINGS = (("inertial Ma 0.05", {"flow.regime": '"inertial"', "flow.inertial_mach": 0.05}),
                   ("inertial Ma 0.1", {"flow.regime": '"inertial"', "flow.inertial_mach": 0.1}),
                   ("inertial Ma 0.2", {"flow.regime": '"inertial"', "flow.inertial_mach": 0.2}),
                   ("stokes", {"flow.regime": '"stokes"'}))


def sweep_regime(a, out):
    """flow.regime's trade: the same column on the linear model and on the inertial path at three
    Mach bounds (the lowest is the reference, error 0 by construction); error = intersection /
    the reference's - 1."""
    runs = {}
    for label, sets in REGIME_SETTINGS:
        r = qsrun.run(a.bin, ROOT / REGIME_SCENE, out / "tradeoff_run", {**REGIME_SETS, **sets})
        if not r.ok:
            raise SystemExit(f"tradeoff: {r.error('flow.regime ' + label)}")
        runs[label] = r.result()
        print(f"[regime] {label}: i_c {runs[label]['critical_gradient']:.4f}, {runs[label]['wall_time_s']:.1f} s",
              file=sys.stderr)
    ref_label = REGIME_SETTINGS[0][0]
    ref = runs[ref_label]["critical_gradient"]
    rows = []
    for label, j in runs.items():
        lat = j["lattice"]
        solves = j["linearity_checks"] + j["regime"].get("solves", [])
        steps = j["reference_flow"]["lbm_steps"] + sum(x["lbm_steps"] for x in solves)
        rows.append({"case": "critical_gradient_regime", "setting": f"regime {label}/N{lat['nodes_per_d_min']:g}",
                     "collision": lat["collision"], "tau": j["regime"].get("tau", lat["tau"]), "precision": lat["precision"],
                     "nodes_per_diameter": lat["nodes_per_d_min"], "solid_boundary": lat["solid_boundary"],
                     "error": j["critical_gradient"] / ref - 1, "wall_time_s": j["wall_time_s"],
                     "memory_mib": max(s["peak_memory_mib"] for s in j["stages"]), "mlups": "",
                     "converged": j["converged"] and all(x["converged"] for x in solves),
                     "reference": label == ref_label, "value": j["critical_gradient"], "lbm_steps": steps})
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=str(ROOT / "build/bin/quicksand"))
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "validation/out"))
    ap.add_argument("--cases", default="sc,small30,regime",
                    help="case groups to sweep: sc, small30, regime (comma-separated)")
    ap.add_argument("--summarize", action="store_true", help="only summarize an existing tradeoff.csv")
    ap.add_argument("--small30-reference", metavar="RESULT_JSON",
                    help="result.json of an earlier run of the small-30 reference setting, instead of running it")
    a = ap.parse_args(argv)
    out = Path(a.out)
    if a.summarize:
        summarize(list(csv.DictReader(open(out / "tradeoff.csv"))))
        return 0
    want = [c.strip() for c in a.cases.split(",") if c.strip()]
    unknown = set(want) - {"sc", "small30", "regime"}
    if unknown:
        ap.error(f"unknown case group(s) {sorted(unknown)}: choose from sc, small30, regime")
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    if "sc" in want:
        rows += sweep_sc(a, out)
    if "small30" in want:
        rows += sweep_small30(a, out)
    if "regime" in want:
        rows += sweep_regime(a, out)
    swept = {r["case"] for r in rows}
    old = out / "tradeoff.csv"
    if old.exists():  # keep the rows of the cases this call did not sweep
        rows = [r for r in csv.DictReader(open(old)) if r["case"] not in swept] + rows
    with open(old, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLS, restval="", extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    summarize(rows)
    print(f"wrote {old} ({len(rows)} rows)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
