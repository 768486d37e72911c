#!/usr/bin/python3
"""The mutation suite: each planted defect of tests/mutants/mutants.toml through the quick
validation harness, which must catch it (exit 1), while the same command without the defect
passes (the control). Writes OUT/mutation_table.md and OUT/mutation_table.json: which case
catches which defect.

usage: run_mutants.py --bin-dir BUILD/bin --extra QUICKSAND_EXTRA_SCHEME [--table] [--out DIR]
  --table: run each mutant against its table_cases (make validate) instead of its cases (make test)
"""
import argparse
import json
import re
import sys
import tomllib
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "validation"))
import qsrun  # noqa: E402


def harness(binary, args, cases, out):
    p = qsrun.harness(["--mode", "quick", "--bin", binary, "--case", cases, "--out", out, *args], timeout=1800)
    wall = p.wall_s
    failed = []
    s = out / "summary.json"
    if s.exists():
        for r in json.loads(s.read_text())["cases"]:
            if not r["pass"]:
                failed.append({"case": r["case"], "value": r["value"], "reference": r["reference"],
                               "error": r["error"], "tolerance": r["tolerance"]})
    return p.returncode, failed, wall, p.stdout[-3000:] + p.stderr[-3000:]


def fmt(v):
    return "-" if v is None else (f"{v:.3g}" if isinstance(v, float) else str(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin-dir", required=True, help="the build's bin/ (quicksand and quicksand_mut_*)")
    ap.add_argument("--extra", required=True, help="quicksand_extra_scheme (the scheme mutants)")
    ap.add_argument("--table", action="store_true")
    ap.add_argument("--only", help="mutants whose name matches this regex")
    ap.add_argument("--shipped-control-elsewhere", action="store_true",
                    help="skip the controls that run the shipped quicksand (make test: validate-quick runs those "
                         "cases on it anyway)")
    ap.add_argument("--out", default=str(ROOT / "validation" / "out" / "mutants"))
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    mutants = tomllib.loads((HERE / "mutants.toml").read_text())["mutant"]
    if a.only:
        mutants = [m for m in mutants if re.search(a.only, m["name"])]
    bindir = Path(a.bin_dir)
    rows, problems = [], []
    for m in mutants:
        cases = m["table_cases"] if a.table else m["cases"]
        if m["kind"] == "scheme":
            binary, args, control = Path(a.extra), m["harness"], (Path(a.extra), m["control"])
        else:
            binary, args, control = bindir / f"quicksand_mut_{m['name']}", [], (bindir / "quicksand", [])
        print(f"[{m['name']}] {m['what']}", flush=True)
        rc, failed, wall, tail = harness(binary, args, cases, out / m["name"])
        if a.shipped_control_elsewhere and m["kind"] == "source":
            crc, cfailed, cwall, ctail = 0, [], 0.0, "(control: validate-quick's run of these cases)"
        else:
            crc, cfailed, cwall, ctail = harness(control[0], control[1], cases, out / (m["name"] + "-control"))
        caught = rc == 1 and failed
        clean = crc == 0 and not cfailed
        print(f"  mutant: exit {rc}, {len(failed)} failing rows ({wall:.0f} s); control: exit {crc} ({cwall:.0f} s)",
              flush=True)
        for f in failed[:6]:
            print(f"    caught by {f['case']}: {fmt(f['value'])} vs {fmt(f['reference'])}, error {fmt(f['error'])} "
                  f"(tolerance {fmt(f['tolerance'])})", flush=True)
        if not caught:
            problems.append(f"{m['name']}: NOT caught (exit {rc})\n{tail}")
        if not clean:
            problems.append(f"{m['name']}: the control failed (exit {crc}): {[f['case'] for f in cfailed]}\n{ctail}")
        rows.append({"mutant": m["name"], "what": m["what"], "cases_run": cases, "caught": bool(caught),
                     "control_passes": bool(clean), "caught_by": [f["case"] for f in failed], "failures": failed,
                     "wall_time_s": round(wall, 1)})
    (out / "mutation_table.json").write_text(json.dumps(rows, indent=1) + "\n")
    lines = ["| mutant | planted defect | caught | caught by (failing rows) | control |", "|---|---|---|---|---|"]
    for r in rows:
        by = ", ".join(f"{f['case']} ({fmt(f['error'])} vs {fmt(f['tolerance'])})" for f in r["failures"][:4])
        more = f" and {len(r['failures']) - 4} more" if len(r["failures"]) > 4 else ""
        lines.append(f"| {r['mutant']} | {r['what']} | {'yes' if r['caught'] else 'NO'} | {by}{more} | "
                     f"{'passes' if r['control_passes'] else 'FAILS'} |")
    (out / "mutation_table.md").write_text("\n".join(lines) + "\n")
    print("\n" + "\n".join(lines))
    for p in problems:
        print("\nPROBLEM: " + p, file=sys.stderr)
    print(f"\n{sum(r['caught'] for r in rows)}/{len(rows)} planted defects caught; controls "
          f"{sum(r['control_passes'] for r in rows)}/{len(rows)} pass; wrote {out / 'mutation_table.md'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
