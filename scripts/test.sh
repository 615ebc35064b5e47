#!/usr/bin/env bash
# Installs what is missing, configures, builds and runs the test suite with ctest.
# Idempotent: a second run reinstalls nothing and rebuilds only what changed.
#
#   scripts/test.sh                  the whole suite (what CI runs)
#   scripts/test.sh unit scene       only the tests with one of these labels: a quick local loop
#   scripts/test.sh -- -R Furnace    anything after -- goes to ctest as it is
#
# Labels: unit, scene, method, digest, cli, vtk, mpi, nompi, fuzz (and the finer sky, analysis,
# io, sun, hud, validate, python, paraview); `ctest --print-labels` in the build folder lists them.
set -euo pipefail
IMPHOTON_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export IMPHOTON_ROOT
source "$IMPHOTON_ROOT/scripts/deps.sh"

labels=()
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --) shift; ctest_args+=("$@"); break ;;
    -h|--help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) ctest_args+=("$1") ;;
    *) labels+=("$1") ;;
  esac
  shift
done
if [ ${#labels[@]} -gt 0 ]; then
  regex="^($(IFS='|'; echo "${labels[*]}"))\$"
  ctest_args=(-L "$regex" "${ctest_args[@]}")
fi

BUILD_DIR="${IMPHOTON_BUILD_DIR:-$IMPHOTON_ROOT/build}"
imphoton_install_deps
imphoton_configure_build "$BUILD_DIR"
# The build without MPI and VTK is tested inside this tree (label nompi, tests/CMakeLists.txt).
# Three tests at a time on two cores: many are short, single-threaded or waiting on a process
# start, and a third keeps the cores busy (measured: 190 s for the suite against 273 s with
# two at a time; four gain nothing more).
(cd "$BUILD_DIR" && ctest --output-on-failure -j3 "${ctest_args[@]}")
