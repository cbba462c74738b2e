#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs experiments/quickstart.toml and prints
# where the report is (results/quickstart/report.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/occam run experiments/quickstart.toml
