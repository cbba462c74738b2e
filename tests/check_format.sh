#!/usr/bin/env bash
# The C++ is formatted by the committed .clang-format: a file that is not fails here, naming the
# line (clang-format -i <file> mends it).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(find core cameras bench tests experiments shaders \( -name '*.cpp' -o -name '*.h' \) | sort)
clang-format --dry-run --Werror "${files[@]}"
echo "${#files[@]} files formatted"
