#!/usr/bin/env bash
# Installs the Debian 12 packages imphoton needs, and only those that are missing.
# Sourced by demo.sh and test.sh. VTK comes from ParaView 5.11's packages (its bundled VTK
# 9.2), never from libvtk9-dev, which conflicts with python3-paraview.
set -euo pipefail

IMPHOTON_PACKAGES=(
  build-essential cmake pkg-config
  libembree-dev libtbb-dev libopenexr-dev libopencv-dev libgeographiclib-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev
  libnanoflann-dev  # the map-structure benchmark only (tests/bench), header only
  paraview paraview-dev python3-paraview python3-numpy python3-dev
  # ParaView's CMake package (for the plugin) finds these through VTK's modules:
  libopenmpi-dev openmpi-bin libutfcpp-dev liblz4-dev libdouble-conversion-dev
  libexpat1-dev libjpeg-dev liblzma-dev libpng-dev libtiff-dev zlib1g-dev
  chromium
  # The libFuzzer targets of the fuzz test (tests/fuzz/run_fuzzers.sh):
  clang libclang-rt-14-dev
)

imphoton_install_deps() {
  local missing=()
  for p in "${IMPHOTON_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "imphoton: installing missing packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

imphoton_configure_build() {
  local build_dir="$1"
  shift
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S "$IMPHOTON_ROOT" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@"
  fi
  cmake --build "$build_dir" -j2
}
