#!/usr/bin/env bash
# The report's contrast table and `imphoton contrast` read the same image with the same masks
# and the same default observer: the same visibility level (the report once took the glare's
# 25-year observer for visibility too, where contrast takes Adrian's 23).
set -euo pipefail
imphoton=$1 scene=$2 target=$3 background=$4 out=$5
mkdir -p "$out"
"$imphoton" render "$scene" --method pt --width 128 --height 128 --phases 2 --seed 3 \
    -o "$out/cornell.exr" -q > /dev/null
"$imphoton" contrast "$out/cornell.exr" --target "$target" --background "$background" \
    > "$out/contrast.json"
"$imphoton" report "$out/cornell.log.json" --target "$target" --background "$background" \
    -o "$out/report.html" > /dev/null
python3 - "$out" <<'PY'
import json, os, re, sys
out = sys.argv[1]
c = json.load(open(os.path.join(out, "contrast.json")))
html = open(os.path.join(out, "report.html")).read()
row = re.search(r"<th>VL</th><th>visible</th></tr><tr>(.*?)</tr>", html).group(1)
cells = re.findall(r"<td>(.*?)</td>", row)
threshold, vl = float(cells[6]), float(cells[7])
assert threshold == float("%.3g" % c["threshold_delta_l_cd_m2"]), (threshold, c)
assert vl == float("%.3g" % c["visibility_level"]), (vl, c)
PY
echo "report and contrast agree"
