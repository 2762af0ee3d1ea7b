#!/bin/bash
# By hand (not part of the test suite): one more collision (N = 20 -> 21) into each
# defaults aggregate of results/validation/N20_far_gap0.5_vs_defaults (seeds 1-30),
# from the same state and the same draw, with engine.far_gap = 1.5 (the default, A),
# 0.5 (B) and 9 (= cutoff_gap: no hold, every pair exact every step, C).
# `--extend` refuses a file whose configuration differs from the run's, so each
# variant extends a copy whose sidecar carries its far_gap.
# Usage: results/validation/far_gap_per_collision/run.sh BINARY WORKDIR [SEEDS (30: seeds 1-30)]
set -euo pipefail
BIN=$(realpath "$1"); W=$2
V=$(realpath "$(dirname "$0")/../N20_far_gap0.5_vs_defaults")
mkdir -p "$W"; cd "$W"
for s in $(seq 1 "${3:-30}"); do
  f=$(printf "A_seed%03d.txt" "$s")
  for v in A:1.5 B:0.5 C:9; do
    name=${v%%:*}; gap=${v##*:}
    /usr/bin/python3 -c "import json; j = json.load(open('$V/$f.json')); j['config']['engine']['far_gap'] = $gap; json.dump(j, open('t${name}_$f.json', 'w'))"
    cp "$V/$f" "t${name}_$f"
    "$BIN" grow --N 21 --seed "$s" --extend "t${name}_$f" --set engine.far_gap=$gap --out "${name}21_$s.txt" --quiet
  done
done
