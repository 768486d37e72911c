#!/usr/bin/env bash
# Times quicksand's deposition of 2000 grains against YADE's on a fixed number of steps: the same
# grains, initial positions (quicksand's, written to initial_spheres.csv), normal law, time step
# and step count, medians of BENCH_REPS runs each, interleaved; compares particle-steps per
# second (grains x steps / wall time of the stepping).
#   bench/dem/run.sh [build_dir]      BENCH_STEPS=N steps (default 30000), BENCH_REPS (default 3)
# The window is the start of the deposition: grains falling from the grid, few contacts (both
# codes report theirs at the end), so it weighs neighbour search and integration more than the
# contact law. The full deposition (~10^6 steps) took YADE over half an hour, past make bench's
# 15 minutes.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
qs=$build/bin/quicksand
out=${BENCH_OUT:-$root/bench/out/dem}
steps=${BENCH_STEPS:-30000}
reps=${BENCH_REPS:-3}
mkdir -p "$out"
scene=$root/scenes/packing/bench-2000.toml
sets=(--set contact.friction=0.0 --set contact.deposition_friction=0.0 --set relax.max_steps=$steps)
export IPYTHONDIR=$out/ipython MPLCONFIGDIR=$out/mpl
qs_times=() yade_times=()
for r in $(seq "$reps"); do
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$qs" run "$scene" --out "$out/quicksand" "${sets[@]}" --quiet --overwrite 2>&1 |
    grep -v "^warning: deposition: equilibrium not reached" || true
  read -r nsteps dt kn alpha rho lx ly g qs_s < <(/usr/bin/python3 - "$out/quicksand/result.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); s = j["stages"][0]; c = j["contact"]
print(s["steps"], repr(j["time_step"]["dt"]), c["normal_stiffness"], c["damping"], j["grains"]["density"],
      j["box"]["lx"], j["box"]["ly"], 9.81, s["wall_time_s"])
PY
)
  [ "$nsteps" = "$steps" ] || { echo "dem bench: quicksand ran $nsteps steps, not $steps (it settled first?)" >&2; exit 1; }
  yade -n -j1 -x "$root/bench/dem/yade_deposition.py" "$out/quicksand/initial_spheres.csv" "$steps" "$dt" "$kn" \
    "$alpha" "$rho" "$lx" "$ly" "$g" "$out/yade.json" > "$out/yade.log" 2>&1 || { tail -20 "$out/yade.log"; exit 1; }
  qs_times+=("$qs_s")
  yade_times+=("$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["wall_time_s"])' "$out/yade.json")")
done
/usr/bin/python3 - "$out" "${OMP_NUM_THREADS:-1}" "${qs_times[*]}" "${yade_times[*]}" <<'PY'
import json, statistics, sys
out, threads = sys.argv[1], int(sys.argv[2])
qs_t = [float(x) for x in sys.argv[3].split()]
y_t = [float(x) for x in sys.argv[4].split()]
y = json.load(open(out + "/yade.json")); q = json.load(open(out + "/quicksand/result.json"))
n, steps = q["grains"]["count"], y["steps"]
qs_s, y_s = statistics.median(qs_t), statistics.median(y_t)
ratio = statistics.median(yt / qt for qt, yt in zip(qs_t, y_t))
r = {"grains": n, "steps": steps, "dt": y["dt"], "quicksand_s": qs_s, "yade_s": y_s, "quicksand_runs_s": qs_t,
     "yade_runs_s": y_t, "quicksand_particle_steps_per_s": n * steps / qs_s, "yade_particle_steps_per_s": n * steps / y_s,
     "ratio_yade_over_quicksand": ratio, "quicksand_threads": threads, "yade_threads": 1,
     "contacts_at_end_quicksand": q["grain_contacts"] + q["floor_contacts"], "contacts_at_end_yade": y["contacts"],
     "window": "the first steps of the deposition from quicksand's grid placement"}
json.dump(r, open(out + "/bench.json", "w"), indent=1)
print("DEM: %d grains, %d steps (dt %.3g s) from the same start, medians of %d: quicksand %.2f s (%.3g particle-steps/s, "
      "%d thread%s), YADE %.2f s (%.3g, 1 thread); yade/quicksand = %.1f; contacts at the end %d / %d"
      % (n, steps, r["dt"], len(qs_t), qs_s, r["quicksand_particle_steps_per_s"], threads, "" if threads == 1 else "s",
         y_s, r["yade_particle_steps_per_s"], ratio, r["contacts_at_end_quicksand"], r["contacts_at_end_yade"]))
PY
