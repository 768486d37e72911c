# YADE 2023.02a deposition of the paper's sample (Mansouri et al. 2009, section 2).
# Run headless and single-threaded (bit-reproducible):
#   yade -n -x -j1 deposit.py seed=1 friction=0.5 out=DIR
# Options are key=value words, so that no option is a prefix of one of yade's own long options.
#
# Contact law (paper): N = kn delta + 2 alpha sqrt(m kn) delta_dot, m the reduced mass, with
# Coulomb friction. ViscElMat realisation (checked on this build by a two-sphere test, see README):
# Ip2_ViscElMat_ViscElMat_ViscElPhys combines kn, cn, ks, cs of the two materials in SERIES,
# k = k1 k2 / (k1 + k2), a zero value being skipped (k = the other one), and takes the smaller of
# the two friction angles. Hence:
#   grains: kn_i = 2 kn, ks_i = 2 ks           -> grain-grain pair kn, ks exactly
#   floor:  kn_f = 2 kn, ks_f = 2 ks           -> grain-floor pair kn, ks exactly
#   grains: cn_i = 2 sqrt(2) alpha sqrt(kn m_i) -> grain-grain pair of equal masses gets exactly
#           2 alpha sqrt(kn m/2); for unequal masses series(cn_i, cn_j) differs from the target by
#           the factor sqrt(m_i+m_j)/(m_i^0.5+m_j^0.5)*sqrt(2), i.e. +4.5 % at the 8:1 mass ratio of
#           d_max/d_min = 2 (the target is not separable, so no per-material choice is exact).
#   floor:  cn_f = cn(m_med)/(sqrt(2)-1) -> exact for a grain of the median mass against the floor
#           (reduced mass = m_i), within -14 % .. +15 % over 0.4-0.8 mm.
#   tangential: ks = (2/7) kn (Silbert et al. 2001), cs_i = cn_i sqrt(ks/kn): the same damping ratio
#   alpha tangentially; Coulomb cap mu |N|.
# Each grain therefore has its own ViscElMat (only cn, cs differ).
import json
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(sys.argv[0]))  # under yade -x, __file__ is /usr/bin/yade
sys.path.insert(0, HERE)
import packing_analysis as pa  # noqa: E402

T_START = time.time()
kv = dict(a.split("=", 1) for a in sys.argv[1:])  # sys.argv[0] is this script; not "opts", which would shadow yade's own
SEED = int(kv.get("seed", 1))
MU = float(kv.get("friction", 0.5))
OUT = kv.get("out", ".")
N = int(kv.get("grains", 200))
LX = LY = float(kv.get("cell", 2.4e-3))
D_MIN, D_MAX, BETA_A, BETA_B = 0.4e-3, 0.8e-3, 2.0, 2.0
RHO, G = 2600.0, 9.81
KN, ALPHA, KS_OVER_KN = 1.0e4, 0.5, 2.0 / 7.0
DT_FACTOR = 0.1
# stop: unbalanced force ratio and rms velocity over sqrt(g d_min), both checked every CHECK steps
UNB_TOL, VRMS_TOL, CHECK, MAX_STEPS = 1.0e-3, 1.0e-5, 2000, 4_000_000
CLOUD_SOLID_FRACTION = 0.25

rng = np.random.default_rng(SEED)


def sample_diameters(n):
    """Stratified inverse-CDF sampling of the NUMBER distribution implied by a beta(a, b) grading
    in volume fraction: n(d) is proportional to h'(d)/d^3 (number density ~ d^-3 in a volume class).
    u_k = (k + U_k)/n with seeded uniform U_k keeps a 200-grain sample close to the grading."""
    x = np.linspace(0.0, 1.0, 20001)
    d = D_MIN + x * (D_MAX - D_MIN)
    pdf_n = x ** (BETA_A - 1) * (1 - x) ** (BETA_B - 1) / d ** 3
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (pdf_n[1:] + pdf_n[:-1]) * np.diff(x))])
    cdf /= cdf[-1]
    u = (np.arange(n) + rng.random(n)) / n
    return rng.permutation(np.interp(u, cdf, d))


def place_cloud(diam):
    """Random sequential insertion, largest first, periodic in x and y, above z = 0."""
    vol = math.pi / 6 * np.sum(diam ** 3)
    h = vol / (LX * LY * CLOUD_SOLID_FRACTION)
    gap = 0.02 * D_MIN
    pos = np.zeros((len(diam), 3))
    order = np.argsort(-diam)
    placed = []
    for k in order:
        r = diam[k] / 2
        for _ in range(200000):
            p = np.array([rng.random() * LX, rng.random() * LY, r + gap + rng.random() * (h - 2 * r)])
            if placed:
                q = pos[placed]
                dx = q - p
                dx[:, 0] -= LX * np.round(dx[:, 0] / LX)
                dx[:, 1] -= LY * np.round(dx[:, 1] / LY)
                if np.any(np.sum(dx * dx, 1) < (diam[placed] / 2 + r + gap) ** 2):
                    continue
            pos[k] = p
            placed.append(k)
            break
        else:
            raise RuntimeError("cloud insertion failed; lower CLOUD_SOLID_FRACTION")
    return pos, h


