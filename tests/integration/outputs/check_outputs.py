"""Issue 18: what a run's folder records, and folders that cannot mix two runs.

- result.json carries the provenance: the absolute scene path, the command line, the commit (the
  binary's), the OpenMP thread count, the precision, and every warning printed (stderr's lines).
- scene.resolved.toml holds every key as used (defaults and --set overrides, new key names) and
  re-running it reproduces result.json's figures and the CSV files bit for bit (flow, packing,
  quick condition from a grains file: its path resolved from another folder).
- A second run into the folder is refused (exit 2, nothing touched) unless --overwrite, which
  deletes quicksand's files only (a user's file stays; a stale spheres.csv of an older packing run,
  the issue's mixed folder, goes) and never a file the scene reads.
- No temporary file is left; .quicksand-files and result.json's "files" list what was written.

    check_outputs.py QUICKSAND ROOT WORKDIR
"""
import json
import shutil
import sys
import tomllib
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "validation"))
import qsrun  # noqa: E402

binary, root, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
ENV = {"OMP_NUM_THREADS": "2"}
# What measures the run rather than its result, and what says where it came from.
PROVENANCE = {"scene", "command", "wall_time_s", "stages", "mlups", "mlups_sweep", "peak_memory_mib"}
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(args, cwd=work):
    return qsrun.call(binary, ["run", *args], cwd=cwd, env=ENV, timeout=600)


def figures(j):
    if isinstance(j, dict):
        return {k: figures(v) for k, v in j.items() if k not in PROVENANCE}
    if isinstance(j, list):
        return [figures(v) for v in j]
    return j


def reproduces(name, folder, again):
    p = run([str(folder / "scene.resolved.toml"), "--out", str(again), "--quiet"], cwd=root)
    check(p.returncode == 0, f"{name}: scene.resolved.toml runs as is ({p.stderr.strip()[:200]})")
    if p.returncode != 0:
        return
    a = json.loads((folder / "result.json").read_text())
    b = json.loads((again / "result.json").read_text())
    a.pop("warnings"), b.pop("warnings")  # the first run's old-name warnings are gone: the file uses the new names
    diff = sorted(k for k in (set(a) | set(b)) - PROVENANCE if figures(a.get(k)) != figures(b.get(k)))
    check(not diff, f"{name}: the re-run's result.json has the same figures (differ: {diff})")
    for f in sorted(folder.glob("*.csv")):
        check(f.read_bytes() == (again / f.name).read_bytes(), f"{name}: {f.name} the same bytes")


# ---- flow: provenance, an old key name (a warning), a --set override, defaults
scene = work / "sc.toml"
scene.write_text("""kind = "flow"
name = "sc"
[geometry]
type = "sphere_array"
solid_fraction = 0.125
diameter = 1.0e-3
nodes_per_diameter = 8
[drive]
pressure_drop = 1.0e-4
""")
out = work / "sc"
p = run(["sc.toml", "--out", "sc", "--set", "lattice.tau=0.8"])
check(p.returncode == 0, f"flow run ({p.stderr.strip()[:200]})")
j = json.loads((out / "result.json").read_text())
version = qsrun.call(binary, ["--version"]).stdout
check(j["scene"] == str(scene.resolve()), f"scene path absolute: {j['scene']}")
check(j["command"].endswith("run sc.toml --out sc --set lattice.tau=0.8"), f"command line: {j['command']}")
check(f"commit {j['commit']}\n" in version, f"commit {j['commit']} is the binary's")
check(j["threads"] == 2, f"threads {j['threads']} (OMP_NUM_THREADS=2)")
check(j["precision"] == "double", f"precision {j['precision']}")
printed = [l[len("warning: "):] for l in p.stderr.splitlines() if l.startswith("warning: ")]
check(printed and j["warnings"] == printed, f"warnings: every one printed is listed ({len(printed)})")
check(any("write 'lattice.nodes_per_d_min'" in w for w in j["warnings"]), "the old key name's warning names the new one")
resolved = tomllib.loads((out / "scene.resolved.toml").read_text())
check(resolved["lattice"]["tau"] == 0.8 and resolved["lattice"]["nodes_per_d_min"] == 8.0,
      "resolved: the override and the key under its new name")
