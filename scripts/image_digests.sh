#!/usr/bin/env bash
# Records tests/baselines/image_digests.tsv: the pixel digests of a fixed list of renders
# (every scene under data/ that renders on its own, and environments of tests/baselines/scenes, with pt, pm and cpim, small and brief)
# that the ImageDigest test holds every later build to. Run it on a commit whose images are
# the intended ones, from a built tree:  scripts/image_digests.sh [BUILD_DIR]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
OUT="$ROOT/tests/baselines/image_digests.tsv"
TMP="$(mktemp)"
trap 'rm -f "$TMP" "$TMP.rows"' EXIT

# scene (relative to the root), then width height phases samples-per-phase seed.
(
  cd "$ROOT"
  for f in data/scenes/*.json data/scenes/analytic/*.json data/validation/*.json data/hud/hud.json \
           tests/cli/data/fisheye_sun.json tests/baselines/scenes/*.json; do
    case "$f" in data/validation/cases.json) continue ;; esac
    for m in pt pm cpim; do echo "$f $m 32 24 2 2 7 0"; done
  done
) > "$TMP"

IMPHOTON_DIGESTS_FILE="$TMP" IMPHOTON_PRINT_DIGESTS=1 \
  "$BUILD/tests/imphoton_digest_tests" --gtest_brief=1 | sed -n 's/^DIGEST //p' > "$TMP.rows"
{
  echo "# Recorded by scripts/image_digests.sh at $(git -C "$ROOT" rev-parse --short HEAD) on $(date -u +%F)."
  echo "# scene method width height phases samples_per_phase seed digest"
  cat "$TMP.rows"
} > "$OUT"
echo "$(grep -vc '^#' "$OUT") digests written to $OUT"
