#!/usr/bin/python3
"""Issue 19: the simple cubic array (c = 0.216, Bouzidi, TRT) at Re_d 1, 3 and 10 against the
OpenFOAM runs of reference_cases/openfoam/sc_array_inertial: where the error constants of the
validation cases sc_inertial_re1/re3/re10 come from.

For each drive f (70, 210, 700: the stored OpenFOAM drives) and N = 12, 16, 24, 32 nodes per
diameter, two runs on one lattice and tau: at f and at f = 1 (Re 0.014); the inertial increase
inc = K(f)/K(1) - 1. tau holds the peak Mach number near 0.05 (TAU_RULE below; the case files use
the same values). At N = 16 the Re 3 and Re 10 drives also run at Ma 0.025 and 0.1.
Prints and writes OUT/sc_inertial_study.csv, OUT/sc_inertial_study.md and a figure:
  C    = max |inc - inc_OF| N^2 / inc_OF over the Ma 0.05 runs at Re 3 and 10 (the resolution term);
  C_Ma = the slope of inc against Ma^2 at N = 16 (least squares over the three Mach numbers).

  /usr/bin/python3 validation/sc_inertial_study.py [--bin build/bin/quicksand] [--out validation/out/sc_inertial_study]
      [--packing]
About 4 minutes on 2 cores.

--packing: the same for the 24-grain packing of validation/openfoam_packing_forces (halfway
bounce-back) against reference_cases/openfoam/packing_forces_inertial, the cases
packing_inertial_re3/re8: drops 1.6 and 5 Pa at N = 8 and 12 nodes per d_min, each with its
creeping-flow run (0.001 Pa) on the same lattice and tau (PACKING_TAU_RULE); the drag increase
(dp/U)/(dp0/U0) - 1; C = Roache's two-grid index (FS 3, order 1) of the N = 8 and 12 increases,
times 12 / inc, the larger over the drops. About 15 minutes.
"""
import argparse
import csv
import json
import math
from pathlib import Path

import numpy as np

import metrics
import qsrun

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "scenes/flow/sc-0125.toml"
C_SOLID, D, RHO, NU = 0.216, 1e-3, 1000.0, 1e-6
DRIVES = {70: 1.02, 210: 3.05, 700: 9.9}  # f: Re_d it gives (OpenFOAM), for the tau rule
STOKES = 1


def tau_rule(re, n, mach):
    """tau for a peak Mach number `mach`: Ma scales as Re nu_lu / N, measured 0.058 at tau 1, N 16, Re 1."""
    nu_lu = (1 / 6) * (mach / 0.058) * (n / 16) / re
    return round(min(1.0, 0.5 + 3 * nu_lu), 4)


def pressure_drop(f):
    a = (3 * C_SOLID / (4 * math.pi)) ** (1 / 3)
    cell = D / (2 * a)
    return f * RHO * NU ** 2 / cell ** 2  # f = G L^3/(rho nu^2), G = dp / L


def solve(binary, out, f, n, tau):
    sets = {"geometry.solid_fraction": C_SOLID, "geometry.offset": "[0.0, 0.0, 0.0]",
            "lattice.solid_boundary": '"bouzidi"', "lattice.nodes_per_d_min": n, "lattice.tau": tau,
            "drive.pressure_drop": repr(pressure_drop(f)), "run.tolerance": 1e-9, "run.max_steps": 400000}
    r = qsrun.run(binary, SCENE, out, sets, timeout=1800, check=True, what=f"f {f} N {n} tau {tau}").result()
    if not r["converged"]:
        raise SystemExit(f"{out}: not converged")
    return r


PACKING_SCENE = ROOT / "validation/openfoam_packing_forces/scene.toml"
PACKING_DROPS = {1.6: 3.0, 5.0: 9.0}  # Pa: Re on d_min it gives (measured), for the tau rule


def packing_tau_rule(re, n, mach=0.05):
    """Ma 0.041 measured at tau 0.55, N 8, Re 3; Ma scales as Re nu_lu / N."""
    nu_lu = (0.55 - 0.5) / 3 * (mach / 0.041) * (n / 8) * (3.0 / re)
    return round(min(1.0, 0.5 + 3 * nu_lu), 4)


