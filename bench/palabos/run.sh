#!/bin/bash
# Palabos side of `make bench`: build (if needed), make the sphere geometry (if
# needed), run the D3Q19 BGK + bounce-back benchmark, print its JSON line on
# stdout (all other messages go to stderr).
#
# Environment overrides:
#   PLB_NP      MPI ranks (default 2: on the 2-core bench machine np 2 is
#               ~1.6x faster than np 1, see bench/palabos/README.md)
#   BENCH_N     box size (default 96)
#   BENCH_STEPS timed steps (default 200)
#   BENCH_WARMUP warm-up steps (default 20)
#   BENCH_FORCE body force along z, lattice units (default 1e-5)
#   PLB_BUILD_DIR build folder (default <repo>/build/palabos-bench)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
die() { echo "palabos run: ERROR: $*" >&2; exit 1; }

np="${PLB_NP:-2}"
n="${BENCH_N:-96}"
steps="${BENCH_STEPS:-200}"
warmup="${BENCH_WARMUP:-20}"
force="${BENCH_FORCE:-1e-5}"
build="${PLB_BUILD_DIR:-$repo/build/palabos-bench}"

command -v mpirun >/dev/null 2>&1 || die "mpirun not found (apt-get install mpi-default-bin)"

exe="$("$here/build.sh" "$build" | tail -n 1)" || die "build failed"
[ -x "$exe" ] || die "build did not produce $exe"
csv="$("$repo/bench/geometry/ensure.sh" "$n" 1 | tail -n 1)" || die "geometry generation failed"

mpiflags=()
[ "$(id -u)" = 0 ] && mpiflags+=(--allow-run-as-root)
cores="$(nproc 2>/dev/null || echo 1)"
[ "$np" -gt "$cores" ] && mpiflags+=(--oversubscribe)

echo "palabos run: mpirun -np $np $exe --csv $csv --n $n --steps $steps --warmup $warmup --force $force" >&2
json="$(mpirun "${mpiflags[@]}" -np "$np" "$exe" --csv "$csv" --n "$n" --steps "$steps" --warmup "$warmup" --force "$force")" \
    || die "plb_bench failed (exit $?)"
json="$(printf '%s\n' "$json" | grep '^{"code":"palabos"' | tail -n 1)"
[ -n "$json" ] || die "plb_bench printed no JSON line"
printf '%s\n' "$json"
# The bench machine is shared: warn when a rank did not get its core.
share="$(printf '%s\n' "$json" | sed -n 's/.*"cpu_share_min":\([0-9.]*\).*/\1/p')"
if [ -n "$share" ] && awk "BEGIN{exit !($share < 0.9)}"; then
    echo "palabos run: WARNING: cpu_share_min=$share < 0.9: another process competed for the cores; this timing is unreliable" >&2
fi
