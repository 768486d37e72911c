#!/usr/bin/env bash
# make bench: LBM fluid-node MLUPS of quicksand (float and double) next to Palabos on the same
# geometry, against the memory-bandwidth roofline of its own kernel, then the DEM against YADE on
# a fixed step count. Medians of repeated runs; ratios measured in one run, interleaved. Timings
# only: nothing here passes or fails on speed.
#   BENCH_REPS (3), BENCH_PORTABLE=0 (skip the portable build), BENCH_REFERENCE=0 (skip the
#   reference kernel), BENCH_PALABOS=0 (skip Palabos), BENCH_DEM=0 (skip the DEM part)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
qs=$build/bin/quicksand
out=$root/bench/out
mkdir -p "$out"
geo=$(bash "$root/bench/geometry/ensure.sh" 96 1)
reps=${BENCH_REPS:-3}
threads=${OMP_NUM_THREADS:-$(nproc)}  # the LBM runs and the bandwidth kernel use the same threads
median() { /usr/bin/python3 -c 'import sys,statistics; print(statistics.median(float(x) for x in sys.argv[1:]))' "$@"; }
mlups() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["mlups_sweep"])' "$1"; }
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
# The roofline's two halves: a STREAM-like bandwidth kernel (bench/roofline/stream.cpp) and the
# bytes the kernel moves per fluid-node update on this geometry, as the solver reports them
# (bench/roofline/lbm_traffic.cpp, built against this build's libraries).
g++ -O3 -fopenmp -march=native -o "$out/stream" "$root/bench/roofline/stream.cpp"
g++ -O2 -std=c++20 -fopenmp -I"$root/src" -isystem /usr/include/eigen3 -o "$out/lbm_traffic" \
  "$root/bench/roofline/lbm_traffic.cpp" "$build/src/geometry/libqs_geometry.a" "$build/src/lbm/libqs_lbm.a" \
  "$build/src/core/libqs_core.a"
