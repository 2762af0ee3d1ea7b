#!/bin/bash
# By hand (not part of the test suite): collision 100 of the growth benchmark's N = 100 seed 1 once more, from the same
# state and draw, with two more settings of the far-force hold, next to run.sh's A (far_gap 1.5), B (0.5) and C (9, no
# hold), whose outcomes are in this folder too: D far_gap 1.0, E far_gap 0.5 with far_refresh 1e-4 (a third of the
# default's 3e-4). Writes WORKDIR/{D,E}_N100_seed1.txt and sidecars; ~11-12 min of a core each (2026-12-24, Zen 5).
# It is study e's run.sh with these two variants (resumable as that is: a finished run is not run again, a stopped
# one goes on).
# Usage: results/validation/far_gap_per_collision_N50_N100/sensitivity_N100_seed1/run.sh BINARY WORKDIR
set -euo pipefail
HERE=$(dirname "$(realpath "$0")")
VARIANTS="D:1.0:3e-4 E:0.5:1e-4" exec "$HERE/../../far_gap_per_collision/run.sh" "$1" "$2" \
    "$HERE/../../../growth_benchmark_runs/partial/kinetic/N100_seed1.txt"
