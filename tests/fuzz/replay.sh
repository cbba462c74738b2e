#!/usr/bin/env bash
# Replays every fuzz target's seeds and regression inputs once, under ASan and UBSan (the fuzz
# preset, clang 15): zero crashes, leaks or undefined behaviour. tests/run.sh calls it.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
ctest --preset fuzz
