#!/bin/bash
# Make sure the benchmark sphere CSV exists; print its path on stdout.
#
# Usage: bench/geometry/ensure.sh [N] [SEED]     (defaults: 96, 1)
# Output: <repo>/bench/out/spheres_n<N>_seed<SEED>.csv (diameters 8..16,
# solid fraction 0.5).  Regenerated only when missing or older than the
# generator; written atomically, so concurrent callers are safe.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
n="${1:-96}"
seed="${2:-1}"
die() { echo "geometry: ERROR: $*" >&2; exit 1; }
[ -x /usr/bin/python3 ] || die "/usr/bin/python3 not found (apt-get install python3)"
/usr/bin/python3 -c 'import numpy' 2>/dev/null || die "numpy missing for /usr/bin/python3 (apt-get install python3-numpy)"
out="$repo/bench/out"
mkdir -p "$out"
csv="$out/spheres_n${n}_seed${seed}.csv"
gen="$here/random_spheres.py"
if [ ! -s "$csv" ] || [ "$gen" -nt "$csv" ]; then
    tmp="$(mktemp "$csv.XXXXXX")"
    /usr/bin/python3 "$gen" -n "$n" --seed "$seed" -o "$tmp" >&2 || { rm -f "$tmp"; die "random_spheres.py failed"; }
    mv -f "$tmp" "$csv"
fi
echo "$csv"
