#!/usr/bin/env bash
# make bench: LBM fluid-node MLUPS of quicksand (float and double) next to Palabos on the same
# geometry, then the DEM deposition against YADE. Medians of repeated runs; ratios measured in
# one run. Timings only: nothing here passes or fails on speed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
qs=$build/bin/quicksand
out=$root/bench/out
mkdir -p "$out"
geo=$(bash "$root/bench/geometry/ensure.sh" 96 1)
reps=${BENCH_REPS:-3}
median() { /usr/bin/python3 -c 'import sys,statistics; print(statistics.median(float(x) for x in sys.argv[1:]))' "$@"; }
mlups() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["mlups"])' "$1"; }
declare -A res
for prec in double float; do
  vals=()
  for r in $(seq "$reps"); do
    "$qs" run "$root/bench/lbm.toml" --out "$out/lbm-$prec" --quiet --set lattice.precision=$prec 2>/dev/null || true
    vals+=("$(mlups "$out/lbm-$prec/result.json")")
  done
  res[$prec]=$(median "${vals[@]}")
done
pvals=()
for r in $(seq "$reps"); do
  line=$(bash "$root/bench/palabos/run.sh" 2>/dev/null | tail -1)
  pvals+=("$(/usr/bin/python3 -c 'import json,sys; print(json.loads(sys.argv[1])["mlups_fluid"])' "$line")")
done
res[palabos]=$(median "${pvals[@]}")
/usr/bin/python3 - "${res[double]}" "${res[float]}" "${res[palabos]}" "$out/lbm.json" <<'PY'
import json, sys
d, f, p, path = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
r = {"quicksand_double_mlups": d, "quicksand_float_mlups": f, "palabos_mlups": p,
     "ratio_quicksand_over_palabos": d / p, "ratio_float_over_double": f / d}
json.dump(r, open(path, "w"), indent=2)
print(f"LBM 96^3 half-filled, fluid-node MLUPS (median of runs): quicksand double {d:.2f}, float {f:.2f}, "
      f"Palabos {p:.2f};  quicksand/Palabos = {d/p:.2f}, float/double = {f/d:.2f}")
PY
bash "$root/bench/dem/run.sh" "$build"
