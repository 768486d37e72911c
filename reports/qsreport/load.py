"""Readers for the solver's result files (docs/results.md). A missing or malformed file raises
MissingInput with a message for the report's notes; callers skip that figure, never crash."""
import csv
import json
import tomllib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]


class MissingInput(Exception):
    """An input a figure needs is absent or unusable; the message goes into the report."""


def read_json(path):
    path = Path(path)
    if not path.is_file():
        raise MissingInput(f"{path}: not found")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise MissingInput(f"{path}: not valid JSON ({e})") from e


def read_csv(path, required=()):
    """CSV with a header row -> dict of column name -> numpy array (float where every value
    parses, else str). Checks that the `required` columns are there. Leading '#' lines (a
    literature table's source line) are skipped."""
    path = Path(path)
    if not path.is_file():
        raise MissingInput(f"{path}: not found")
    with path.open(newline="") as f:
        rows = list(csv.reader(l for l in f if not l.startswith("#")))
    if not rows:
        raise MissingInput(f"{path}: empty")
    header = [h.strip() for h in rows[0]]
    body = [r for r in rows[1:] if r and any(c.strip() for c in r)]
    missing = [c for c in required if c not in header]
    if missing:
        raise MissingInput(f"{path}: missing column(s) {', '.join(missing)} (header: {','.join(header)})")
    if not body:
        raise MissingInput(f"{path}: no data rows")
    cols = {}
    for j, name in enumerate(header):
        raw = [r[j].strip() if j < len(r) else "" for r in body]
        try:
            cols[name] = np.array([float(v) for v in raw])
        except ValueError:
            cols[name] = np.array(raw, dtype=object)
    return cols


def find_runs(runs_dir):
    """Every result.json below runs_dir, as (run folder, parsed result), sorted by path."""
    runs_dir = Path(runs_dir)
    if not runs_dir.is_dir():
        return []
    out = []
    for p in sorted(runs_dir.rglob("result.json")):
        try:
            out.append((p.parent, read_json(p)))
        except MissingInput:
            continue
    return out


def resolve_scene(result, run_dir):
    """The scene file named in result.json: as written, else relative to the run folder, its
    parents, the repository root or the working directory (the solver records it as given)."""
    s = result.get("scene")
    if not s:
        raise MissingInput(f"{run_dir}/result.json: no 'scene' key")
    p = Path(s)
    if p.is_absolute():
        candidates = [p]
    else:
        run_dir = Path(run_dir).resolve()
        candidates = [Path.cwd() / p, REPO / p, run_dir / p] + [d / p for d in run_dir.parents]
    for c in candidates:
        if c.is_file():
            return c
    raise MissingInput(f"scene '{s}' of {run_dir}: not found")


def read_scene(path):
    path = Path(path)
    try:
        return tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise MissingInput(f"{path}: TOML error ({e})") from e


_DMIN = ("d_min", "dmin", "diameter_min", "min_diameter")
_DMAX = ("d_max", "dmax", "diameter_max", "max_diameter")
_A = ("a", "beta_a", "alpha", "shape_a")
_B = ("b", "beta_b", "beta", "shape_b")


def _first(d, keys):
    for k in keys:
        if k in d and isinstance(d[k], (int, float)):
            return k, float(d[k])
    return None, None


def size_distribution(scene):
    """The beta grading law of a scene: dict d_min, d_max (m), a, b and `key` (the TOML table it
    came from). The scene schema for it is not fixed yet, so look for the first table, depth
    first, that holds a minimum and a maximum diameter and the two beta exponents."""
    def walk(node, where):
        if not isinstance(node, dict):
            return None
        k1, dmin = _first(node, _DMIN)
        k2, dmax = _first(node, _DMAX)
        if dmin is not None and dmax is not None:
            _, a = _first(node, _A)
            _, b = _first(node, _B)
            sub = [v for v in node.values() if isinstance(v, dict)]
            for s in sub:  # exponents may sit in a nested [..beta] table
                if a is None or b is None:
                    _, a2 = _first(s, _A)
                    _, b2 = _first(s, _B)
                    a = a if a is not None else a2
                    b = b if b is not None else b2
            if a is not None and b is not None:
                return {"d_min": dmin, "d_max": dmax, "a": a, "b": b, "key": where or "(top level)"}
        for k, v in node.items():
            r = walk(v, f"{where}.{k}" if where else k)
            if r:
                return r
        return None

    r = walk(scene, "")
    if r is None:
        raise MissingInput("scene has no table with d_min, d_max and beta exponents a, b")
    if not (0 < r["d_min"] < r["d_max"]) or r["a"] <= 0 or r["b"] <= 0:
        raise MissingInput(f"scene [{r['key']}]: need 0 < d_min < d_max and a, b > 0, got {r}")
    return r


def literature_dir():
    """The literature tables the reports compare with (in the repository, source cited inside)."""
    return REPO / "reference_cases" / "literature"
