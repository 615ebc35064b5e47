#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in their own build folder and runs
# each for a bounded time on the seed corpus; fails on any crash, sanitizer report or
# timeout. Usage: run_fuzzers.sh SOURCE_DIR FUZZ_BUILD_DIR SECONDS_PER_FUZZER [NAME ...]
# NAME is scene_json, exr or photometry (all three when none is named); SECONDS 0 only builds.
# The test suite builds once, then runs the three as tests of their own, side by side, with
# IMPHOTON_FUZZ_BUILT=1: the build is there, and three builds of one folder at once would clash.
set -euo pipefail
src="$1" build="$2" seconds="$3"
shift 3
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(scene_json exr photometry)
if ! command -v clang++ > /dev/null; then
  echo "run_fuzzers: clang++ not found (scripts/deps.sh installs clang and libclang-rt-14-dev)" >&2
  exit 1
fi
mkdir -p "$build"
if [ "${IMPHOTON_FUZZ_BUILT:-0}" != 1 ]; then
  # Configured every time (quick once cached), so that a build folder from before a new fuzz
  # target knows it. -O1 with line tables only: what libFuzzer's documentation suggests,
  # symbolized sanitizer reports, and a third less compile time than RelWithDebInfo's -O2 -g.
  # A unity build (eight sources per compile): the headers are parsed and instrumented once
  # per eight files, 67 s on two cores instead of about 130 s; this folder is never edited
  # file by file. (It asks that two files of one library not define helpers of one name in
  # their anonymous namespaces: a rule written once is shared instead.)
  CC=clang CXX=clang++ cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Fuzz \
    -DCMAKE_C_FLAGS_FUZZ="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_FUZZ="-O1 -gline-tables-only" \
    -DCMAKE_UNITY_BUILD=ON -DIMPHOTON_FUZZ=ON -DIMPHOTON_VTK=OFF -DIMPHOTON_TESTS=OFF \
    > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  cmake --build "$build" -j2 --target fuzz_scene_json fuzz_exr fuzz_photometry > "$build/build.log" 2>&1 ||
    { tail -40 "$build/build.log"; exit 1; }
fi
if [ "$seconds" = 0 ]; then
  echo "fuzz targets built in $build"
  exit 0
fi
status=0
for name in "${names[@]}"; do
  case "$name" in
    scene_json) seeds=scene ;;
    exr) seeds=exr ;;
    photometry) seeds=photometry ;;
    *) echo "run_fuzzers: unknown fuzzer '$name' (scene_json, exr or photometry)" >&2; exit 2 ;;
  esac
  corpus="$build/corpus-$name"
  mkdir -p "$corpus"
  # -timeout: one input may take at most 10 s; -rss_limit_mb: no runaway allocation.
  if "$build/tests/fuzz/fuzz_$name" "$corpus" "$src/tests/fuzz/seeds/$seeds" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=8192 -malloc_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$build/crash-$name-" > "$build/fuzz-$name.log" 2>&1; then
    echo "fuzz_$name: ${seconds} s, $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build/fuzz-$name.log" | grep -o '[0-9]*$') runs, corpus $(ls "$corpus" | wc -l) inputs, no crash"
  else
    echo "fuzz_$name: FAILED — see $build/fuzz-$name.log and $build/crash-$name-*" >&2
    tail -30 "$build/fuzz-$name.log" >&2
    status=1
  fi
done
exit $status
