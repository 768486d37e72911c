# YADE 2023.02a deposition of the small packing of reference_cases/openfoam/packing_forces.
#   yade -n -x -j1 deposit.py out=FILE.csv [seed=1]
# (key=value options: none is a prefix of yade's own long options; -j1 is bit-reproducible.)
# The grains settle under gravity between four side walls set G_WALL inside the lateral faces of
# the flow box and on a floor at z = 0, so that no grain crosses (or, once shrunk, nearly touches)
# a lateral face: the flow runs in a box periodic in x and y, and a grain cut by a cyclic face is
# what breaks snappyHexMesh's cyclic patches. Both codes see the identical geometry; the lateral
# fluid gap (>= 2 G_WALL between periodic images) is part of it.
# Output: the settled spheres (x, y, z, d in m, unshrunk, floor at z = 0), in deposition order;
# make_spheres.py shrinks them and places them in the flow box.
import math
import sys
import time

import numpy as np

kv = dict(a.split("=", 1) for a in sys.argv[1:])
OUT = kv["out"]
SEED = int(kv.get("seed", 1))
N = 24
L = 1.6e-3                # lateral period of the flow box (x and y)
G_WALL = 0.06e-3          # side walls this far inside the lateral faces (> half a cell at 8 cells per d_min)
D_MIN, D_MAX, BETA_A, BETA_B = 0.4e-3, 0.8e-3, 2.0, 2.0   # the project's grading (beta 2,2 by volume)
RHO, G, KN, ALPHA, MU = 2600.0, 9.81, 1.0e3, 0.5, 0.5      # external-tools.md's deposition figures
UNB_TOL, VRMS_TOL, CHECK, MAX_STEPS = 1.0e-3, 1.0e-5, 2000, 3_000_000
# second way out (as yade/packing): forces balanced far below UNB_TOL for DRIFT_STEPS while v_rms
# stays above VRMS_TOL, one grain creeping under balanced forces (seen here: unbalanced 7e-16,
# v_rms 2e-5 sqrt(g d_min) at 3e6 steps); the positions are then static to far below a cell.
DRIFT_UNB, DRIFT_STEPS = 1.0e-6, 200000
rng = np.random.default_rng(SEED)


def sample_diameters(n):
    """Stratified inverse-CDF sampling of the number distribution of a beta(a, b) grading by
    volume (as reference_cases/yade/packing/deposit.py): n(d) ~ h'(d)/d^3."""
    x = np.linspace(0.0, 1.0, 20001)
    d = D_MIN + x * (D_MAX - D_MIN)
    pdf_n = x ** (BETA_A - 1) * (1 - x) ** (BETA_B - 1) / d ** 3
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (pdf_n[1:] + pdf_n[:-1]) * np.diff(x))])
    cdf /= cdf[-1]
    u = (np.arange(n) + rng.random(n)) / n
    return rng.permutation(np.interp(u, cdf, d))


diam = sample_diameters(N)
lo, hi = G_WALL, L - G_WALL
# a dilute random cloud between the walls (solid fraction 0.15), largest grains first
h = math.pi / 6 * np.sum(diam ** 3) / ((hi - lo) ** 2 * 0.15)
pos = np.zeros((N, 3))
placed = []
for k in np.argsort(-diam):
    r = diam[k] / 2
    for _ in range(200000):
        p = np.array([lo + r + rng.random() * (hi - lo - 2 * r), lo + r + rng.random() * (hi - lo - 2 * r),
                      r + rng.random() * (h - 2 * r)])
        if not placed or np.all(np.sum((pos[placed] - p) ** 2, 1) > (diam[placed] / 2 + r + 0.02 * D_MIN) ** 2):
            pos[k] = p
            placed.append(k)
            break
    else:
        raise RuntimeError("cloud insertion failed")

mass = RHO * math.pi / 6 * diam ** 3
m_med = float(np.median(mass))
# ViscElMat pairs combine in series: 2 kn per material gives kn per contact; one damping for all
# (that of the median grain, damping ratio ALPHA): a deposition, not a contact-law study.
cn = 2 * 2 * ALPHA * math.sqrt(KN * m_med / 2)
mat = O.materials.append(ViscElMat(kn=2 * KN, ks=2 * KN * 2 / 7, cn=cn, cs=cn * math.sqrt(2 / 7),
                                   frictionAngle=math.atan(MU), density=RHO))
for c, ax in (((0, 0, 0), 2), ((lo, 0, 0), 0), ((hi, 0, 0), 0), ((0, lo, 0), 1), ((0, hi, 0), 1)):
    O.bodies.append(utils.wall(c, ax, material=mat))
NW = 5
ids = [O.bodies.append(utils.sphere(tuple(pos[k]), diam[k] / 2, material=mat)) for k in range(N)]
state = {"converged": False, "since": None, "stop": None}


def check():
    f = np.zeros((N, 3))
    mags = []
    for i in O.interactions:
        if not i.isReal:
            continue
        fc = np.array(i.phys.normalForce + i.phys.shearForce)
        mags.append(np.linalg.norm(fc))
        if i.id2 >= NW:
            f[i.id2 - NW] += fc
        if i.id1 >= NW:
            f[i.id1 - NW] -= fc
    f[:, 2] -= mass * G
    unb = float(np.mean(np.linalg.norm(f, axis=1)) / np.mean(mags)) if mags else float("inf")
    v = np.array([O.bodies[i].state.vel for i in ids])
    vrms = float(np.sqrt(np.mean(np.sum(v * v, 1))) / math.sqrt(G * D_MIN))
    state.update(unbalanced=unb, vrms=vrms)
    if unb < UNB_TOL and vrms < VRMS_TOL:
        state.update(converged=True, stop="unbalanced force and v_rms")
        O.pause()
    elif unb < DRIFT_UNB:
        state["since"] = state["since"] if state["since"] is not None else O.iter
        if O.iter - state["since"] >= DRIFT_STEPS:
            state.update(converged=True, stop="forces balanced for %d steps, v_rms above tolerance" % DRIFT_STEPS)
            O.pause()
    else:
        state["since"] = None


O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                    [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
    NewtonIntegrator(gravity=(0, 0, -G), damping=0.0),
    PyRunner(command="check()", iterPeriod=CHECK),
]
O.dt = 0.1 * math.sqrt(float(mass.min()) / KN)
O.stopAtIter = MAX_STEPS
t0 = time.time()
O.run()
O.wait()
with open(OUT, "w") as fh:
    fh.write("x,y,z,d\n")
    for i in ids:
        b = O.bodies[i]
        fh.write("%.9e,%.9e,%.9e,%.9e\n" % (b.state.pos[0], b.state.pos[1], b.state.pos[2], 2 * b.shape.radius))
print("DONE steps %d converged %s (%s) unbalanced %.3e vrms %.3e wall %.1f s" % (
    O.iter, state["converged"], state["stop"], state.get("unbalanced", -1), state.get("vrms", -1), time.time() - t0), flush=True)
if not state["converged"]:
    sys.exit(1)
