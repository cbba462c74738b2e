#!/bin/sh
# Walks assimp-testmodels (or the folder given) and captures every mesh of up to 200k triangles
# with the pinhole and with the SPOC (its defaults and the quickstart's settings) at 256^2, as
# the quickstart places its impostor camera. Prints a line per mesh, then the counts: loaded,
# pinhole ok, SPOC ok (defaults), SPOC ok (quickstart), SPOC within 3x the pinhole's capture time.
# Exits 1 when the SPOC misses one of those marks on any mesh the pinhole captured.
set -e
cd "$(dirname "$0")/.."
cmake --build build/release --target model_walk >/dev/null
exec build/release/experiments/model_walk "${1:-/usr/share/assimp/models}" "${2:-}"
