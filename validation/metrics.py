"""Named metric and reference functions for validation cases (case.toml: metric.function or
reference.function). Each takes (result, run_dir, args): the parsed result.json, the folder the
run wrote, and the case's `args` table; it returns a float (a metric) or (value, source) (a
reference). Adding one = a function here plus its name in a case.toml.
"""
import csv
import math
from pathlib import Path


def _profile(run_dir):
    with open(Path(run_dir) / "profile.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return ([float(r["x"]) for r in rows], [float(r["u"]) for r in rows], [float(r["u_exact"]) for r in rows])


def wall_lambda(result):
    """The magic parameter that sets the halfway wall's slip: TRT uses its own Lambda; BGK has
    one rate, so Lambda = (tau - 1/2)^2 (literature.md section 4)."""
    lat = result["lattice"]
    if lat["collision"] == "bgk":
        return (lat["tau"] - 0.5) ** 2
    return lat["magic"]


def slip_profile_error(result, run_dir, args):
    """Relative L2 error of the channel profile against the exact parabola plus the uniform slip
    of halfway bounce-back, u_slip = G (16 Lambda - 3) / (24 nu) (lattice units; in SI
    G dx^2 (16 Lambda - 3) / (24 mu)). G/(2 mu) is read back from u_exact = G/(2 mu) x (w - x), so
    the check needs only profile.csv and the lattice table of result.json."""
    x, u, ue = _profile(run_dir)
    dx = x[1] - x[0]
    w = len(x) * dx
    g2mu = sum(ue[i] / (x[i] * (w - x[i])) for i in range(len(x))) / len(x)  # G / (2 mu)
    slip = g2mu * dx * dx * (16 * wall_lambda(result) - 3) / 12
    pred = [v + slip for v in ue]
    num = sum((a - b) ** 2 for a, b in zip(u, pred))
    den = sum(b * b for b in pred)
    return math.sqrt(num / den)


def slip_flow_rate_error(result, run_dir, args):
    """Flow-rate error predicted for halfway bounce-back on H nodes (node sum against G H^3/12 nu):
    (8 Lambda - 1)/H^2 (literature.md section 4), as a reference for result.flow_rate_error."""
    H = result["geometry"]["nodes"]
    lam = wall_lambda(result)
    return (8 * lam - 1) / H ** 2, f"halfway bounce-back slip formula (8 Lambda - 1)/H^2, Lambda = {lam:g}, H = {H}"
