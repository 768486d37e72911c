#!/bin/bash
# PFV flow through the seed-1, friction-0.5 packing; keeps a copy of the spheres CSV it used.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
SCR=${QS_SCRATCH:-/tmp/quicksand_ref}/yade_pfv_flow
mkdir -p "$SCR"
export IPYTHONDIR="$SCR/ipython" MPLCONFIGDIR="$SCR/mpl"
cp "$HERE/../packing/spheres_seed1_mu0.5.csv" "$HERE/spheres_seed1_mu0.5.csv"
yade -n -x -j1 "$HERE/pfv_flow.py" spheres="$HERE/spheres_seed1_mu0.5.csv" dp=1.0 out="$HERE" > "$SCR/log.txt" 2>&1 \
    || { tail -30 "$SCR/log.txt"; exit 1; }
grep '^DONE' "$SCR/log.txt"