diam = sample_diameters(N)
pos0, h_cloud = place_cloud(diam)
mass = RHO * math.pi / 6 * diam ** 3
m_min, m_med = float(mass.min()), float(np.median(mass))
KS = KS_OVER_KN * KN
DT = DT_FACTOR * math.sqrt(m_min / KN)

O.periodic = True
O.cell.hSize = Matrix3(LX, 0, 0, 0, LY, 0, 0, 0, 3.0 * h_cloud)  # z period far above the cloud
fric_angle = math.atan(MU)
cn_of = lambda m: 2.0 * math.sqrt(2.0) * ALPHA * math.sqrt(KN * m)
cn_floor = cn_of(m_med) / (math.sqrt(2.0) - 1.0)
floor_mat = O.materials.append(ViscElMat(kn=2 * KN, ks=2 * KS, cn=cn_floor,
                                         cs=cn_floor * math.sqrt(KS_OVER_KN),
                                         frictionAngle=fric_angle, density=RHO, label="floor"))
# Floor: NT x NT fixed boxes tiling the period, coplanar top faces at z = Z0 inside YADE; every
# output height is z - Z0. Why tiles: on this build a floor larger than the period (utils.wall, or a
# box with allowBiggerThanPeriod) is not handled by the periodic InsertionSortCollider (the wall
# stalls it at its first re-sort; the big box is missed by most grains, which fall through), while
# bodies smaller than the period collide normally. Tile edges: a grain whose centre lies within
# sqrt(2 r delta) (about 1 um at rest) of a tile edge also touches the neighbouring tile's edge;
# such contacts are counted as floor contacts like any other.
NT = 3
Z0 = 3.0 * D_MAX
floor_ids = set()
for ix in range(NT):
    for iy in range(NT):
        floor_ids.add(O.bodies.append(utils.box(
            center=((ix + 0.5) * LX / NT, (iy + 0.5) * LY / NT, Z0 - D_MAX),
            extents=(0.5 * LX / NT, 0.5 * LY / NT, D_MAX), fixed=True, material=floor_mat)))
ids = []
for k in range(N):
    cn = cn_of(mass[k])
    mat = O.materials.append(ViscElMat(kn=2 * KN, ks=2 * KS, cn=cn, cs=cn * math.sqrt(KS_OVER_KN),
                                       frictionAngle=fric_angle, density=RHO))
    ids.append(O.bodies.append(utils.sphere(tuple(pos0[k] + (0, 0, Z0)), diam[k] / 2, material=mat)))
grain_mass = np.array([O.bodies[i].state.mass for i in ids])
assert np.allclose(grain_mass, mass, rtol=1e-12)

state = {"converged": False, "stop": None, "unbalanced": None, "vrms": None, "balanced_since": None,
         "drift": None}
# Second way out: the forces balanced far below UNB_TOL (DRIFT_UNB) for DRIFT_STEPS while v_rms stays
# above VRMS_TOL. Seen with seed 2: unbalanced 5e-10, v_rms frozen at 5.7e-5 sqrt(g d_min) for
# 600 000 steps (a grain moving steadily under balanced forces). The run then stops and says so.
DRIFT_UNB, DRIFT_STEPS = 1.0e-6, 200000


def contact_forces():
    """Per-grain sum of contact forces (N), and the mean contact force magnitude."""
    f = np.zeros((N, 3))
    mags = []
    for i in O.interactions:
        if not i.isReal:
            continue
        fc = np.array(i.phys.normalForce + i.phys.shearForce)  # force on id2, -force on id1
        if not fc.any():
            continue
        mags.append(np.linalg.norm(fc))
        if i.id2 not in floor_ids:
            f[i.id2 - NT * NT] += fc
        if i.id1 not in floor_ids:
            f[i.id1 - NT * NT] -= fc
    return f, (np.mean(mags) if mags else 0.0)


