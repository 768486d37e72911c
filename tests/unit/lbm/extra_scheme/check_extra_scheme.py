#!/usr/bin/python3
"""A scheme defined in one new file (test_bounce_back.hpp, via QS_EXTRA_SCHEMES) is picked up by
the registry, the command line and the validation matrix.

usage: check_extra_scheme.py QUICKSAND_WITH_EXTRA QUICKSAND
"""
import csv
import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(HERE))))
sys.path.insert(0, os.path.join(ROOT, "validation"))
import qsrun  # noqa: E402
import run as validation  # noqa: E402  (its parse_cards is what the matrix enumerates from)

NAME = "test_bounce_back"
failures = []


def check(ok, text):
    print(f"{'PASS' if ok else 'FAIL'}  {text}", flush=True)
    if not ok:
        failures.append(text)


def schemes(binary):
    p = qsrun.call(binary, ["schemes", "--json"], timeout=60)
    return p.returncode, validation.parse_cards(p.stdout) if p.ok else {}


def run(binary, scene, sets, out):
    p = qsrun.run(binary, os.path.join(ROOT, scene), out, sets, timeout=120)
    return p.returncode, p.stderr, p.result() if p.ok else None


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    extra, plain = sys.argv[1], sys.argv[2]
    tmp = tempfile.mkdtemp(prefix="qs-extra-scheme-")

    # 1. The registry: listed by the binary built with the hook, and only by it.
    rc, reg = schemes(extra)
    check(rc == 0 and NAME in reg.get("solid_boundary", {}), f"`schemes` of the hooked build lists solid_boundary {NAME}")
    check(all(n in reg.get("solid_boundary", {}) for n in ("halfway_bounce_back", "bouzidi")),
          "the hooked build keeps the shipped solid boundaries")
    rc, reg_plain = schemes(plain)
    check(rc == 0 and NAME not in reg_plain.get("solid_boundary", {}), f"the shipped quicksand does not list {NAME}")

    # 2. The command line, by name: the scene check accepts it (an unknown name is exit 2), the
    # factory builds it (unknown: exit 1), and it reproduces halfway bounce-back, which it copies,
    # to round-off: 1e-12 relative covers reordered sums, not a different scheme (the 8-node sc
    # drag of bouzidi differs from halfway's by ~10 %).
    sets = {"lattice.nodes_per_d_min": 8, "lattice.tau": 5.0, "run.tolerance": 1e-7}
    rc1, err1, r1 = run(extra, "scenes/flow/sc-0125.toml", dict(sets, **{"lattice.solid_boundary": NAME}),
                        os.path.join(tmp, "sc-test"))
    rc0, err0, r0 = run(extra, "scenes/flow/sc-0125.toml", dict(sets, **{"lattice.solid_boundary": "halfway_bounce_back"}),
                        os.path.join(tmp, "sc-halfway"))
    ok = rc1 == 0 and rc0 == 0 and r1["lattice"]["solid_boundary"] == NAME
    check(ok, f"`run --set lattice.solid_boundary={NAME}` finishes and records the scheme (exit {rc1}: {err1.strip()[-200:]})")
    if ok:
        e = abs(r1["drag_K"] - r0["drag_K"]) / abs(r0["drag_K"])
        check(e <= 1e-12, f"drag K {r1['drag_K']:.12g} vs halfway_bounce_back {r0['drag_K']:.12g}: {e:.2e} (bound 1e-12)")
    rc, err, _ = run(plain, "scenes/flow/sc-0125.toml", dict(sets, **{"lattice.solid_boundary": NAME}),
                     os.path.join(tmp, "sc-plain"))
    check(rc == 2 and "lattice.solid_boundary" in err, f"the shipped quicksand refuses it naming the key (exit {rc})")

    # 3. The validation matrix: --schemes all sweeps every registered solid boundary through the
    # sweep cases; the BGK channel order case is the cheapest (1-D, H = 8..32).
    out = os.path.join(tmp, "validation")
    p = qsrun.harness(["--mode", "quick", "--bin", extra, "--schemes", "all", "--case", "^poiseuille_bgk_order$",
                       "--out", out], timeout=240)
    rows = []
    conv = os.path.join(out, "convergence.csv")
    if os.path.exists(conv):
        with open(conv) as f:
            rows = list(csv.reader(f))[1:]
    mine = {r[2]: float(r[3]) for r in rows if r[1] == NAME}
    half = {r[2]: float(r[3]) for r in rows if r[1] == "halfway_bounce_back"}
    check(p.returncode == 0 and len(mine) == 3,
          f"validation/run.py --schemes all ran {NAME} at {sorted(mine)} (exit {p.returncode})")
    if mine and half:
        e = max(abs(mine[k] - half[k]) / abs(half[k]) for k in mine if k in half)
        check(e <= 1e-12, f"its channel errors equal halfway_bounce_back's to {e:.2e} (bound 1e-12)")
    # 4. A scheme added as a user would (tests/schemes/yli.hpp, one file) through the scheme
    # matrix by name: its rows and its verdict in summary.json, run at its card's tau. The pipe
    # alone here (the cheapest matrix case); make try-scheme runs the whole matrix.
    out = os.path.join(tmp, "validation-yli")
    p = qsrun.harness(["--mode", "quick", "--bin", extra, "--schemes", "yli", "--case", "^scheme_pipe$", "--out", out],
                      timeout=240)
    summ = {}
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summ = json.load(f)
    v = summ.get("schemes", {}).get("yli", {})
    rows = [r for r in summ.get("cases", []) if r.get("scheme") == "yli"]
    check(p.returncode == 0 and v.get("verdict") == "pass" and v.get("claimed_order") == 2 and len(rows) == 2,
          f"--schemes yli: verdict {v.get('verdict')} (claims {v.get('claimed_order')}), {len(rows)} rows, "
          f"observed order {v.get('orders', {}).get('scheme_pipe')} (exit {p.returncode})")
    check("yli" in p.stdout and "verdict" in p.stdout, "the console prints the scheme verdicts")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
