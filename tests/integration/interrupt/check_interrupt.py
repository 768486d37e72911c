#!/usr/bin/python3
"""Issue 17: SIGINT or SIGTERM during a run leaves a result.json marked incomplete, with what was
done, and the exit status 128 + signal (130, 143). The quick condition is interrupted in its LBM
reference solve (after the line that starts it), the packing in its deposition.
usage: check_interrupt.py QUICKSAND OUT_DIR"""
import json
import pathlib
import signal
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "validation"))
import qsrun  # noqa: E402

qs, out = sys.argv[1], pathlib.Path(sys.argv[2])
failures = 0


def interrupt(name, scene, sig, marker, sets=()):
    """Starts the run, sends sig once stderr shows marker, returns (exit status, result.json)."""
    global failures
    d = out / name
    d.mkdir(parents=True, exist_ok=True)
    (d / "result.json").unlink(missing_ok=True)
    # its own process: its progress lines are read as they come, and it is sent sig
    p = qsrun.start(qs, qsrun.run_args(scene, d, sets, quiet=False))
    seen, t0 = [], time.monotonic()
    for line in p.stderr:
        seen.append(line)
        if marker in line:
            time.sleep(0.3)  # inside the stage, not at its first line
            p.send_signal(sig)
            break
    rest = p.stderr.read()
    rc = p.wait(timeout=qsrun.scaled(60))
    want = 128 + sig
    ok = rc == want and (d / "result.json").exists()
    j = json.loads((d / "result.json").read_text()) if (d / "result.json").exists() else {}
    ok = ok and j.get("complete") is False and j.get("interrupted_by") == signal.Signals(sig).name
    ok = ok and any(marker in l for l in j.get("progress", [])) and "critical_gradient" not in j
    print(("PASS " if ok else "FAIL ") + f"{name}: exit {rc} (want {want}) after {time.monotonic() - t0:.1f} s, "
          f"complete={j.get('complete')}, interrupted_by={j.get('interrupted_by')}, "
          f"{len(j.get('progress', []))} progress lines; stderr tail {rest.strip()[-120:]!r}")
    failures += 0 if ok else 1


interrupt("quick_sigterm_in_lbm", ROOT / "scenes/quick/small-30.toml", signal.SIGTERM, "lbm at the reference gradient",
          ["flow.tolerance=1e-9"])
interrupt("packing_sigint_in_deposition", ROOT / "scenes/packing/paper-200.toml", signal.SIGINT, "deposition: friction")
sys.exit(1 if failures else 0)
