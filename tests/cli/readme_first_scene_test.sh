#!/usr/bin/env bash
# The README's first scene is data/scenes/first.json as written, and it renders to the three
# outputs the README lists. Usage: readme_first_scene_test.sh IMPHOTON SOURCE_DIR OUT_DIR
set -euo pipefail
cli="$1" src="$2" out="$3"
mkdir -p "$out"
awk '/^```json$/ {on = 1; next} /^```$/ {if (on) exit} on' "$src/README.md" > "$out/readme_scene.json"
diff -u "$src/data/scenes/first.json" "$out/readme_scene.json" ||
  { echo "README.md's first scene differs from data/scenes/first.json"; exit 1; }
"$cli" render "$out/readme_scene.json" -o "$out/first.exr" --phases 2 --width 32 --height 24 --quiet
for f in first.exr first.png first.log.json; do
  [ -s "$out/$f" ] || { echo "no $f"; exit 1; }
done
grep -aq 'Y.stderr' "$out/first.exr" || { echo "first.exr has no Y.stderr channel"; exit 1; }
grep -q '"method": "cpim"' "$out/first.log.json" || { echo "auto did not choose cpim"; exit 1; }
echo "README first scene renders: first.exr, first.png, first.log.json"
