"""Read the converged OpenFOAM channel and write profile.csv / summary.json (SI units).

profile.csv: x,u,u_exact across the channel (cell centres, x from the wall at 0 to h = 1 mm),
water nu = 1e-6 m^2/s, body force G = 8e-3 m/s^2, so an LBM channel of width 1 mm with the same
G and nu compares point by point; u/u_max and x/h are the same numbers divided by u_max_exact, h.
"""
import json
import re
import sys
from pathlib import Path

import numpy as np

H, NU, G = 1.0e-3, 1.0e-6, 8.0e-3


def read_internal(path, vector):
    txt = Path(path).read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s+(\d+)\s*\(", txt)
    n = int(m.group(1))
    body = txt[m.end():]
    if vector:
        vals = re.findall(r"\(([^()]+)\)", body)[:n]
        return np.array([[float(v) for v in s.split()] for s in vals])
    return np.array([float(v) for v in body.split(")")[0].split()[:n]])


def main(work, here, wall):
    work, here = Path(work), Path(here)
    last = max((d for d in work.iterdir() if d.name.replace(".", "").isdigit() and d.name != "0"),
               key=lambda d: float(d.name))
    C = read_internal(last / "C", True)
    U = read_internal(last / "U", True)
    x = C[:, 0]
    xs = np.unique(np.round(x, 12))
    u = np.array([U[np.isclose(x, xi, rtol=0, atol=1e-12), 1].mean() for xi in xs])
    spread = max(float(np.ptp(U[np.isclose(x, xi, rtol=0, atol=1e-12), 1])) for xi in xs)
    ue = G / (2 * NU) * xs * (H - xs)
    umax = G * H * H / (8 * NU)
    dx = H / len(xs)
    q = float(np.sum(u) * dx)
    qe = G * H ** 3 / (12 * NU)
    with open(here / "profile.csv", "w") as fh:
        fh.write("x,u,u_exact\n")
        for a, b, c in zip(xs, u, ue):
            fh.write("%.9e,%.9e,%.9e\n" % (a, b, c))
    log = (work / "log.simpleFoam").read_text()
    iters = len(re.findall(r"^Time = ", log, re.M))
    summary = {
        "case": "plane Poiseuille, body-force driven, periodic along the flow",
        "tool": "OpenFOAM v1912 simpleFoam (SIMPLEC), laminar",
        "width_h": H, "nu": NU, "body_force_per_mass": G, "rho": 1000.0,
        "u_max_exact": umax, "u_max": float(u.max()),
        "max_error_over_u_max": float(np.max(np.abs(u - ue)) / umax),
        "flow_rate": q, "flow_rate_exact": qe, "flow_rate_error": q / qe - 1.0,
        "profile_l2_error": float(np.sqrt(np.mean((u - ue) ** 2)) / np.sqrt(np.mean(ue ** 2))),
        "streamwise_variation": spread / umax,
        "cells": int(len(x)), "cells_across": int(len(xs)), "cells_along": int(len(x) // len(xs)),
        "iterations": iters, "reynolds": umax * H / NU,
        "wall_time_s": float(wall),
        "note": "flow_rate is the midpoint sum over cell centres per unit depth (m^2/s); the error "
                "~ (dx/h)^2 comes from the wall-gradient treatment of the finite-volume scheme.",
    }
    (here / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    print(json.dumps({k: summary[k] for k in ("max_error_over_u_max", "flow_rate_error", "cells",
                                               "iterations", "wall_time_s")}))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "nan")