def check():
    f, fmean = contact_forces()
    grav = np.zeros((N, 3))
    grav[:, 2] = -grain_mass * G
    unb = float(np.mean(np.linalg.norm(f + grav, axis=1)) / fmean) if fmean > 0 else float("inf")
    v = np.array([O.bodies[i].state.vel for i in ids])
    vrms = float(np.sqrt(np.mean(np.sum(v * v, 1))) / math.sqrt(G * D_MIN))
    state["unbalanced"], state["vrms"] = unb, vrms
    if O.iter % (50 * CHECK) == 0:
        print("iter %d t %.4f s unbalanced %.3e vrms %.3e zmax %.3e" % (
            O.iter, O.time, unb, vrms, max(O.bodies[i].state.pos[2] for i in ids) - Z0), flush=True)
    if unb < UNB_TOL and vrms < VRMS_TOL:
        state["converged"], state["stop"] = True, "unbalanced force and v_rms"
        O.pause()
        return
    if unb < DRIFT_UNB:
        if state["balanced_since"] is None:
            state["balanced_since"] = O.iter
        elif O.iter - state["balanced_since"] >= DRIFT_STEPS:
            k = int(np.argmax(np.sum(v * v, 1)))
            b = O.bodies[ids[k]]
            state["converged"], state["stop"] = True, "forces balanced (< %g) for %d steps, v_rms above tolerance" % (
                DRIFT_UNB, DRIFT_STEPS)
            state["drift"] = {"grain": k, "d": 2 * b.shape.radius, "z": b.state.pos[2] - Z0,
                              "velocity": list(b.state.vel), "angular_velocity": list(b.state.angVel),
                              "contacts": len([i for i in O.interactions.withBody(ids[k]) if i.isReal])}
            print("DRIFT", state["drift"], flush=True)
            O.pause()
    else:
        state["balanced_since"] = None


O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                    [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
    NewtonIntegrator(gravity=(0, 0, -G), damping=0.0),
    PyRunner(command="check()", iterPeriod=CHECK),
]
O.dt = DT
O.stopAtIter = MAX_STEPS
t0 = time.time()
O.run()
O.wait()
t_dep = time.time() - t0

# ---- outputs -----------------------------------------------------------------------------
os.makedirs(OUT, exist_ok=True)
tag = "seed%d_mu%s" % (SEED, ("%g" % MU))
sph = np.zeros((N, 4))
for k, i in enumerate(ids):
    p = O.bodies[i].state.pos
    sph[k] = (p[0] % LX, p[1] % LY, p[2] - Z0, 2 * O.bodies[i].shape.radius)
rows = []
H = O.cell.hSize
for i in O.interactions:
    if not i.isReal:
        continue
    fc = np.array(i.phys.normalForce + i.phys.shearForce)
    if not fc.any():
        continue
    assert i.id2 not in floor_ids
    b = i.id2 - NT * NT
    pb = np.array(O.bodies[i.id2].state.pos)
    if i.id1 in floor_ids:
        a, l = -1, np.array([0.0, 0.0, pb[2] - Z0])
    else:
        a = i.id1 - NT * NT
        shift = np.array(H * Vector3(*[float(c) for c in i.cellDist]))
        l = pb + shift - np.array(O.bodies[i.id1].state.pos)
    rows.append([a, b, *fc, *l])
con = np.array(rows)
# positions wrapped into the cell: branches keep their own (unwrapped) vectors
with open(os.path.join(OUT, "spheres_%s.csv" % tag), "w") as fh:
    fh.write("x,y,z,d\n")
    for r in sph:
        fh.write("%.9e,%.9e,%.9e,%.9e\n" % tuple(r))
with open(os.path.join(OUT, "contacts_%s.csv" % tag), "w") as fh:
    fh.write("a,b,fx,fy,fz,lx,ly,lz\n")
    for r in con:
        fh.write("%d,%d,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n" % (int(r[0]), int(r[1]), *r[2:]))

res = pa.analyse(sph, con, LX, LY, RHO, G)
vol_frac = np.sort(diam)
cum_vol = np.cumsum(np.sort(diam) ** 3) / np.sum(diam ** 3)
xg = (vol_frac - D_MIN) / (D_MAX - D_MIN)
beta_cdf = xg ** 2 * (3 - 2 * xg)  # regularised incomplete beta I_x(2, 2)
res.update({
    "seed": SEED, "friction": MU, "steps": int(O.iter), "converged": state["converged"],
    "stopped_by": state["stop"], "drifting_grain": state["drift"],
    "unbalanced_force_ratio": state["unbalanced"], "kinetic_ratio": state["vrms"],
    "stop_rule": "every %d steps: mean_i |sum contact forces + m_i g| / mean contact force < %g and "
                 "v_rms / sqrt(g d_min) < %g; or unbalanced < %g for %d steps" % (
                     CHECK, UNB_TOL, VRMS_TOL, DRIFT_UNB, DRIFT_STEPS),
    "dt": DT, "simulated_time": float(O.time), "cloud_height": h_cloud,
    "wall_time_s": time.time() - T_START, "deposition_wall_time_s": t_dep,
    "grading": {"d_min_sample": float(diam.min()), "d_max_sample": float(diam.max()),
                "max_abs_volume_cdf_deviation_from_beta": float(np.max(np.abs(cum_vol - beta_cdf))),
                "solid_volume": float(np.sum(math.pi / 6 * diam ** 3))},
})
with open(os.path.join(OUT, "run_%s.json" % tag), "w") as fh:
    json.dump(res, fh, indent=1)
print("DONE", tag, "steps", O.iter, "converged", state["converged"], "porosity %.4f" % res["porosity"],
      "Z %.3f" % res["coordination_grain_grain"], "floor/W %.5f" % res["floor_force_over_weight"],
      "wall %.1f s" % res["wall_time_s"])
