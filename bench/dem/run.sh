#!/usr/bin/env bash
# Times quicksand's deposition of 2000 grains against YADE's, same grains, initial positions,
# normal law, time step and number of steps, in the same run; prints the ratio.
#   bench/dem/run.sh [build_dir]      BENCH_STEPS=N to time N steps only (default: quicksand's
#                                     full deposition to equilibrium, then YADE for as many steps)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
qs=$build/bin/quicksand
out=${BENCH_OUT:-$root/bench/out/dem}
mkdir -p "$out"
scene=$root/scenes/packing/bench-2000.toml
sets=(--set contact.friction=0.0 --set contact.deposition_friction=0.0)
[[ -n "${BENCH_STEPS:-}" ]] && sets+=(--set relax.max_steps=$BENCH_STEPS)
OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$qs" run "$scene" --out "$out/quicksand" "${sets[@]}" --quiet 2>&1 | grep -v "^warning: deposition: equilibrium not reached" || true
read -r steps dt kn alpha rho lx ly g qs_s < <(/usr/bin/python3 - "$out/quicksand/result.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); s = j["stages"][0]; c = j["contact"]
print(s["steps"], repr(j["time_step"]["dt"]), c["normal_stiffness"], c["damping"], j["grains"]["density"],
      j["box"]["lx"], j["box"]["ly"], 9.81, s["wall_time_s"])
PY
)
export IPYTHONDIR=$out/ipython MPLCONFIGDIR=$out/mpl
yade -n -j1 -x "$root/bench/dem/yade_deposition.py" "$out/quicksand/initial_spheres.csv" "$steps" "$dt" "$kn" \
  "$alpha" "$rho" "$lx" "$ly" "$g" "$out/yade.json" > "$out/yade.log" 2>&1 || { tail -20 "$out/yade.log"; exit 1; }
/usr/bin/python3 - "$out" "$qs_s" <<'PY'
import json, sys
out, qs_s = sys.argv[1], float(sys.argv[2])
y = json.load(open(out + "/yade.json")); q = json.load(open(out + "/quicksand/result.json"))
r = {"grains": q["grains"]["count"], "steps": y["steps"], "dt": y["dt"], "quicksand_s": qs_s, "yade_s": y["wall_time_s"],
     "ratio_yade_over_quicksand": y["wall_time_s"] / qs_s, "quicksand_threads": "OMP_NUM_THREADS", "yade_threads": 1}
json.dump(r, open(out + "/bench.json", "w"), indent=1)
print("deposition of %d grains, %d steps, dt %.3g s: quicksand %.2f s, yade %.2f s, yade/quicksand = %.1f"
      % (r["grains"], r["steps"], r["dt"], qs_s, r["yade_s"], r["ratio_yade_over_quicksand"]))
PY