check(resolved["fluid"]["density"] == 1000.0 and resolved["run"]["tolerance"] == 1e-8, "resolved: the defaults used")
check("nodes_per_diameter" not in resolved["geometry"], "resolved: no old name")
manifest = (out / ".quicksand-files").read_text().split()
check(manifest == j["files"] and "result.json" in manifest and "scene.resolved.toml" in manifest,
      f"manifest = result.json's files: {manifest}")
check(not list(out.glob(".*.tmp")), "no temporary file left")
reproduces("flow", out, work / "sc-again")

# ---- the folder: refused, then overwritten, keeping what is not quicksand's
before = (out / "result.json").read_bytes()
p = run(["sc.toml", "--out", "sc"])
check(p.returncode == 2 and p.stderr.strip().splitlines()[-1].startswith("error: --out sc: holds another run's files")
      and "--overwrite" in p.stderr, f"a second run into the folder is refused: {p.stderr.strip().splitlines()[-1]}")
check((out / "result.json").read_bytes() == before, "the refused run touched nothing")
(out / "notes.txt").write_text("mine\n")
(out / "spheres.csv").write_text("x,y,z,d\n0,0,0,1\n")  # as an older packing run left it (no manifest entry)
p = run(["sc.toml", "--out", "sc", "--overwrite", "--quiet"])
check(p.returncode == 0, f"--overwrite runs ({p.stderr.strip()[:200]})")
check((out / "notes.txt").read_text() == "mine\n", "--overwrite keeps a file that is not quicksand's")
check(not (out / "spheres.csv").exists(), "--overwrite deletes an earlier run's spheres.csv (no mixed folder)")

# ---- a run that stopped before any result (bad input found after the folder was claimed: two
# grains of a quick condition's grains file overlapping) leaves its scene.resolved.toml alone,
# which the next run replaces
bad = work / "bad"
p = run([str(root / "validation/bad_input/overlap.toml"), "--out", str(bad)])
check(p.returncode == 2 and "overlap" in p.stderr and not (bad / "result.json").exists()
      and (bad / "scene.resolved.toml").exists(), f"bad input found late: exit 2, scene.resolved.toml alone ({p.stderr.strip()[:120]})")
p = run([str(root / "validation/bad_input/packing.toml"), "--out", str(bad), "--quiet"])
check(p.returncode == 0, f"the next run needs no --overwrite for a folder without results ({p.stderr.strip()[:160]})")

# ---- packing (CSV files, grains.vtp) and a quick condition from a grains file
pk = work / "pk"
p = run([str(root / "scenes/packing/small-60.toml"), "--out", str(pk), "--quiet", "--set", "grains.count=20"])
check(p.returncode == 0, f"packing run ({p.stderr.strip()[:200]})")
reproduces("packing", pk, work / "pk-again")
qc = work / "qc"
sets = ["--set", "gradient.steps=6", "--set", "lattice.nodes_per_d_min=6", "--set", "slices.count=3"]
p = run([str(root / "scenes/quick/fcc-30.toml"), "--out", str(qc), "--quiet", *sets])
check(p.returncode == 0, f"quick condition run ({p.stderr.strip()[:200]})")
check(tomllib.loads((qc / "scene.resolved.toml").read_text())["grains"]["file"] == str(root / "scenes/quick/fcc-30.csv"),
      "resolved: the grains file as an absolute path")
reproduces("quick condition", qc, work / "qc-again")

# ---- --overwrite never deletes the scene's own input
shutil.copy(pk / "spheres.csv", work / "input.csv")
p = run([str(root / "scenes/quick/fcc-30.toml"), "--out", str(pk), "--overwrite", "--quiet",
         "--set", f"grains.file=\"{pk / 'spheres.csv'}\""])
check(p.returncode == 2 and "is this scene's input" in p.stderr and (pk / "spheres.csv").exists(),
      f"--overwrite refuses to delete the scene's input: {p.stderr.strip()}")

# ... nor the scene file itself (a run of a folder's scene.resolved.toml into that folder)
p = run([str(out / "scene.resolved.toml"), "--out", str(out), "--overwrite", "--quiet"])
check(p.returncode == 2 and "scene.resolved.toml is this scene's input" in p.stderr
      and (out / "scene.resolved.toml").exists(), f"--overwrite refuses to delete the scene file: {p.stderr.strip()}")

print(f"\n{len(failures)} failed" if failures else "\nall passed")
sys.exit(1 if failures else 0)
