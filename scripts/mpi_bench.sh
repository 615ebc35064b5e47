#!/usr/bin/env bash
# Wall time with 1 and 2 MPI ranks of 1 thread each, side by side in one run: a 4-condition
# HUD study (data/bench/hud_four_conditions.json, a fixed phase count per render) and fixed-
# phase renders of the Cornell box; the bytes sent per phase from the render's log. Prints a
# Markdown table for BENCHMARKS.md. Usage: scripts/mpi_bench.sh [BUILD_DIR] [STUDY_PHASES] [RENDER_PHASES]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
PHASES="${2:-16}"
B="$BUILD/apps/imphoton"
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

seconds() {  # wall time of a command, in seconds
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  python3 -c "print(f'{$t1 - $t0:.2f}')"
}
row() {  # tag, name, then the command after the launcher
  local tag="$1" name="$2"
  shift 2
  local one two
  one=$(seconds "$@" -o "$OUT/$tag-one")
  two=$(seconds mpirun -np 2 "$@" -o "$OUT/$tag-two")
  test -e "$OUT/$tag-two" || { echo "mpirun -np 2 $* failed" >&2; exit 1; }
  python3 -c "print(f'| $name | $one | $two | {$one / $two:.2f} |')"
}

echo "| run | 1 rank (s) | 2 ranks (s) | speed-up |"
echo "|---|---|---|---|"
row study "study, 4 conditions, $PHASES + $PHASES phases each" \
  "$B" study "$ROOT/data/bench/hud_four_conditions.json" --phases "$PHASES" --threads 1 --quiet
RPHASES="${3:-64}"
for m in pt cpim; do
  row "$m" "render, Cornell box 320 x 240, $m, $RPHASES phases" \
    "$B" render "$ROOT/data/scenes/cornell.json" --method "$m" --phases "$RPHASES" --width 320 \
    --height 240 --threads 1 --checkpoint 0 --quiet
  python3 - "$OUT/$m-two.log.json" "$m" <<'PY'
import json, sys
log = json.load(open(sys.argv[1]))
n = len(log["phases"])
print(f"|   {sys.argv[2]}: {log['bytes_between_ranks'] / n / 1e6:.2f} MB between the ranks per phase "
      f"({log['bytes_between_ranks'] / n / (320 * 240):.1f} bytes a pixel) | | | |")
PY
done
