#!/usr/bin/env bash
# Set-up + build + the main job on the small embedded default configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
mkdir -p out
./build/release/dustagg pair --temperature 1000 | tee out/pair_1000K.json
