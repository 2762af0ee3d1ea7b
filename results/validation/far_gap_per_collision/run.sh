#!/bin/bash
# By hand (not part of the test suite): one more collision into each grown aggregate TARGET
# (a file with its .json sidecar), from the same state and the same draw (the target's seed),
# with engine.far_gap = 1.5 (the default, A), 0.5 (B) and 9 (= cutoff_gap: no hold, every pair
# exact at every step, C). Writes WORKDIR/{A,B,C}_NAME (NAME: the target's file name) and sidecars.
# `--extend` refuses a file whose configuration differs from the run's, so each variant extends
# a copy whose sidecar carries its far_gap.
# Usage: results/validation/far_gap_per_collision/run.sh BINARY WORKDIR TARGET...
set -euo pipefail
BIN=$(realpath "$1"); W=$2; shift 2
mkdir -p "$W"
for t in "$@"; do
  name=$(basename "$t")
  read -r seed n < <(/usr/bin/python3 -c "import json; j = json.load(open('$t.json')); print(j['seed'], j['N'])")
  for v in A:1.5 B:0.5 C:9; do
    var=${v%%:*}; gap=${v##*:}
    /usr/bin/python3 -c "import json; j = json.load(open('$t.json')); j['config']['engine']['far_gap'] = $gap; json.dump(j, open('$W/target_${var}_$name.json', 'w'))"
    cp "$t" "$W/target_${var}_$name"
    "$BIN" grow --N $((n + 1)) --seed "$seed" --extend "$W/target_${var}_$name" --set engine.far_gap=$gap \
        --out "$W/${var}_$name" --quiet
  done
done
