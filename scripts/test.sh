#!/usr/bin/env bash
# Installs what is missing, configures, builds and runs the whole test suite with ctest.
# Idempotent: a second run reinstalls nothing and rebuilds only what changed.
set -euo pipefail
IMPHOTON_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export IMPHOTON_ROOT
source "$IMPHOTON_ROOT/scripts/deps.sh"

BUILD_DIR="${IMPHOTON_BUILD_DIR:-$IMPHOTON_ROOT/build}"
imphoton_install_deps
imphoton_configure_build "$BUILD_DIR"
(cd "$BUILD_DIR" && ctest --output-on-failure -j2 "$@")

# MPI is optional at build time: a second tree without it (and without the VTK layer, to keep
# it short) builds and passes its suite too. IMPHOTON_SKIP_NO_MPI=1 leaves it out.
if [ "${IMPHOTON_SKIP_NO_MPI:-0}" != 1 ]; then
  imphoton_configure_build "$BUILD_DIR-no-mpi" -DIMPHOTON_MPI=OFF -DIMPHOTON_VTK=OFF
  (cd "$BUILD_DIR-no-mpi" && ctest --output-on-failure -j2 "$@")
fi
