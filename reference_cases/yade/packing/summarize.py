"""Collect run_seed*_mu*.json into summary.json: every run, and mean and spread over seeds."""
import json
import sys
from pathlib import Path

import numpy as np

here = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).parent)
runs = [json.loads(p.read_text()) for p in sorted(here.glob("run_seed*_mu*.json"))]
SCALARS = ["porosity", "porosity_whole_sample", "coordination_grain_grain", "coordination_with_floor",
           "coordination_grain_grain_no_rattlers", "rattlers_no_contact", "floor_force_over_weight",
           "height", "steps", "wall_time_s", "unbalanced_force_ratio", "kinetic_ratio"]
groups = {}
for r in runs:
    groups.setdefault(r["friction"], []).append(r)
stats = {}
for mu, rs in sorted(groups.items()):
    g = {"friction": mu, "seeds": [r["seed"] for r in rs], "all_converged": all(r["converged"] for r in rs)}
    for k in SCALARS:
        v = np.array([r[k] for r in rs], float)
        g[k] = {"mean": float(v.mean()), "std": float(v.std(ddof=1)) if len(v) > 1 else 0.0,
                "min": float(v.min()), "max": float(v.max())}
    ratios = np.array([[s["sigma_over_weight_above"] for s in r["stress_profile"]] for r in rs], float)
    g["sigma_over_weight_above_by_slice"] = {"mean": ratios.mean(0).tolist(), "std": ratios.std(0, ddof=1).tolist()}
    stats["mu%g" % mu] = g
out = {
    "case": "YADE deposition of the paper's 200-grain sample (beta a = b = 2 by volume, 0.4-0.8 mm)",
    "conventions": {
        "porosity": "bulk band: exact sphere-slab volumes, one d_max above the floor to one d_max below the "
                    "top of the highest grain",
        "coordination_grain_grain": "2 N_gg / N (grain-grain contacts only, all grains incl. rattlers)",
        "coordination_with_floor": "(2 N_gg + N_floor) / N",
        "stress_profile": "Eq. 1, sigma_zz = (1/V) sum F_z l_z over 5 equal slices between z = 0 and the top of "
                          "the highest grain; branch vectors split by the fraction of their length in each "
                          "slice; floor contacts included (branch from z = 0 to the centre); F total contact "
                          "force (normal + tangential) on the upper grain, compression positive",
        "weight_above": "slice mean over z of the weight of grains whose centres lie above z, per unit area "
                        "(equals sigma_zz in static equilibrium); also at the slice mid-plane by centres and "
                        "by grain material (partial spheres)",
        "floor_force_over_weight": "sum of F_z of floor contacts / total grain weight",
    },
    "statistics": stats,
    "runs": runs,
}
(here / "summary.json").write_text(json.dumps(out, indent=1) + "\n")
for k, g in stats.items():
    print(k, "porosity %.4f +- %.4f" % (g["porosity"]["mean"], g["porosity"]["std"]),
          "Z_gg %.3f +- %.3f" % (g["coordination_grain_grain"]["mean"], g["coordination_grain_grain"]["std"]),
          "floor/W %.5f" % g["floor_force_over_weight"]["mean"],
          "sigma/W", ["%.4f" % x for x in g["sigma_over_weight_above_by_slice"]["mean"]])
