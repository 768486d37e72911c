#!/usr/bin/python3
"""Issue 18: --log-json writes one JSON object a line per progress event.

Runs a small quick condition (scenes/quick/small-30.toml, a short ramp) with --log-json and
--quiet (the events do not depend on the terminal) and checks that every line parses on its own
with stage, step, fraction, eta_s, target, values, line and time_s; that every stage of the
pipeline reports (the deposition and its relaxation with friction, the relaxation at rest, the
LBM reference and linearity solves, the ramp); that fractions lie in [0, 1], never fall within a
stage and reach 1 at its end and not before; that the ramp's fraction is its gradients done over
gradient.steps; that eta_s is null or >= 0 and 0 when done; that time_s never falls;
and that the ramp reports each of its gradients.
Usage: check_log_json.py QUICKSAND WORKDIR
"""
import json
import math
import sys
from pathlib import Path

root = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(root / "validation"))
import qsrun  # noqa: E402

binary, work = sys.argv[1], Path(sys.argv[2])
STEPS = 6  # gradient.steps below
EXPECTED = ["deposition", "relax_with_friction", "dem_rest", "lbm_reference", "lbm_linearity_2x", "ramp"]
failures = 0


def check(name, ok, detail):
    global failures
    failures += not ok
    print(f"{'PASS' if ok else 'FAIL'} {name}: {detail}")


work.mkdir(parents=True, exist_ok=True)
log = work / "progress.jsonl"
r = qsrun.run(binary, root / "scenes/quick/small-30.toml", work / "q",
              [f"gradient.steps={STEPS}", "gradient.linearity=[2.0]", "onset.bisection_steps=0"], args=["--log-json", log])
if not r.ok:
    print(r.stdout, r.stderr)
    sys.exit(f"FAIL run: exit {r.returncode}")

events, bad = [], []
for n, text in enumerate(log.read_text().splitlines(), 1):
    try:
        e = json.loads(text)
        events.append(e)
    except json.JSONDecodeError as err:
        bad.append(f"line {n}: {err}")
check("every line parses", not bad and events, f"{len(events)} events" + (f"; {bad[:3]}" if bad else ""))
keys = {"stage", "step", "fraction", "eta_s", "target", "values", "line", "time_s"}
missing = [e.get("stage") for e in events if not keys <= e.keys()]
check("every event has its fields", not missing, f"{len(missing)} without some of {sorted(keys)}")

stages = {}
for e in events:
    stages.setdefault(e["stage"], []).append(e)
check("every stage reports", all(s in stages for s in EXPECTED), f"stages {list(stages)}; expected {EXPECTED}")
for name, ev in stages.items():
    f = [e["fraction"] for e in ev]
    in_range = all(x is not None and 0 <= x <= 1 for x in f)
    rising = all(b >= a for a, b in zip(f, f[1:]))
    done = f[-1] == 1.0 and 1.0 not in f[:-1]  # 1 at the end, and not before
    eta_ok = all(e["eta_s"] is None or (math.isfinite(e["eta_s"]) and e["eta_s"] >= 0) for e in ev)
    eta_done = ev[-1]["eta_s"] == 0
    check(f"stage {name}", in_range and rising and done and eta_ok and eta_done,
          f"{len(ev)} events, fractions {f[0]:.3g} .. {f[-1]:.3g}, in [0, 1] {in_range}, non-decreasing {rising}, "
          f"1 at the end only {done}, eta_s valid {eta_ok}, 0 at the end {eta_done}")
t = [e["time_s"] for e in events]
check("time_s never falls", all(b >= a for a, b in zip(t, t[1:])), f"{t[0]:.3g} .. {t[-1]:.3g} s")
ramp = stages.get("ramp", [])
check("ramp: one event per gradient", [e["step"] for e in ramp] == list(range(1, STEPS + 1))
      and all("i" in e["values"] for e in ramp), f"steps {[e['step'] for e in ramp]}")
# The ramp's fraction is exact: gradients done over gradient.steps.
check("ramp: fraction = gradients done / total", all(abs(e["fraction"] - e["step"] / STEPS) < 1e-12 for e in ramp),
      f"{[round(e['fraction'], 4) for e in ramp]}")
lbm = stages.get("lbm_reference", [])
check("lbm events carry the residual", all(isinstance(e["values"].get("residual"), float) for e in lbm) and lbm[0]["target"],
      f"target '{lbm[0]['target'] if lbm else ''}'")
print("FAILED" if failures else "all passed")
sys.exit(1 if failures else 0)
