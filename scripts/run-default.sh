#!/usr/bin/env bash
# Set-up + build + the main job: grow one aggregate from configs/default.toml
# (30 monomers at 1000 K) and print its structure metrics.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
mkdir -p out
# --resume: an interrupted run goes on, a finished one is kept
./build/release/dustagg grow configs/default.toml --resume
./build/release/dustagg metrics out/default_N30.txt
