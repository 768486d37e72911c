#!/bin/bash
# Regenerate the YADE packing references: 3 seeds at friction 0.5 (the validation's friction),
# one YADE at a time, single-threaded (-j1 is bit-reproducible), then summary.json.
# Friction 0.0 is not a reference: frictionless grains on a frictionless floor never met either
# stop rule (seed 1: 2.7e6 steps, ~17 min, unbalanced force hovering at 4-9e-7 around the 1e-6
# drift threshold, v_rms frozen at 3.4e-5 sqrt(g d_min)); MU="0.5 0" runs it anyway. Scratch (IPython history etc.)
# goes to $QS_SCRATCH or /tmp/quicksand_ref.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
SCR=${QS_SCRATCH:-/tmp/quicksand_ref}/yade_packing
mkdir -p "$SCR"
export IPYTHONDIR="$SCR/ipython" MPLCONFIGDIR="$SCR/mpl"
for mu in ${MU:-0.5}; do
    for seed in 1 2 3; do
        yade -n -x -j1 "$HERE/deposit.py" seed=$seed friction=$mu out="$HERE" > "$SCR/log_seed${seed}_mu${mu}.txt" 2>&1 \
            || { tail -20 "$SCR/log_seed${seed}_mu${mu}.txt"; exit 1; }
        grep '^DONE' "$SCR/log_seed${seed}_mu${mu}.txt"
    done
done
/usr/bin/python3 "$HERE/summarize.py" "$HERE"
