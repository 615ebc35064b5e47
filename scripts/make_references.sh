#!/usr/bin/env bash
# Long path-tracer runs that the method-agreement tests compare against. Run from the
# repository root after building; writes data/references/<scene>_pt.exr (+ .log.json).
# Usage: scripts/make_references.sh [SECONDS_PER_SCENE] [THREADS]
set -euo pipefail
T="${1:-480}"
THREADS="${2:-1}"
BIN="${IMPHOTON_BIN:-build/apps/imphoton}"
mkdir -p data/references
for s in single_plane cornell glass_sphere mirror_room; do
  size=(--width 128 --height 96)
  [ "$s" = cornell ] && size=(--width 128 --height 128)
  t="$T"
  [ "$s" = single_plane ] && t=$((T / 4))
  [ "$s" = mirror_room ] && t=$((T * 2))
  "$BIN" render "data/scenes/$s.json" --method pt --seed 12345 "${size[@]}" --time "$t" --target-error 0 \
    --threads "$THREADS" -o "data/references/${s}_pt.exr" --log "data/references/${s}_pt.log.json" --quiet
done
# The head-up display at its own size (240 x 120, data/hud/hud.json); the committed one ran
# 600 s on two threads (2026-12-19, 37 200 samples per pixel, after the LCD became s-polarized
# at the windshield by default).
"$BIN" render data/hud/hud.json --method pt --seed 12345 --time $((T * 3 / 2)) --target-error 0 \
  --threads "$THREADS" -o data/references/hud_pt.exr --log data/references/hud_pt.log.json --quiet
# An open street canyon in sunlight (160 x 120, data/scenes/street_canyon.json); the committed
# one ran 600 s on two threads (2026-12-22, 56 472 samples per pixel, estimated error 0.29 %).
"$BIN" render data/scenes/street_canyon.json --method pt --seed 12345 --time $((T * 5 / 4)) --target-error 0 \
  --threads "$THREADS" -o data/references/street_canyon_pt.exr --log data/references/street_canyon_pt.log.json --quiet
# The HUD with the sun focused onto its LCD (240 x 120, data/hud/sun_reflex.json): cpim's, since
# a path tracer reaches the LCD's reflex only by hitting the sun through three specular
# bounces by chance; the committed one ran 2400 s on one thread (2026-12-25).
"$BIN" render data/hud/sun_reflex.json --method cpim --seed 12345 --width 240 --height 120 \
  --time $((T * 5)) --target-error 0 --threads "$THREADS" -o data/references/hud_sun_reflex_cpim.exr \
  --log data/references/hud_sun_reflex_cpim.log.json --quiet
# The HUD at night in its low beams (240 x 120, data/hud/night.json); the committed one ran
# 1800 s on one thread (2026-12-25).
"$BIN" render data/hud/night.json --method pt --seed 12345 --width 240 --height 120 \
  --time $((T * 15 / 4)) --target-error 0 --threads "$THREADS" -o data/references/hud_night_pt.exr \
  --log data/references/hud_night_pt.log.json --quiet
# The EXR headers keep method, seed, samples and time; the per-phase logs are too big to commit.
rm -f data/references/*.png data/references/*.log.json
