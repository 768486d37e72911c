#!/usr/bin/python3
"""Issue 17: a quick condition stopped by SIGTERM in its LBM reference solve and resumed with
--resume gives the same result.json figures as a run straight through, bit for bit (every number
but the wall times). The solve is made long enough to be caught mid-way (flow.tolerance = 1e-7, 10 nodes per d_min); it
resumes with the extrapolation's held states and the settled decay (checkpoint format 004).
usage: check_resume.py QUICKSAND OUT_DIR"""
import json
import pathlib
import signal
import sys

ROOT = pathlib.Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "validation"))
import qsrun  # noqa: E402

qs, out = sys.argv[1], pathlib.Path(sys.argv[2])
SCENE = ROOT / "scenes/quick/small-30.toml"
# 10 nodes per d_min: the extrapolated solve (issue 14) is over in ~1 s at the scene's 6
SETS = ["flow.tolerance=1e-7", "gradient.steps=6", "lattice.nodes_per_d_min=10"]
# what differs by design: timings, and the record of the resume itself (checked below)
TIMING = {"wall_time_s", "peak_memory_mib", "resumed", "lbm_steps_this_run", "resumed_at_step", "command"}


def run(d, *extra):
    d.mkdir(parents=True, exist_ok=True)
    p = qsrun.run(qs, SCENE, d, SETS, args=extra, timeout=600)
    return p.returncode, p.stderr


def figures(j, path=""):
    """Every leaf of result.json but the timings, as {path: value}."""
    if isinstance(j, dict):
        return {k2: v for k, x in j.items() if k not in TIMING for k2, v in figures(x, f"{path}.{k}").items()}
    if isinstance(j, list):
        return {k2: v for i, x in enumerate(j) for k2, v in figures(x, f"{path}[{i}]").items()}
    return {path: j}


straight = out / "straight"
rc, err = run(straight)
if rc != 0:
    sys.exit(f"FAIL straight run: exit {rc}: {err.strip()[-300:]}")

cut = out / "interrupted"
cut.mkdir(parents=True, exist_ok=True)
for f in cut.iterdir():
    f.unlink()
# its own process: its progress lines are read as they come, and it is sent SIGTERM
p = qsrun.start(qs, qsrun.run_args(SCENE, cut, SETS, quiet=False))
steps_at_cut, ticks = None, 0
for line in p.stderr:
    if "lbm step" in line:  # progress ticks inside the reference solve, a second apart: the second
        ticks += 1
        if ticks == 2:
            steps_at_cut = line.split()[2]
            p.send_signal(signal.SIGTERM)
            break
rest = p.stderr.read()
rc = p.wait(timeout=qsrun.scaled(60))
has_ck = (cut / "checkpoint.bin").exists()
print(f"{'PASS' if rc == 143 and has_ck else 'FAIL'} interrupted in the reference solve near step {steps_at_cut}: "
      f"exit {rc}, checkpoint {'written' if has_ck else 'MISSING'}")
if rc != 143 or not has_ck:
    sys.exit(1)

rc, err = run(cut, "--resume")
if rc != 0:
    sys.exit(f"FAIL resume: exit {rc}: {err.strip()[-300:]}")
ja, jb = (json.loads((d / "result.json").read_text()) for d in (straight, cut))
ref = jb["reference_flow"]
# a resume continues the solve: it sweeps only the steps the checkpoint had not done (a restart
# from rest would give the same figures, with no time saved)
resumed = jb.get("resumed") is True and ref["resumed_at_step"] > 0 and \
    ref["resumed_at_step"] + ref["lbm_steps_this_run"] == ref["lbm_steps"]
print(f"{'PASS' if resumed else 'FAIL'} the resumed solve continued from step {ref['resumed_at_step']}: "
      f"{ref['lbm_steps_this_run']} of its {ref['lbm_steps']} steps in this run")
a, b = figures(ja), figures(jb)
diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
left = (cut / "checkpoint.bin").exists()
print(f"{'PASS' if not diff else 'FAIL'} resumed vs straight through: {len(a)} figures, {len(diff)} differ"
      + ("".join(f"\n  {k}: {a.get(k)!r} vs {b.get(k)!r}" for k in diff[:10])))
print(f"{'PASS' if not left else 'FAIL'} the completed run removed its checkpoint")
sys.exit(1 if diff or left or not resumed else 0)