def packing(a, out):
    summary = json.loads(metrics._verified(ROOT / "reference_cases/openfoam/packing_forces_inertial/summary.json").read_text())
    rows = []
    for n in (8, 12):
        for dp, re in PACKING_DROPS.items():
            tau = packing_tau_rule(re, n)
            res = []
            for drop in (dp, 0.001):
                sets = {"lattice.nodes_per_d_min": n, "lattice.tau": tau, "drive.pressure_drop": drop,
                        "run.tolerance": 1e-8, "run.max_steps": 600000}
                r = qsrun.run(a.bin, PACKING_SCENE, out / f"packing_n{n}_dp{dp}" / f"drop{drop}", sets, timeout=3600,
                              check=True).result()
                if not r["converged"]:
                    raise SystemExit(f"packing N {n} dp {drop}: not converged")
                res.append(r)
            inc = (dp / res[0]["superficial_velocity"]) / (0.001 / res[1]["superficial_velocity"]) - 1
            rows.append({"drop": dp, "nodes": n, "tau": tau, "reynolds": res[0]["reynolds"], "mach": res[0]["mach"], "increase": inc})
            print(f"packing dp {dp} N {n} tau {tau} Re {res[0]['reynolds']:.3f} Ma {res[0]['mach']:.4f}: increase {inc:.5f}", flush=True)
    c = 0.0
    for dp in PACKING_DROPS:
        i8, i12 = (next(r["increase"] for r in rows if r["drop"] == dp and r["nodes"] == n) for n in (8, 12))
        gci = 3.0 * abs(i12 - i8) / (12 / 8 - 1)
        pi = dp * summary["d_min"] ** 2 / (1000 * 1e-12)  # the scene's water: rho 1000, nu 1e-6
        e = min(summary["drives"], key=lambda e: abs(e["drive_number"] / pi - 1))
        print(f"dp {dp}: GCI at N 12 {gci:.5f}, C = {gci * 12 / i12:.3f}; OpenFOAM {e['drag_increase']:.5f} +- "
              f"{e['drag_increase_uncertainty']:.5f}, quicksand N 12 {i12:.5f} ({i12 - e['drag_increase']:+.5f})")
        c = max(c, gci * 12 / i12)
    print(f"C = {c:.3f}")
    with open(out / "packing_inertial_study.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=str(ROOT / "build/bin/quicksand"))
    ap.add_argument("--out", default=str(ROOT / "validation/out/sc_inertial_study"))
    ap.add_argument("--packing", action="store_true", help="the 24-grain packing instead (about 15 minutes)")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if a.packing:
        return packing(a, out)
    ref = {int(e["body_force"]): e for e in json.loads(
        metrics._verified(ROOT / "reference_cases/openfoam/sc_array_inertial/summary.json").read_text())["drives"]}
    trials = [(f, n, 0.05) for n in (12, 16, 24, 32) for f in DRIVES] + [(f, 16, m) for f in (210, 700) for m in (0.025, 0.1)]
    rows = []
    for f, n, mach in trials:
        tau = tau_rule(DRIVES[f], n, mach)
        tag = f"f{f}_n{n}_tau{tau}"
        r1 = solve(a.bin, out / tag, f, n, tau)
        r0 = solve(a.bin, out / (tag + "_stokes"), STOKES, n, tau)
        inc = r1["drag_K"] / r0["drag_K"] - 1
        e = inc - ref[f]["increase"]
        rows.append({"drive": f, "nodes": n, "tau": tau, "reynolds": r1["reynolds"], "mach": r1["mach"],
                     "K": r1["drag_K"], "K_stokes": r0["drag_K"], "increase": inc, "increase_openfoam": ref[f]["increase"],
                     "difference": e, "scaled_difference": abs(e) * n * n / ref[f]["increase"],
                     "mass_leak_per_step": r1["mass_leak_per_step"], "wall_s": r1["wall_time_s"] + r0["wall_time_s"]})
        print(f"f {f:4d} N {n:2d} tau {tau:.4f} Re {r1['reynolds']:.3f} Ma {r1['mach']:.4f}: inc {inc:.6f} "
              f"(OpenFOAM {ref[f]['increase']:.6f}, {e:+.2e}, |e|N^2/inc {abs(e) * n * n / ref[f]['increase']:.2f})", flush=True)
    with open(out / "sc_inertial_study.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    c_res = max(r["scaled_difference"] for r in rows if r["drive"] in (210, 700) and abs(r["mach"] - 0.05) < 0.01)
    c_ma = {}
    for f in (210, 700):
        pts = np.array([(r["mach"] ** 2, r["increase"]) for r in rows if r["drive"] == f and r["nodes"] == 16])
        c_ma[f] = float(np.polyfit(pts[:, 0], pts[:, 1], 1)[0])
    lines = ["| f | Re | N | tau | Ma | inc (quicksand) | inc (OpenFOAM 48^3) | difference | abs(e) N^2 / inc |",
             "|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['drive']} | {r['reynolds']:.2f} | {r['nodes']} | {r['tau']} | {r['mach']:.3f} | {r['increase']:.6f} | "
              f"{r['increase_openfoam']:.6f} | {r['difference']:+.2e} | {r['scaled_difference']:.2f} |" for r in rows]
    lines += ["", f"C = {c_res:.2f} (largest abs(e) N^2 / inc at Re 3 and 10, Ma 0.05); "
                  f"C_Ma = {c_ma[210]:.4f} (Re 3), {c_ma[700]:.4f} (Re 10)"]
    (out / "sc_inertial_study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines[-1:]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    for k, f in enumerate(DRIVES):
        rs = [r for r in rows if r["drive"] == f and abs(r["mach"] - 0.05) < 0.01]
        ax[k].plot([r["nodes"] for r in rs], [r["increase"] for r in rs], "o-", label="quicksand (Bouzidi, TRT)")
        e = ref[f]
        ax[k].axhspan(e["increase"] - e["increase_error_48"], e["increase"] + e["increase_error_48"], color="0.8",
                      label="OpenFOAM 48^3 +- its error")
        ax[k].axhline(e["increase"], color="k", lw=0.8)
        ax[k].set_title(f"Re {e['reynolds']:.1f} (f = {f})")
        ax[k].set_xlabel("nodes per diameter")
    ax[0].set_ylabel("K(Re) / K(Stokes) - 1")
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "sc_inertial_study.png", dpi=110)
    print(f"wrote {out}/sc_inertial_study.csv, .md, .png")


if __name__ == "__main__":
    main()