declare -A res
declare -A vals
# native: the default (simd) kernel; reference: the node-by-node kernel it replaced, same binary
# (SchemeChoice::kernel via QS_LBM_KERNEL), so the ratio is the kernel's alone.
variants="native:double native:float"
# single: the native kernel on one thread. Its ratio to the 2-thread rate says what bounds the
# kernel here: a sweep at the bandwidth limit gains little from a second core, one bound by its
# instructions and load latencies gains 2x.
[ "$threads" -gt 1 ] && variants="$variants single:double single:float"
[ "${BENCH_REFERENCE:-1}" = 1 ] && variants="$variants reference:double reference:float"
[ -n "$portable" ] && variants="$variants portable:double portable:float"
rm -f "$out"/stream-*.json
for r in $(seq "$reps"); do
  for v in $variants; do
    b=${v%%:*}; prec=${v#*:}
    bin=$qs; [ "$b" = portable ] && bin=$portable
    kernel=""; [ "$b" = reference ] && kernel=reference
    nt=$threads; [ "$b" = single ] && nt=1
    rm -f "$out/lbm-$b-$prec/result.json"
    OMP_NUM_THREADS=$nt QS_LBM_KERNEL=$kernel "$bin" run "$root/bench/lbm.toml" --out "$out/lbm-$b-$prec" --quiet --overwrite \
      --set lattice.precision=$prec 2>"$out/lbm-$b-$prec.log" || true
    if [ -f "$out/lbm-$b-$prec/result.json" ]; then
      vals[$v]="${vals[$v]:-} $(mlups "$out/lbm-$b-$prec/result.json")"
    else
      echo "bench: $v run failed (no result.json): $(grep -v '^warning' "$out/lbm-$b-$prec.log" | tail -1)" >&2
    fi
  done
  # The bandwidth in the same rounds (a shared machine's load moves both alike).
  OMP_NUM_THREADS=$threads "$out/stream" > "$out/stream-$r.json"
done
for v in $variants; do [ -n "${vals[$v]:-}" ] && res[$v]=$(median ${vals[$v]}); done
[ -n "${res[native:double]:-}" ] && [ -n "${res[native:float]:-}" ] || { echo "bench: the native runs failed" >&2; exit 1; }
/usr/bin/python3 - "$out"/stream-*.json > "$out/stream.json" <<'PY'
import json, statistics, sys
runs = [json.load(open(p)) for p in sys.argv[1:]]
keys = ("copy_gbs", "triad_gbs", "copy_streaming_stores_gbs", "scale_in_place_gbs")
print(json.dumps(dict(runs[0], runs=len(runs), **{k: statistics.median(r[k] for r in runs) for k in keys})))
PY
rm -f "$out"/stream-*.json
for prec in double float; do
  "$out/lbm_traffic" "$geo" 96 $prec bgk halfway_bounce_back > "$out/traffic-$prec.json"
done
pvals=()
if [ "${BENCH_PALABOS:-1}" = 1 ]; then
  for r in $(seq "$reps"); do
    line=$(bash "$root/bench/palabos/run.sh" 2>/dev/null | tail -1)
    pvals+=("$(/usr/bin/python3 -c 'import json,sys; print(json.loads(sys.argv[1])["mlups_fluid"])' "$line")")
  done
  res[palabos]=$(median "${pvals[@]}")
fi
/usr/bin/python3 - "${res[native:double]}" "${res[native:float]}" "${res[palabos]:-}" "$out/lbm.json" \
  "${res[portable:double]:-}" "${res[portable:float]:-}" "${res[reference:double]:-}" "${res[reference:float]:-}" \
  "$out/stream.json" "$out/traffic-double.json" "$out/traffic-float.json" \
  "${res[single:double]:-}" "${res[single:float]:-}" "$threads" <<'PY'
import json, sys
d, f, path = float(sys.argv[1]), float(sys.argv[2]), sys.argv[4]
r = {"quicksand_double_mlups": d, "quicksand_float_mlups": f, "ratio_float_over_double": f / d}
line = f"LBM 96^3 half-filled, fluid-node MLUPS (median of runs): quicksand double {d:.2f}, float {f:.2f}"
if sys.argv[3]:
    p = float(sys.argv[3])
    r.update(palabos_mlups=p, ratio_quicksand_over_palabos=d / p)
    line += f", Palabos {p:.2f};  quicksand/Palabos = {d/p:.2f}"
line += f", float/double = {f/d:.2f}"
if sys.argv[5] and sys.argv[6]:
    pd, pf = float(sys.argv[5]), float(sys.argv[6])
    r.update(portable_double_mlups=pd, portable_float_mlups=pf,
             ratio_native_over_portable_double=d / pd, ratio_native_over_portable_float=f / pf)
    line += f"\nportable build (QS_NATIVE=OFF): double {pd:.2f}, float {pf:.2f}; native/portable = {d/pd:.2f} (double), {f/pf:.2f} (float)"
if sys.argv[7] and sys.argv[8]:
    rd, rf = float(sys.argv[7]), float(sys.argv[8])
    r.update(reference_kernel_double_mlups=rd, reference_kernel_float_mlups=rf,
             ratio_kernel_over_reference_double=d / rd, ratio_kernel_over_reference_float=f / rf)
    line += f"\nreference kernel (node by node, same binary): double {rd:.2f}, float {rf:.2f}; kernel/reference = {d/rd:.2f} (double), {f/rf:.2f} (float)"
if sys.argv[12] and sys.argv[13]:
    sd, sf, nt = float(sys.argv[12]), float(sys.argv[13]), int(sys.argv[14])
    r.update(single_thread_double_mlups=sd, single_thread_float_mlups=sf,
             thread_scaling_double=d / sd, thread_scaling_float=f / sf)
    line += (f"\none thread: double {sd:.2f}, float {sf:.2f}; {nt} threads / 1 = {d/sd:.2f} (double), {f/sf:.2f} (float)"
             f" ({nt:.0f} at a compute or latency bound, near 1 at the bandwidth limit)")
# The roofline: bandwidth / bytes per update, both counted as real traffic. The sweep reads one
# lattice and writes the other with streaming stores, so its bandwidth is that of the copy with
# streaming stores (the same two streams, 16 B per element really moved); without streaming
# stores, STREAM's copy counted with its write-allocate read (24 B per element). The scale in
# place (an in-place sweep's pattern) and STREAM's own counts are reported beside it.
s = json.load(open(sys.argv[9]))
r.update(bandwidth_threads=s["threads"], bandwidth_copy_gbs=s["copy_gbs"], bandwidth_triad_gbs=s["triad_gbs"],
         bandwidth_copy_streaming_stores_gbs=s["copy_streaming_stores_gbs"], bandwidth_scale_in_place_gbs=s["scale_in_place_gbs"])
line += (f"\nbandwidth ({s['threads']} threads, median of {s['runs']}): STREAM copy {s['copy_gbs']:.1f}, triad {s['triad_gbs']:.1f}, "
         f"streaming-store copy {s['copy_streaming_stores_gbs']:.1f}, scale in place {s['scale_in_place_gbs']:.1f} GB/s")
for prec, m, tp in (("double", d, sys.argv[10]), ("float", f, sys.argv[11])):
    t = json.load(open(tp))
    b = t["bytes_per_update"]
    bw = s["copy_streaming_stores_gbs"] if t["streaming_stores"] else 1.5 * s["copy_gbs"]
    roof = bw * 1e9 / b / 1e6
    roof_inplace = s["scale_in_place_gbs"] * 1e9 / b / 1e6
    r.update({f"bytes_per_update_{prec}": b, f"bytes_breakdown_{prec}": {k: t[k] for k in (
                  "populations_read", "populations_written", "write_allocate", "index", "links_read", "mask")},
              f"streaming_stores_{prec}": t["streaming_stores"], f"roofline_bandwidth_gbs_{prec}": bw,
              f"roofline_mlups_{prec}": roof, f"roofline_fraction_{prec}": m / roof,
              f"roofline_fraction_vs_scale_in_place_{prec}": m / roof_inplace,
              f"roofline_fraction_vs_stream_copy_{prec}": m / (s["copy_gbs"] * 1e9 / b / 1e6),
              f"roofline_fraction_vs_stream_triad_{prec}": m / (s["triad_gbs"] * 1e9 / b / 1e6)})
    line += (f"\n{prec}: {b:.0f} B per fluid-node update (populations read {t['populations_read']:.0f} + written "
             f"{t['populations_written']:.0f} + write-allocate {t['write_allocate']:.0f}"
             f"{' (streaming stores)' if t['streaming_stores'] else ''} + pull plan {t['index']:.1f} + links "
             f"{t['links_read']:.1f} + mask {t['mask']:.0f}); roofline {bw:.1f} GB/s / {b:.0f} B = {roof:.1f} MLUPS, "
             f"reached {m:.1f} = {100 * m / roof:.0f} % ({100 * m / roof_inplace:.0f} % of the scale-in-place roofline "
             f"{roof_inplace:.1f})")
json.dump(r, open(path, "w"), indent=2)
print(line)
PY
[ "${BENCH_DEM:-1}" = 1 ] && bash "$root/bench/dem/run.sh" "$build"
exit 0
