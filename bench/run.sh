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
# A portable build (QS_NATIVE=OFF: no -march=native) beside the native one, timed in the same run
# and interleaved with it, so the ratio is what the tuning buys on this machine. BENCH_PORTABLE=0
# skips it.
portable=""
if [ "${BENCH_PORTABLE:-1}" = 1 ]; then
  pb=$build-portable
  [ -f "$pb/CMakeCache.txt" ] || cmake -S "$root" -B "$pb" -DCMAKE_BUILD_TYPE=Release -DQS_NATIVE=OFF \
    -DBUILD_TESTING=OFF -DQS_PYTHON=OFF >/dev/null
  cmake --build "$pb" --target quicksand -j "$(nproc)" >/dev/null
  portable=$pb/bin/quicksand
fi
declare -A res
declare -A vals
variants="native:double native:float"
[ -n "$portable" ] && variants="$variants portable:double portable:float"
for r in $(seq "$reps"); do
  for v in $variants; do
    b=${v%%:*}; prec=${v#*:}
    bin=$qs; [ "$b" = portable ] && bin=$portable
    "$bin" run "$root/bench/lbm.toml" --out "$out/lbm-$b-$prec" --quiet --set lattice.precision=$prec 2>/dev/null || true
    vals[$v]="${vals[$v]:-} $(mlups "$out/lbm-$b-$prec/result.json")"
  done
done
for v in $variants; do res[$v]=$(median ${vals[$v]}); done
pvals=()
for r in $(seq "$reps"); do
  line=$(bash "$root/bench/palabos/run.sh" 2>/dev/null | tail -1)
  pvals+=("$(/usr/bin/python3 -c 'import json,sys; print(json.loads(sys.argv[1])["mlups_fluid"])' "$line")")
done
res[palabos]=$(median "${pvals[@]}")
/usr/bin/python3 - "${res[native:double]}" "${res[native:float]}" "${res[palabos]}" "$out/lbm.json" \
  "${res[portable:double]:-}" "${res[portable:float]:-}" <<'PY'
import json, sys
d, f, p, path = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
r = {"quicksand_double_mlups": d, "quicksand_float_mlups": f, "palabos_mlups": p,
     "ratio_quicksand_over_palabos": d / p, "ratio_float_over_double": f / d}
line = (f"LBM 96^3 half-filled, fluid-node MLUPS (median of runs): quicksand double {d:.2f}, float {f:.2f}, "
        f"Palabos {p:.2f};  quicksand/Palabos = {d/p:.2f}, float/double = {f/d:.2f}")
if sys.argv[5]:
    pd, pf = float(sys.argv[5]), float(sys.argv[6])
    r.update(portable_double_mlups=pd, portable_float_mlups=pf,
             ratio_native_over_portable_double=d / pd, ratio_native_over_portable_float=f / pf)
    line += f"\nportable build (QS_NATIVE=OFF): double {pd:.2f}, float {pf:.2f}; native/portable = {d/pd:.2f} (double), {f/pf:.2f} (float)"
json.dump(r, open(path, "w"), indent=2)
print(line)
PY
bash "$root/bench/dem/run.sh" "$build"
