#!/bin/bash
# By hand (not part of the test suite): one more collision into each grown aggregate TARGET
# (a file with its .json sidecar), from the same state and the same draw (the target's seed),
# with engine.far_gap = 1.5 (the default, A), 0.5 (B) and 9 (= cutoff_gap: no hold, every pair
# exact at every step, C). Writes WORKDIR/{A,B,C}_NAME (NAME: the target's file name) and sidecars.
# `--extend` refuses a file whose configuration differs from the run's, so each variant extends
# a copy whose sidecar carries its far_gap.
# Resumable: a run finished is not run again (--resume), and one stopped goes on from where it
# stopped. With STOP_AT=SECONDS in the environment every run stops, keeping its collision in
# progress, at SECONDS of this script's wall time, and the script exits with status 3: run the
# same command again to go on. VARIANTS="NAME:FAR_GAP[:FAR_REFRESH] ..." in the environment runs
# other settings instead of A, B and C (FAR_REFRESH, if given, also replaces engine.far_refresh),
# e.g. the sensitivity runs of far_gap_per_collision_N50_N100/sensitivity_N100_seed1.
# Usage: [STOP_AT=SECONDS] [VARIANTS=...] results/validation/far_gap_per_collision/run.sh BINARY WORKDIR TARGET...
set -euo pipefail
BIN=$(realpath "$1"); W=$2; shift 2
mkdir -p "$W"
start=$(date +%s.%N)
for t in "$@"; do
  name=$(basename "$t")
  read -r seed n < <(/usr/bin/python3 -c "import json; j = json.load(open('$t.json')); print(j['seed'], j['N'])")
  for v in ${VARIANTS:-A:1.5 B:0.5 C:9}; do
    IFS=: read -r var gap refresh <<< "$v"
    engine="e['far_gap'] = $gap" sets=(--set engine.far_gap=$gap)
    if [[ -n $refresh ]]; then
      engine+="; e['far_refresh'] = $refresh" sets+=(--set engine.far_refresh=$refresh)
    fi
    stop=()
    if [[ -n ${STOP_AT:-} ]]; then
      left=$(/usr/bin/python3 -c "import time; print(f'{max($STOP_AT - (time.time() - $start), 0):.3f}')")
      stop=(--stop-at "$left")
    fi
    /usr/bin/python3 -c "import json; j = json.load(open('$t.json')); e = j['config']['engine']; $engine; json.dump(j, open('$W/target_${var}_$name.json', 'w'))"
    cp "$t" "$W/target_${var}_$name"
    rc=0
    "$BIN" grow --N $((n + 1)) --seed "$seed" --extend "$W/target_${var}_$name" "${sets[@]}" \
        --out "$W/${var}_$name" --quiet --resume "${stop[@]}" || rc=$?
    if [[ $rc == 3 ]]; then
      echo "run.sh: stopped in ${var}_$name; run the same command again to go on" >&2
      exit 3
    fi
    [[ $rc == 0 ]] || exit "$rc"
  done
done
