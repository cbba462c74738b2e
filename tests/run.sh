#!/usr/bin/env bash
# The test command: installs what is missing, builds with warnings as errors, replays the fuzz
# targets' inputs under the sanitizers, and runs every test with the Vulkan validation layer on. Prints CTest's summary; logs stay in build/release/Testing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
# The fuzz targets' seeds and regression inputs, once each under ASan and UBSan (clang 15).
bash tests/fuzz/replay.sh
export OCCAM_VALIDATION="${OCCAM_VALIDATION:-1}"
ctest --preset ci -j2
