#!/usr/bin/python3
"""Speed against accuracy (issue 7, part 1): `make tradeoff`.

Sweeps lattice settings over the simple cubic drag case (c = 0.125 against Zick & Homsy) and
writes validation/out/tradeoff.csv (case,setting,collision,tau,precision,nodes_per_diameter,
error,wall_time_s,memory_mib,mlups); reports/fig_tradeoff.py draws the Pareto plot from it.
Prints, per case, the cheapest setting (wall time) that reaches 1 % and 5 %.

  /usr/bin/python3 validation/tradeoff.py [--bin build/bin/quicksand] [--full]

Every run is capped at 20 000 steps: the double runs converge well before; float runs stall
above the steady tolerance (absolute populations in float lose the small velocity signal to
round-off) and are recorded with converged = False. The default grid is the subset this 2-core machine affords in ~15 minutes; --full adds the
finer resolutions, tau 0.55/1.5 and the solid-boundary axis. Timings are medians of one run each:
relative, not absolute, figures (the machine may be shared).
"""
import argparse
import csv
import itertools
import json
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ZH = {0.125: 4.292}  # Zick & Homsy 1982, shared/reference/zick-homsy-1982-simple-cubic.csv


def run(binary, sets, out):
    # Steady tolerance per precision: float's windowed residual bottoms out near 1e-7 (round-off),
    # so 1e-7 would run it to max_steps; 1e-5 leaves ~1e-4 of the drag to come in either.
    tol = "1e-5" if sets.get("lattice.precision") == "float" else "1e-7"
    cmd = [binary, "run", str(ROOT / "scenes/flow/sc-0125.toml"), "--out", str(out), "--quiet",
           "--set", f"run.tolerance={tol}", "--set", "run.max_steps=20000"] + [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if r.returncode != 0:
        return None, wall, r.stderr.strip().splitlines()[-1] if r.stderr else "failed"
    return json.loads((out / "result.json").read_text()), wall, ""


def summarize(rows):
    """Cheapest setting per target. A setting counts only if it and every finer resolution of the
    same family (solid, collision, tau, precision) stay within the target and converged: the
    staircase error changes sign with resolution, and a lucky crossing is not an accuracy level."""
    fam = {}
    for r in rows:
        fam.setdefault((r.get("solid_boundary"), r["collision"], str(r["tau"]), r["precision"]), []).append(r)
    for target in (0.01, 0.05):
        ok = []
        for members in fam.values():
            members.sort(key=lambda r: float(r["nodes_per_diameter"]))
            for k, r in enumerate(members):
                finer = members[k:]
                if all(abs(float(x["error"])) <= target and str(x["converged"]) == "True" for x in finer):
                    ok.append(r)
                    break
        if ok:
            best = min(ok, key=lambda r: float(r["wall_time_s"]))
            print(f"sc_drag_c0125: cheapest within {100 * target:g} % (and at every finer resolution swept): "
                  f"{best['setting']} ({100 * float(best['error']):+.2f} %, {float(best['wall_time_s']):.1f} s)")
        else:
            print(f"sc_drag_c0125: no setting within {100 * target:g} % at all finer resolutions")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=str(ROOT / "build/bin/quicksand"))
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "validation/out"))
    ap.add_argument("--summarize", action="store_true", help="only summarize an existing tradeoff.csv")
    a = ap.parse_args(argv)
    if a.summarize:
        summarize(list(csv.DictReader(open(Path(a.out) / "tradeoff.csv"))))
        return 0
    npd = [6, 8, 12, 16, 24, 32] if a.full else [6, 8, 12, 16]
    coll = ["bgk", "trt", "mrt"]
    taus = [0.55, 0.8, 1.0, 1.5] if a.full else [1.0]
    prec = ["double", "float"]
    solid = ["halfway_bounce_back", "bouzidi"]
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    grid = list(itertools.product(solid, coll, taus, prec, npd))
    for k, (sb, c, tau, p, n) in enumerate(grid, 1):
        setting = f"{sb}/{c}/tau{tau}/{p}/N{n}"
        sets = {"lattice.solid_boundary": sb, "lattice.collision": c, "lattice.tau": tau,
                "lattice.precision": p, "geometry.nodes_per_diameter": n}
        j, wall, err = run(a.bin, sets, out / "tradeoff_run")
        if j is None:
            print(f"[{k}/{len(grid)}] {setting}: {err}", file=sys.stderr)
            continue
        e = j["drag_K"] / ZH[0.125] - 1
        mem = max(s["peak_memory_mib"] for s in j["stages"])
        rows.append({"case": "sc_drag_c0125", "setting": setting, "collision": c, "tau": tau, "precision": p,
                     "nodes_per_diameter": n, "error": e, "wall_time_s": j["wall_time_s"], "memory_mib": mem,
                     "mlups": j["mlups"], "solid_boundary": sb, "converged": j["converged"]})
        print(f"[{k}/{len(grid)}] {setting}: error {100 * e:+.2f} %, {j['wall_time_s']:.1f} s", file=sys.stderr)
    cols = ["case", "setting", "collision", "tau", "precision", "nodes_per_diameter", "error", "wall_time_s",
            "memory_mib", "mlups", "solid_boundary", "converged"]
    with open(out / "tradeoff.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    summarize(rows)
    print(f"wrote {out / 'tradeoff.csv'} ({len(rows)} runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
