"""Geometry and stress measures of a deposited packing (pure numpy, no YADE).

Used inside the YADE deposition script and standalone on any spheres/contacts CSV pair:

    /usr/bin/python3 packing_analysis.py spheres.csv contacts.csv --lx 2.4e-3 --ly 2.4e-3 \
        --rho 2600 --g 9.81

Conventions (the same as docs/results.md, kind = "packing"):
- spheres: x, y, z, d in metres, z above the floor (floor plane z = 0), x, y periodic.
- contacts: a, b, fx, fy, fz, lx, ly, lz. F is the force exerted ON grain b BY a; l is the
  branch vector FROM a TO b (a = -1 is the floor: l runs from the floor contact point, z = 0,
  to the centre of b). With this convention F.l > 0 in compression, so Eq. 1 of the paper,
  sigma_rs = (1/V) sum_c F_r l_s, is compression positive.
"""
import json
import math
import sys

import numpy as np


def slab_volume(zc, r, z0, z1):
    """Exact volume of spheres (centres zc, radii r) between the planes z0 < z1."""
    zc = np.asarray(zc, float)
    r = np.asarray(r, float)
    t0 = np.clip(z0 - zc, -r, r)
    t1 = np.clip(z1 - zc, -r, r)
    prim = lambda t: r * r * t - t ** 3 / 3.0
    return math.pi * (prim(t1) - prim(t0))


def porosity_band(spheres, area, z0, z1):
    solid = slab_volume(spheres[:, 2], spheres[:, 3] / 2, z0, z1).sum()
    return 1.0 - solid / (area * (z1 - z0))


def coordination(contacts, n_grains):
    a = contacts[:, 0].astype(int)
    gg = int(np.count_nonzero(a >= 0))
    fl = int(np.count_nonzero(a < 0))
    per = np.zeros(n_grains, int)
    for c in contacts[:, :2].astype(int):
        for k in c:
            if k >= 0:
                per[k] += 1
    rattlers = int(np.count_nonzero(per == 0))
    return {
        "grain_grain_contacts": gg,
        "floor_contacts": fl,
        "coordination_grain_grain": 2.0 * gg / n_grains,
        "coordination_with_floor": (2.0 * gg + fl) / n_grains,
        "rattlers_no_contact": rattlers,
        "coordination_grain_grain_no_rattlers": 2.0 * gg / max(n_grains - rattlers, 1),
        "grains_with_fewer_than_4_contacts": int(np.count_nonzero(per < 4)),
    }


def weight_above_profile(spheres, rho, g):
    """Sorted centre heights and W(z) = weight of grains whose centre is above z (N)."""
    w = rho * g * math.pi / 6.0 * spheres[:, 3] ** 3
    order = np.argsort(spheres[:, 2])
    zs = spheres[order, 2]
    wsorted = w[order]
    above = np.concatenate([np.cumsum(wsorted[::-1])[::-1], [0.0]])  # above[k] = W for z in (zs[k-1], zs[k])
    return zs, above


def weight_above_at(zs, above, z):
    k = np.searchsorted(zs, z, side="right")  # centres <= z are below
    return above[k]


def weight_above_mean(zs, above, z0, z1):
    """(1/(z1-z0)) * integral of W(z) dz over the slice: what Eq. 1 must equal at rest."""
    pts = np.concatenate([[z0], zs[(zs > z0) & (zs < z1)], [z1]])
    tot = 0.0
    for lo, hi in zip(pts[:-1], pts[1:]):
        tot += weight_above_at(zs, above, 0.5 * (lo + hi)) * (hi - lo)
    return tot / (z1 - z0)


