#!/usr/bin/env bash
# imphoton sunload end to end on the HUD scene, one round of 5000 photons per direction at
# 5° steps: the JSON has its keys, the map PNG is written, and the physics: the worst sun is
# the one that the concave mirror focuses onto the LCD — from behind (azimuth 165–205°),
# 55° up, the reverse of the beam from the concave mirror to the windshield — and it
# concentrates the beam (peak > 10 suns) on a panel whose mean stays a few suns.
set -euo pipefail
imphoton=$1 scene=$2 out=$3
mkdir -p "$out"
"$imphoton" sunload "$scene" --time 0 --photons-per-round 5000 --quiet \
    -o "$out/map.png" --json "$out/map.json" > "$out/summary.json"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
full = json.load(open(os.path.join(out, "map.json")))
assert s["directions"] == 72 * 19, s["directions"]
assert len(full["cells"]) == s["directions"]
assert s["luminous_efficacy_lm_per_w"] == 95
w = s["worst"]
for k in ("azimuth_deg", "elevation_deg", "concentration", "concentration_stderr", "peak_lx",
          "peak_w_m2", "mean_lx", "reflex_peak_cd_m2"):
    assert k in w, k
assert 165 <= w["azimuth_deg"] <= 205 and w["elevation_deg"] == 55, w
assert w["concentration"] > 10 and w["concentration_stderr"] < 0.3 * w["concentration"], w
assert w["mean_concentration"] < w["concentration"], w
# W/m² from lx with the stated efficacy; the reflex from the stated factor.
assert abs(w["peak_w_m2"] * 95 - w["peak_lx"]) < 1e-6 * w["peak_lx"]
assert abs(w["reflex_peak_cd_m2"] - w["peak_lx"] * s["reflex_cd_m2_per_lx"]) < 1e-6 * w["peak_lx"]
# At the zenith every azimuth is the same sun.
top = [c for c in full["cells"] if c["elevation_deg"] == 90]
assert len({c["concentration"] for c in top}) == 1
assert os.path.getsize(os.path.join(out, "map.png")) > 1000
PY
echo "sunload test passed"
