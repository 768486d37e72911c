# YADE 2023.02a PeriodicFlowEngine (pore-scale finite volumes) on a fixed deposited packing.
#   yade -n -x -j1 pfv_flow.py spheres=spheres_seed1_mu0.5.csv dp=1.0 out=DIR
# Periodic in x and y; bottom boundary at the floor (z = 0), top boundary just above the highest
# grain; pressure dp at the bottom and 0 at the top, so the flow is upward (+z).
# Pitfalls of this build (shared/reference/external-tools.md): the two walls come first (ids 0, 1)
# and are named through wallIds = [-1, -1, -1, -1, bottom, top]; duplicateThreshold is an absolute
# length (default 0.06 is for unit-size samples), set to d_max here; flow.porosity is not used.
import json
import math
import os
import sys
import time

import numpy as np

T0 = time.time()
kv = dict(a.split("=", 1) for a in sys.argv[1:])
SPH = kv.get("spheres", "spheres_seed1_mu0.5.csv")
DP = float(kv.get("dp", 1.0))
OUT = kv.get("out", ".")
LX = LY = float(kv.get("cell", 2.4e-3))
MU_W = 1.0e-3       # water, Pa s
TOP_GAP = 0.05      # top boundary this many d_min above the top of the highest grain

sph = np.loadtxt(SPH, delimiter=",", skiprows=1, ndmin=2)
d_max, d_min = float(sph[:, 3].max()), float(sph[:, 3].min())
z_top = float(np.max(sph[:, 2] + sph[:, 3] / 2))
L = z_top + TOP_GAP * d_min          # sample length, floor to top boundary
Z0 = L                               # sample in the middle third of the period: no grain is duplicated across z
O.periodic = True
O.cell.hSize = Matrix3(LX, 0, 0, 0, LY, 0, 0, 0, 3 * L)
mat = O.materials.append(FrictMat(density=2600, frictionAngle=0.5, young=1e8))
bottom = O.bodies.append(utils.wall(Z0, axis=2, sense=1, material=mat))
top = O.bodies.append(utils.wall(Z0 + L, axis=2, sense=-1, material=mat))
ids = [O.bodies.append(utils.sphere((x, y, z + Z0), d / 2, fixed=True, material=mat)) for x, y, z, d in sph]

flow = PeriodicFlowEngine(
    wallIds=[-1, -1, -1, -1, bottom, top],
    bndCondIsPressure=[0, 0, 0, 0, 1, 1],
    bndCondValue=[0, 0, 0, 0, DP, 0],
    duplicateThreshold=d_max,
    viscosity=MU_W,
    permeabilityFactor=1.0,
    useSolver=3,
)
O.engines = [ForceResetter(), flow]
O.dt = 1e-7
t_solve = time.time()
O.run(1, True)
t_solve = time.time() - t_solve

F = np.array([flow.fluidForce(i) for i in ids])
A = LX * LY
fz_ratio = float(F[:, 2].sum() / (DP * A))
flux = {}
# getBoundaryFlux takes the boundary's body id here (the wallIds entry); indices 4/5 return ~1e-23
for name, idx in (("bottom", bottom), ("top", top)):
    try:
        flux[name] = float(flow.getBoundaryFlux(idx))
    except Exception as exc:  # keep the run; say what failed
        flux[name] = None
        flux[name + "_error"] = str(exc)
q = flux.get("bottom")
perm = abs(q) * MU_W * L / (A * DP) if q else None

vol = math.pi / 6 * sph[:, 3] ** 3
bulk = (sph[:, 2] > d_max) & (sph[:, 2] < L - d_max)
# porosity of the whole sample between the boundaries (exact, every sphere lies inside)
porosity = 1.0 - vol.sum() / (A * L)
grad = DP / L
# per-grain force over its share of the pressure drop, V_i grad p / (1 - n): 1 on average in a
# homogeneous bed; its spread shows how uneven the PFV forces are
share = F[:, 2] / (vol * grad / (1.0 - porosity))
corr = float(np.corrcoef(F[bulk, 2], vol[bulk])[0, 1])
d_sauter = float(np.sum(sph[:, 3] ** 3) / np.sum(sph[:, 3] ** 2))
k_ck = porosity ** 3 * d_sauter ** 2 / (180.0 * (1.0 - porosity) ** 2)

os.makedirs(OUT, exist_ok=True)
with open(os.path.join(OUT, "forces.csv"), "w") as fh:
    fh.write("id,d,x,y,z,fx,fy,fz\n")
    for k, (s, f) in enumerate(zip(sph, F)):
        fh.write("%d,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n" % (k, s[3], s[0], s[1], s[2], *f))
summary = {
    "case": "YADE PeriodicFlowEngine, fixed grains, upward pressure-driven flow",
    "spheres": os.path.basename(SPH),
    "dp": DP, "viscosity": MU_W, "sample_length": L, "cross_section": A,
    "bottom_boundary_z": 0.0, "top_boundary_z": L,
    "top_boundary_rule": "%g d_min above the top of the highest grain" % TOP_GAP,
    "hydraulic_gradient_if_water": DP / (1000.0 * 9.81 * L),
    "porosity_between_boundaries": porosity,
    "sum_fz_over_dp_A": fz_ratio,
    "sum_fx_over_dp_A": float(F[:, 0].sum() / (DP * A)),
    "sum_fy_over_dp_A": float(F[:, 1].sum() / (DP * A)),
    "flux": flux,
    "permeability": perm,
    "permeability_rule": "k = mu |Q_bottom| L / (A dp)",
    "permeability_carman_kozeny_180": k_ck, "sauter_diameter": d_sauter,
    "permeability_over_carman_kozeny": perm / k_ck if perm else None,
    "bulk_rule": "grain centre more than one d_max from each boundary: d_max < z < L - d_max",
    "bulk_ids": [int(i) for i in np.nonzero(bulk)[0]],
    "n_bulk": int(bulk.sum()),
    "bulk_fz_share_mean": float(share[bulk].mean()), "bulk_fz_share_std": float(share[bulk].std()),
    "boundary_fz_share_mean": float(share[~bulk].mean()),
    "bulk_corr_fz_volume": corr,
    "fz_share_definition": "fz_i / (V_i (dp/L) / (1 - n))",
    "duplicateThreshold": d_max,
    "solve_wall_time_s": t_solve, "wall_time_s": time.time() - T0,
    "note": "PFV's force balance is exact, its absolute permeability is not (2-4x too permeable on "
            "simple cubic arrays, ~1.8-1.9x Carman-Kozeny on random packings, external-tools.md): use "
            "forces.csv for relative per-grain forces and the balance, not for k.",
}
with open(os.path.join(OUT, "summary.json"), "w") as fh:
    json.dump(summary, fh, indent=1)
print("DONE sum_fz/(dp A) %.7f  k %s  k/k_CK %s  bulk %d  corr %.3f  wall %.2f s" % (
    fz_ratio, perm, summary["permeability_over_carman_kozeny"], bulk.sum(), corr, summary["wall_time_s"]))
