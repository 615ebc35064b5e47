#!/usr/bin/env bash
# imphoton sunload over a parked day and a drive. Parked at the demo's site on 21 June,
# heading 300°: the sun passes through the HUD's focusing band (behind the car, 55° up) just
# before 11:10 local time — the series is in the acceptance there and concentrates > 10 suns;
# at night it is 0. A drive north then east: one point per waypoint, headings along the
# geodesics (0° then about 90°).
set -euo pipefail
imphoton=$1 scene=$2 route=$3 out=$4
mkdir -p "$out"
"$imphoton" sunload "$scene" --date 2026-06-21 --heading 300 --step-min 10 --photons 20000 \
    --plot "$out/day.svg" > "$out/day.json"
"$imphoton" sunload "$scene" --route "$route" --start 2026-06-21T11:00:00+02:00 --step-min 5 \
    --photons 20000 > "$out/route.json"
# The series traces photons; path tracing is the map's reference and is refused here by name.
if "$imphoton" sunload "$scene" --date 2026-06-21 --method pt > /dev/null 2> "$out/err.txt"; then
    echo "--method pt with --date must fail"; exit 1
fi
grep -qF -- "--method pt: the time series (--date, --route) traces photons; --method applies to the map" "$out/err.txt" \
    || { cat "$out/err.txt"; exit 1; }
python3 - "$out" <<'PY'
import json, os, sys, xml.dom.minidom
out = sys.argv[1]
d = json.load(open(os.path.join(out, "day.json")))
pts = d["points"]
assert len(pts) == 145, len(pts)  # 00:00 to 24:00 every 10 minutes
assert d["luminous_efficacy_lm_per_w"] == 95
hot = [p for p in pts if p["in_acceptance"] and p["concentration"] > 10]
assert hot and all("T10:" in p["time"] or "T11:" in p["time"] for p in hot), [p["time"] for p in hot]
for p in pts:
    if p["sun_elevation_deg"] < 0:
        assert p["mean_w_m2"] == 0 and not p["in_acceptance"], p
top = max(pts, key=lambda p: p["peak_w_m2"])
assert top["peak_w_m2"] > 3 * top["mean_w_m2"] > 0, top  # focused: a hot spot on the panel
svg = xml.dom.minidom.parse(os.path.join(out, "day.svg"))
assert len(svg.getElementsByTagName("polyline")) == 2
r = json.load(open(os.path.join(out, "route.json")))["points"]
assert len(r) == 3, r
assert abs(r[0]["heading_deg"]) < 0.5 and abs(r[1]["heading_deg"] - 90) < 1, r
assert r[2]["time"] == "2026-06-21T11:10:00+02:00", r[2]["time"]
PY
echo "sunload series test passed"
