#!/usr/bin/env bash
# Installs every Debian package the project needs. Idempotent: packages already
# present are skipped, and apt is not touched at all when nothing is missing.
set -euo pipefail

PACKAGES=(
  # build
  cmake ninja-build g++ pkg-config git
  # compiler back end
  glslang-dev glslang-tools spirv-tools
  # preprocessor
  libboost-wave-dev libboost-atomic-dev libboost-thread-dev libboost-chrono-dev libboost-date-time-dev
  # renderer
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers libglfw3-dev libglm-dev libimgui-dev
  libtinygltf-dev libosd-dev zlib1g-dev
  # image files: the display drivers and texture reading; OpenImageIO (a module
  # loaded on first use) makes textures and reads other formats; xxHash keys made textures
  libtiff-dev libopenexr-dev libpng-dev libxxhash-dev libopenimageio-dev openimageio-tools
  # command line, data
  libcli11-dev nlohmann-json3-dev
  # tests
  libgtest-dev xvfb xauth python3 python3-venv
  # LLVM's FileCheck, which checks the compiler cases' output (LLVM 14, as clang below)
  llvm-14-tools
  # fuzzing (libFuzzer) and sanitizer reports with symbols
  clang libclang-rt-14-dev llvm
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
else
  echo "install_deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The image-comparison tests use FLIP from PyPI (flip-evaluator) with numpy,
# and bench/speed_accuracy charts with matplotlib, in a virtual environment of
# the project's own (.venv, ignored by git), made with Debian's Python.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
if ! "$VENV/bin/python" -c "import flip_evaluator, numpy" 2>/dev/null; then
  echo "install_deps: making $VENV with flip-evaluator and numpy"
  rm -rf "$VENV"
  /usr/bin/python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q --disable-pip-version-check "flip-evaluator==1.7" "numpy<3"
fi
if ! "$VENV/bin/python" -c "import matplotlib" 2>/dev/null; then
  echo "install_deps: adding matplotlib to $VENV"
  "$VENV/bin/pip" install -q --disable-pip-version-check "matplotlib<3.12"
fi
