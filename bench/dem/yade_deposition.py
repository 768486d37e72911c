# YADE deposition for `bench/dem/run.sh`: the same grains, initial positions, normal law, time step
# and number of steps as quicksand's frictionless deposition, headless and single-threaded.
#   yade -n -j1 -x yade_deposition.py <initial_spheres.csv> <steps> <dt> <kn> <alpha> <density> <lx> <ly> <g> <out.json>
# Law: ViscElMat, normal spring k_n and dashpot c_n (materials combine in series, so each material
# carries 2 k_n, 2 c_n), no tangential spring or viscosity and friction angle 0: the tangential
# force is zero, as in quicksand's deposition with deposition_friction = 0. One difference: c_n
# is constant in ViscElMat, set to quicksand's 2 alpha sqrt(m_red k_n) for two grains of the mean
# mass; quicksand uses each pair's reduced mass. It costs the same per contact.
# Periodic in x and y (the cell is periodic in z too: it is made 3x taller than the column).
import csv, json, math, sys, time

a = sys.argv[1:]
path, steps, dt, kn, alpha, rho, lx, ly, g, out = a[0], int(a[1]), float(a[2]), float(a[3]), float(a[4]), \
    float(a[5]), float(a[6]), float(a[7]), float(a[8]), a[9]
rows = [[float(v) for v in r] for r in list(csv.reader(open(path)))[1:]]
top = max(r[2] + 0.5 * r[3] for r in rows)
mean_mass = sum(rho * math.pi / 6 * r[3] ** 3 for r in rows) / len(rows)
cn = 2 * alpha * math.sqrt(0.5 * mean_mass * kn)

O.periodic = True
O.cell.hSize = Matrix3(lx, 0, 0, 0, ly, 0, 0, 0, 3 * top)
mat = O.materials.append(ViscElMat(kn=2 * kn, cn=2 * cn, ks=0, cs=0, frictionAngle=0, density=rho))
# The floor: a fixed box filling the cell's x-y period, its top face at z = 0. (An infinite wall,
# as before, hangs YADE 2023.02a's periodic collider at its first re-sort, when the grains have
# fallen the Verlet distance: ~12 000 steps here. The sphere-box contact is the same plane
# contact with the same material, hence the same law.)
dmin = min(r[3] for r in rows)
O.bodies.append(box(center=(0.5 * lx, 0.5 * ly, -0.5 * dmin), extents=(0.5 * lx, 0.5 * ly, 0.5 * dmin), fixed=True,
                    material=mat))
for x, y, z, d in rows:
    O.bodies.append(sphere((x, y, z), 0.5 * d, material=mat))
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], verletDist=0.2 * dmin,
                          allowBiggerThanPeriod=True),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
                    [Law2_ScGeom_ViscElPhys_Basic()]),
    NewtonIntegrator(damping=0, gravity=(0, 0, -g)),
]
O.dt = dt
O.run(1, True)
k = [i.phys.kn for i in O.interactions if i.isReal]
t0 = time.time()
O.run(steps - 1, True)
wall_s = time.time() - t0
zs = [b.state.pos[2] for b in O.bodies if isinstance(b.shape, Sphere)]
json.dump({"steps": steps, "wall_time_s": wall_s, "dt": O.dt, "unbalanced_force": (lambda u: u if u == u else None)(unbalancedForce()),
           "contacts": sum(1 for i in O.interactions if i.isReal), "top": max(zs),
           "kn_check": k[:1], "threads": O.numThreads}, open(out, "w"), indent=1)
print("yade: %d steps in %.2f s, unbalanced %.3g" % (steps, wall_s, unbalancedForce()))
