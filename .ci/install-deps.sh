#!/usr/bin/env bash
# Installs every dependency of occam from Debian 12 packages. Idempotent: packages already present
# are left alone, so the README's commands can call it every time.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git  # toolchain
  libglm-dev libeigen3-dev                        # math: GLM for graphics types, Eigen for solves
  libvulkan-dev vulkan-validationlayers           # Vulkan loader, headers, Khronos validation layer
  mesa-vulkan-drivers                             # lavapipe, the CPU Vulkan device CI runs on
  glslang-tools glslang-dev spirv-tools           # GLSL -> SPIR-V at build time, spirv-val
  spirv-cross                                     # SPIR-V reflection for the layout test
  libopenexr-dev libpng-dev                       # EXR results and PNG previews
  libembree-dev libtbb-dev                        # ground truth ray tracing
  libassimp-dev assimp-testmodels                 # mesh import and real test meshes
  libtomlplusplus-dev nlohmann-json3-dev          # experiment descriptors, JSON results
  libcli11-dev libfmt-dev                         # command line, formatting
  libmd4c-dev libmd4c-html0-dev                   # the reports' Markdown rendered as HTML
  libgtest-dev libgmock-dev libbenchmark-dev      # tests and benchmarks
  python3-matplotlib python3-numpy                # report plots, the metrics cross-check
  python3-dev pybind11-dev python3-pytest         # the Python module (core/python) and its tests
  python3-pandas python3-tqdm                     # occam.load's DataFrame, occam.run's progress bar
  python3-pil                                     # animated PNG sequences (experiments/sequences.py)
  chromium                                        # opens report.html headless in its test
  python3-openimageio                             # EXR headers read without occam (a CLI test)
  clang-format                                    # the committed .clang-format
  clang-15 libfuzzer-15-dev                       # fuzz targets (libFuzzer, ASan, UBSan)
  slurm-wlm munge                                 # a single-node SLURM for the cluster test
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
