#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs experiments/quickstart.toml and prints
# where the report is (results/quickstart/report.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
cmake --preset ci >/dev/null  # the build tests/run.sh makes: one folder, no rebuild between them
cmake --build --preset ci
./build/release/occam run experiments/quickstart.toml