def stress_profile(spheres, contacts, area, rho, g, n_slices=5):
    """Eq. 1 in n equal slices between the floor and the top of the highest grain.

    Each branch contributes F_z l_z times the fraction of its length inside the slice
    (= fraction of its z-extent), so a branch crossing slice boundaries is split between them.
    Floor contacts are included (branch from z = 0 to the grain centre).
    """
    z_top = float(np.max(spheres[:, 2] + spheres[:, 3] / 2))
    edges = np.linspace(0.0, z_top, n_slices + 1)
    a = contacts[:, 0].astype(int)
    b = contacts[:, 1].astype(int)
    fz = contacts[:, 4]
    lz = contacts[:, 7]
    zb = spheres[b, 2]
    za = np.where(a >= 0, spheres[np.maximum(a, 0), 2], 0.0)
    lo = np.minimum(za, zb)
    hi = np.maximum(za, zb)
    sgn = np.sign(lz)
    zs, above = weight_above_profile(spheres, rho, g)
    wvol = rho * g
    out = []
    for z0, z1 in zip(edges[:-1], edges[1:]):
        ov = np.clip(np.minimum(hi, z1) - np.maximum(lo, z0), 0.0, None)
        s = float(np.sum(fz * sgn * ov)) / (area * (z1 - z0))
        # weight of the grain material above the planes (partial spheres), for reference
        vol_above_mid = slab_volume(spheres[:, 2], spheres[:, 3] / 2, 0.5 * (z0 + z1), z_top + 1.0).sum()
        out.append({
            "z_min": float(z0), "z_max": float(z1),
            "sigma_zz": s,
            # slice mean of the weight of grains whose centres lie above z, per unit area:
            # equal to Eq. 1's sigma_zz in static equilibrium (force balance across each plane)
            "weight_above": weight_above_mean(zs, above, z0, z1) / area,
            "weight_above_centres_at_mid": float(weight_above_at(zs, above, 0.5 * (z0 + z1))) / area,
            "weight_above_material_at_mid": wvol * vol_above_mid / area,
        })
        out[-1]["sigma_over_weight_above"] = s / out[-1]["weight_above"] if out[-1]["weight_above"] > 0 else None
    return out


def stress_tensor(contacts, volume):
    f = contacts[:, 2:5]
    l = contacts[:, 5:8]
    return (f.T @ l / volume).tolist()


def floor_force_ratio(spheres, contacts, rho, g):
    weight = float(np.sum(rho * g * math.pi / 6.0 * spheres[:, 3] ** 3))
    floor = contacts[:, 0] < 0
    return float(np.sum(contacts[floor, 4])) / weight, weight


def analyse(spheres, contacts, lx, ly, rho, g, n_slices=5):
    area = lx * ly
    d_max = float(spheres[:, 3].max())
    z_top = float(np.max(spheres[:, 2] + spheres[:, 3] / 2))
    z0, z1 = d_max, z_top - d_max
    ratio, weight = floor_force_ratio(spheres, contacts, rho, g)
    res = {
        "n_grains": int(len(spheres)),
        "height": z_top,
        "porosity": float(porosity_band(spheres, area, z0, z1)),
        "porosity_band": {"z_min": z0, "z_max": z1,
                          "rule": "exact sphere-slab volumes between one d_max above the floor and one "
                                  "d_max below the top of the highest grain (the free surface)"},
        "porosity_whole_sample": float(porosity_band(spheres, area, 0.0, z_top)),
        "stress_profile": stress_profile(spheres, contacts, area, rho, g, n_slices),
        "stress_tensor": stress_tensor(contacts, area * z_top),
        "total_weight": weight,
        "floor_force_over_weight": ratio,
    }
    res.update(coordination(contacts, len(spheres)))
    return res


def load_csv(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


if __name__ == "__main__":
    import argparse
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("spheres")
    p.add_argument("contacts")
    p.add_argument("--lx", type=float, default=2.4e-3)
    p.add_argument("--ly", type=float, default=2.4e-3)
    p.add_argument("--rho", type=float, default=2600.0)
    p.add_argument("--g", type=float, default=9.81)
    a = p.parse_args()
    json.dump(analyse(load_csv(a.spheres), load_csv(a.contacts), a.lx, a.ly, a.rho, a.g), sys.stdout, indent=1)
    print()
