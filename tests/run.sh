#!/usr/bin/env bash
# The test command: installs what is missing, builds with warnings as errors, and runs every test
# with the Vulkan validation layer on. Prints CTest's summary; logs stay in build/release/Testing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
export OCCAM_VALIDATION="${OCCAM_VALIDATION:-1}"
ctest --preset ci -j2
