"""Regenerate the external reference cases, cached by the hash of their inputs.

    /usr/bin/python3 reference_cases/regenerate.py [--case NAME] [--force] [--list]

Each case folder holds a case.json (name, order, tool, version_commands, inputs, command,
outputs). The input hash is sha256 over the case's input files (sorted relative paths, each path
and its bytes); a case re-runs only when that hash differs from the one in its provenance.json or
an output is missing (--force: always). After a run, provenance.json records the tool and version,
date, command, wall time, input hash and per-file hashes, and the output files with their sizes.
Exit status 1 if any regeneration fails (its dependents are then skipped).
"""
import argparse
import datetime
import glob
import hashlib
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent
MAX_OUTPUT_BYTES = 1_000_000


def load_cases():
    cases = []
    for p in sorted(ROOT.glob("*/*/case.json")):
        c = json.loads(p.read_text())
        c["dir"] = p.parent
        cases.append(c)
    return sorted(cases, key=lambda c: (c.get("order", 99), c["name"]))


def input_files(case):
    files = set()
    for pat in case["inputs"]:
        hits = [Path(h) for h in glob.glob(str(case["dir"] / pat), recursive=True)]
        hits = [h for h in hits if h.is_file()]
        if not hits:
            raise FileNotFoundError("%s: input %r matches no file" % (case["name"], pat))
        files.update(h.resolve() for h in hits)
    return sorted(files, key=lambda f: os.path.relpath(f, ROOT))


def sha256_file(f):
    return hashlib.sha256(f.read_bytes()).hexdigest()


def input_hash(case):
    h = hashlib.sha256()
    per = {}
    for f in input_files(case):
        rel = os.path.relpath(f, ROOT)
        per[rel] = sha256_file(f)
        h.update(rel.encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest(), per


def outputs(case):
    out = []
    for pat in case["outputs"]:
        hits = sorted(glob.glob(str(case["dir"] / pat)))
        if not hits:
            return None
        out += [Path(h) for h in hits]
    return out


def provenance(case):
    p = case["dir"] / "provenance.json"
    return json.loads(p.read_text()) if p.exists() else None


def status(case):
    try:
        digest, _ = input_hash(case)
    except FileNotFoundError as exc:
        return "inputs missing (%s)" % exc, "-" * 12
    prov = provenance(case)
    if prov is None:
        return "missing", digest
    if prov.get("input_hash") != digest:
        return "stale", digest
    if prov.get("complete") is False:   # written by hand for a run cut short: never a cache hit
        return "incomplete", digest
    if outputs(case) is None:
        return "outputs missing", digest
    return "cached", digest


def versions(case):
    vs = []
    for cmd in case.get("version_commands", []):
        try:
            r = subprocess.run(cmd, shell=True, capture_output=True, text=True, timeout=60)
            vs.append(" ".join((r.stdout + r.stderr).split())[-200:])
        except Exception as exc:  # the version is metadata; never fail a run for it
            vs.append("%s: %s" % (cmd, exc))
    return vs


def run(case, digest, per_file):
    t0 = time.time()
    print("[%s] running %s in %s" % (case["name"], case["command"], os.path.relpath(case["dir"], ROOT.parent)),
          flush=True)
    r = subprocess.run(case["command"], shell=True, cwd=case["dir"])
    wall = time.time() - t0
    if r.returncode != 0:
        print("[%s] FAILED (exit %d) after %.1f s" % (case["name"], r.returncode, wall), flush=True)
        return False
    outs = outputs(case)
    if outs is None:
        print("[%s] FAILED: an output pattern of %s matched nothing" % (case["name"], case["outputs"]))
        return False
    big = [o for o in outs if o.stat().st_size > MAX_OUTPUT_BYTES]
    if big:
        print("[%s] FAILED: outputs over %d bytes: %s" % (case["name"], MAX_OUTPUT_BYTES, big))
        return False
    prov = {
        "case": case["name"],
        "tool": case["tool"],
        "tool_version": versions(case),
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "machine": platform.node(),
        "command": case["command"],
        "working_directory": os.path.relpath(case["dir"], ROOT.parent),
        "wall_time_s": round(wall, 2),
        "input_hash": digest,
        "input_hash_rule": "sha256 over the sorted input files: relative path, NUL, bytes, NUL",
        "inputs": per_file,
        "outputs": {os.path.relpath(o, case["dir"]): {"bytes": o.stat().st_size, "sha256": sha256_file(o)}
                    for o in outs},
    }
    (case["dir"] / "provenance.json").write_text(json.dumps(prov, indent=1) + "\n")
    print("[%s] done in %.1f s" % (case["name"], wall), flush=True)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", action="append", help="case name or its last part (repeatable)")
    ap.add_argument("--force", action="store_true", help="re-run even when the input hash matches")
    ap.add_argument("--list", action="store_true", help="list the cases and their cache status")
    ap.add_argument("--keep-incomplete", action="store_true",
                    help="use the stored data of a case marked incomplete instead of re-running it "
                         "(make validate: the friction-0 YADE packings and the 48^3 SC runs take longer than "
                         "its 30-minute budget; regenerate them with `regenerate.py --case NAME`)")
    a = ap.parse_args()
    cases = load_cases()
    if a.case:
        sel = [c for c in cases if c["name"] in a.case or c["name"].split("/")[-1] in a.case]
        unknown = set(a.case) - {c["name"] for c in sel} - {c["name"].split("/")[-1] for c in sel}
        if unknown:
            sys.exit("unknown case(s): %s; known: %s" % (sorted(unknown), [c["name"] for c in cases]))
        cases = sel
    if a.list:
        for c in cases:
            st, digest = status(c)
            prov = provenance(c) or {}
            print("%-22s %-16s hash %s  last run %s (%s s)" % (
                c["name"], st, digest[:12], prov.get("date", "-"), prov.get("wall_time_s", "-")))
        return 0
    failed = []
    t_all = time.time()
    for c in cases:
        if any(f in "".join(c["inputs"]) for f in failed_dirs(failed)):
            print("[%s] skipped: an input case failed" % c["name"])
            failed.append(c)
            continue
        st, digest = status(c)
        if st.startswith("inputs missing"):
            print("[%s] FAILED: %s" % (c["name"], st))
            failed.append(c)
            continue
        if st == "incomplete" and a.keep_incomplete and not a.force:
            print("[%s] incomplete, using the stored data (--keep-incomplete); see its provenance.json note" % c["name"])
            continue
        if st == "cached" and not a.force:
            print("[%s] cached (input hash %s matches provenance.json), nothing to do" % (c["name"], digest[:12]))
            continue
        print("[%s] %s%s -> regenerating" % (c["name"], st, " (forced)" if a.force else ""))
        _, per = input_hash(c)
        if not run(c, digest, per):
            failed.append(c)
    print("total wall time %.1f s; %d failed" % (time.time() - t_all, len(failed)))
    return 1 if failed else 0


def failed_dirs(failed):
    return ["../" + c["name"].split("/")[-1] + "/" for c in failed]


if __name__ == "__main__":
    sys.exit(main())
