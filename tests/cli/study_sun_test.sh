#!/usr/bin/env bash
# imphoton study with the low evening sun in view (21 June 20:15 at the demo's site, heading
# 299°): the disc is open and 12.9° above the line of sight; its direct eye illuminance is the
# beam through the windshield times the cosine; the fisheye's Ev carries it (the disc added
# exactly, the sky on top); the veiling luminance is at least the CIE disability-glare veil of
# the disc alone; the reflex is reported.
set -euo pipefail
imphoton=$1 study=$2 out=$3
rm -rf "$out"
"$imphoton" study "$study" -o "$out" --quiet
python3 - "$out" <<'PY'
import json, math, os, sys
c = json.load(open(os.path.join(sys.argv[1], "summary.json")))["conditions"][0]
assert c["sun_visible_fraction"] == 1, c
assert abs(c["sun_angle_from_view_deg"] - 12.87) < 0.05, c
# 24 584 lx direct normal (the environment's summary), windshield transmittance 0.87-0.88.
e = c["sun_eye_illuminance_lx"]
assert 24584 * 0.86 * math.cos(math.radians(12.87)) < e < 24584 * 0.89 * math.cos(math.radians(12.87)), e
assert c["eye_illuminance_lx"] > e + 1000, c            # the sky and the scene on top
t = c["sun_angle_from_view_deg"]
f = 10 / t**3 + (5 / t**2 + 0.1 / t) * (1 + (23 / 62.5)**4) + 0.0025
assert c["veiling_luminance_cd_m2"] >= 0.999 * e * f, (c["veiling_luminance_cd_m2"], e * f)
assert c["dgp"] == 1.0, c
assert c["sun_reflex_cd_m2"] >= 0 and "sun_reflex_peak_cd_m2" in c
PY
echo "study sun test passed"
