#!/usr/bin/env bash
# Regenerates docs/precision.md and results/reference/precision/{cameras,methods,sampled}.csv (a
# few minutes: the method table captures each impostor exactly through Embree).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset ci >/dev/null
cmake --build --preset ci --target precision
mkdir -p results/reference/precision
build/release/experiments/precision docs/precision.md results/reference/precision/cameras.csv \
  results/reference/precision/methods.csv results/reference/precision/sampled.csv
