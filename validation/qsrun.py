"""Runs quicksand for the Python harness (validation/, tests/): the command line, the timeout
scaled by QS_TIMEOUT_SCALE, stdout and stderr, the wall time, result.json, and an error that
names the exit status and the last stderr line. Also the harness's shared constants.

    import qsrun
    r = qsrun.run(binary, scene, out_dir, sets={"lattice.tau": 0.8}, timeout=600)
    if not r.ok:
        sys.exit(r.error("flow run"))      # "flow run: exit status 2: error: ..."
    j = r.result()                         # out_dir/result.json
    cards = qsrun.call(binary, ["schemes", "--json"], timeout=60, check=True).stdout

Scripts in this folder import it as is (a script's folder is on sys.path); those elsewhere after
one line:
    sys.path.insert(0, str(Path(__file__).resolve().parents[N] / "validation"))
"""
import csv
import json
import os
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# Timeouts are written for a Release build; slower builds (sanitizers: make test-sanitize) set the
# factor. Read here only.
TIME_SCALE = float(os.environ.get("QS_TIMEOUT_SCALE", "1"))

# ---- constants the harness shares

# Zick & Homsy 1982, Table 2 (K = 4.292 at c = 0.125): the literature table is the one definition.
ZICK_HOMSY_CSV = ROOT / "reference_cases" / "literature" / "zick-homsy-1982-simple-cubic.csv"
# A slice whose stress at rest is below this share of the bottom slice's is nearly empty (the loose
# top): kUsedSliceStress in src/coupling/quick_condition.cpp, which writes result.json's
# slice_fits[].used (read that where it serves).
USED_SLICE_STRESS = 0.1


def zick_homsy():
    """{solid fraction: K} from ZICK_HOMSY_CSV ('#' lines: its source)."""
    with open(ZICK_HOMSY_CSV, newline="") as f:
        return {float(r["solid_fraction"]): float(r["K"]) for r in csv.DictReader(l for l in f if not l.startswith("#"))}


# ---- running quicksand

class Failed(RuntimeError):
    """A run that was asked to succeed (check=True) and did not."""


@dataclass
class Result:
    cmd: list
    returncode: object  # the exit status, or "timeout" when killed at the limit
    stdout: str
    stderr: str
    wall_s: float
    out: Path = None  # the --out folder of a `run`

    @property
    def ok(self):
        return self.returncode == 0

    def last_line(self):
        err = self.stderr.strip()
        return err.splitlines()[-1] if err else ""

    def error(self, what=None):
        return f"{what or ' '.join(self.cmd[:2])}: exit status {self.returncode}: {self.last_line()}"

    def check(self, what=None):
        if not self.ok:
            raise Failed(self.error(what))
        return self

    def result(self):
        """The run's result.json, parsed."""
        return json.loads((Path(self.out) / "result.json").read_text())


def scaled(seconds):
    """A Release-build time limit for this build (None: no limit)."""
    return None if seconds is None else seconds * TIME_SCALE


def set_args(sets):
    """--set arguments from a dict {key: value} (value as str() writes it) or from 'KEY=VALUE' strings."""
    items = [f"{k}={v}" for k, v in sets.items()] if isinstance(sets, dict) else list(sets)
    return [a for kv in items for a in ("--set", kv)]


def run_args(scene, out, sets=(), args=(), quiet=True, overwrite=True):
    """The arguments of `quicksand run SCENE --out OUT [--quiet] [--overwrite] ARGS --set K=V ...`."""
    return (["run", str(scene), "--out", str(out)] + ["--quiet"] * quiet + ["--overwrite"] * overwrite
            + [str(a) for a in args] + set_args(sets))


def _environ(env):
    return dict(os.environ, **env) if env else None  # variables set over the caller's


def _text(b):
    # subprocess.TimeoutExpired carries bytes even in text mode
    return (b or b"").decode(errors="replace") if isinstance(b, bytes) else (b or "")


def call(binary, args, timeout=None, env=None, cwd=None, check=False, what=None, out=None):
    """Runs `binary args...` and captures its output. timeout: Release-build seconds (scaled);
    env: variables set over os.environ; check: raise Failed unless it exits 0."""
    cmd = [str(binary)] + [str(a) for a in args]
    limit = scaled(timeout)
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=limit, env=_environ(env), cwd=cwd)
        rc, stdout, stderr = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, stdout, stderr = "timeout", _text(e.stdout), _text(e.stderr) + f"\n(harness: killed after {limit} s)"
    r = Result(cmd, rc, stdout, stderr, time.monotonic() - t0, Path(out) if out is not None else None)
    return r.check(what) if check else r


def run(binary, scene, out, sets=(), args=(), quiet=True, overwrite=True, **kw):
    """`quicksand run` (run_args) through call(); the Result knows its --out folder."""
    return call(binary, run_args(scene, out, sets, args, quiet, overwrite), out=out, **kw)


def start(binary, args, env=None):
    """The process of `binary args...` with its stderr piped (text), for a caller that reads the
    progress lines and signals it (tests/integration/interrupt)."""
    return subprocess.Popen([str(binary)] + [str(a) for a in args], stderr=subprocess.PIPE, text=True,
                            env=_environ(env))


def harness(args, timeout=None):
    """validation/run.py ARGS with this interpreter, as call() runs quicksand."""
    return call(sys.executable, [ROOT / "validation" / "run.py", *args], timeout=timeout)


def git(args, repo=ROOT):
    """`git -C repo args...`'s stdout, or None where git is missing or fails (a copied tree)."""
    try:
        p = subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True, encoding="utf-8",
                           timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    return p.stdout if p.returncode == 0 else None
