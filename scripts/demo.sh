#!/usr/bin/env bash
# Installs what is missing, builds, and renders the default scene — the head-up display in
# daylight (data/hud/hud.json, LED 1600 cd/m²) — with a progress bar: the luminance EXR, a
# false-colour PNG, the HTML report, and the key numbers. IMPHOTON_DEMO_TIME sets the render
# time in seconds (default 60).
set -euo pipefail
IMPHOTON_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export IMPHOTON_ROOT
source "$IMPHOTON_ROOT/scripts/deps.sh"

BUILD_DIR="${IMPHOTON_BUILD_DIR:-$IMPHOTON_ROOT/build}"
OUT_DIR="${IMPHOTON_OUT_DIR:-$IMPHOTON_ROOT/out}/hud-demo"
imphoton_install_deps
imphoton_configure_build "$BUILD_DIR"
mkdir -p "$OUT_DIR"
"$BUILD_DIR/apps/imphoton" study "$IMPHOTON_ROOT/data/hud/demo.json" -o "$OUT_DIR" \
  --time "${IMPHOTON_DEMO_TIME:-60}" "$@"
python3 - "$OUT_DIR" <<'PY'
import json, os, sys
out = sys.argv[1]
c = json.load(open(os.path.join(out, "summary.json")))["conditions"][0]
f = lambda v: "n/a" if v is None else f"{v:.3g}"
print(f"\n{c['name']}: {c['environment']}")
print(f"  symbol {f(c['symbol_luminance_cd_m2'])} cd/m², spot {f(c['spot_luminance_cd_m2'])} cd/m², "
      f"background {f(c['background_luminance_cd_m2'])} cd/m²")
print(f"  symbol contrast ratio {f(c['symbol_contrast_ratio'])}, visibility level {f(c['symbol_visibility_level'])}"
      f" ({'passes' if c['symbol_passes'] else 'fails'})")
print(f"  spot visibility level {f(c['spot_visibility_level'])} ({'noticed' if c['spot_noticed'] else 'not noticed'})")
print(f"  DGP {f(c['dgp'])}")
print(f"luminance image: {os.path.join(out, c['image'])}")
print(f"false colour:    {os.path.join(out, c['false_color'])}")
print(f"report:          {os.path.join(out, 'report.html')}")
PY
