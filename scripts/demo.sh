#!/usr/bin/env bash
# Installs what is missing, builds, and renders the default scene (the Cornell box until the
# HUD scene exists) with a progress bar; prints where the EXR, PNG and log are.
set -euo pipefail
IMPHOTON_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export IMPHOTON_ROOT
source "$IMPHOTON_ROOT/scripts/deps.sh"

BUILD_DIR="${IMPHOTON_BUILD_DIR:-$IMPHOTON_ROOT/build}"
OUT_DIR="${IMPHOTON_OUT_DIR:-$IMPHOTON_ROOT/out}"
imphoton_install_deps
imphoton_configure_build "$BUILD_DIR"
mkdir -p "$OUT_DIR"
"$BUILD_DIR/apps/imphoton" render "$IMPHOTON_ROOT/data/scenes/cornell.json" \
  -o "$OUT_DIR/cornell.exr" --time "${IMPHOTON_DEMO_TIME:-45}" "$@"
