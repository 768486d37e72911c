#!/bin/bash
# Build the Palabos side of the LBM speed benchmark.
#
# Usage: bench/palabos/build.sh [BUILD_DIR]   (default: <repo>/build/palabos-bench)
#
# Debian's libplb-dev 1.5 headers do not compile with g++ 12 as shipped
# (std::vector::assign called with three iterators in
# multiGrid/coarseGridProcessors3D.hh:159).  We therefore copy the installed
# headers into BUILD_DIR/include/palabos at build time and patch that one line
# there; nothing from Palabos is ever written into the source tree.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
build="${1:-$repo/build/palabos-bench}"
mkdir -p "$build"
build="$(cd "$build" && pwd)"

die() { echo "palabos build: ERROR: $*" >&2; exit 1; }

plb_src=/usr/include/palabos
command -v mpicxx >/dev/null 2>&1 || die "mpicxx not found (apt-get install mpi-default-dev)"
[ -f "$plb_src/palabos3D.h" ] || die "$plb_src/palabos3D.h not found (apt-get install libplb-dev)"
[ -d /usr/include/eigen3 ] || die "/usr/include/eigen3 not found (apt-get install libeigen3-dev)"
[ -f /usr/include/tinyxml.h ] || die "/usr/include/tinyxml.h not found (apt-get install libtinyxml-dev)"
ls /usr/lib/*/libplb.so >/dev/null 2>&1 || die "libplb.so not found (apt-get install libplb-dev)"

inc="$build/include"
stamp="$inc/.patched"
target='    indices.assign(indices.begin(),rhs.indices.begin(),rhs.indices.end());'
fixed='    indices.assign(rhs.indices.begin(), rhs.indices.end());'
f="$inc/palabos/multiGrid/coarseGridProcessors3D.hh"

# (Re)make the patched header copy if missing or older than the installed headers.
if [ ! -f "$stamp" ] || [ "$plb_src/palabos3D.h" -nt "$stamp" ]; then
    rm -rf "$inc.tmp"
    mkdir -p "$inc.tmp"
    cp -a "$plb_src" "$inc.tmp/palabos"
    g="$inc.tmp/palabos/multiGrid/coarseGridProcessors3D.hh"
    line159="$(sed -n 159p "$g")"
    if [ "$line159" = "$target" ]; then
        sed -i "159s/.*/$fixed/" "$g"
    elif [ "$line159" = "$fixed" ]; then
        :   # already fixed upstream
    else
        die "unexpected line 159 in $g: '$line159' (Palabos headers changed?)"
    fi
    [ "$(sed -n 159p "$g")" = "$fixed" ] || die "patching $g failed"
    touch "$inc.tmp/.patched"
    rm -rf "$inc"
    mv "$inc.tmp" "$inc"
    echo "palabos build: patched header copy in $inc/palabos" >&2
fi

exe="$build/plb_bench"
src="$here/plb_bench.cpp"
if [ ! -x "$exe" ] || [ "$src" -nt "$exe" ] || [ "$here/build.sh" -nt "$exe" ] || [ "$stamp" -nt "$exe" ]; then
    echo "palabos build: compiling $exe" >&2
    # -w: Palabos 1.5 headers are very noisy under g++ 12.
    mpicxx -std=gnu++17 -O3 -march=native -DNDEBUG -w \
        -DPLB_MPI_PARALLEL -DPLB_USE_POSIX -DPLB_USE_EIGEN \
        -I"$inc/palabos" -I/usr/include/eigen3 \
        -o "$exe.tmp" "$src" -lplb -ltinyxml
    mv "$exe.tmp" "$exe"
fi
echo "$exe"
