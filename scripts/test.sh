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
cd "$BUILD_DIR"
ctest --output-on-failure -j2 "$@"
