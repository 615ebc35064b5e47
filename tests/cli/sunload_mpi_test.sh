#!/usr/bin/env bash
# imphoton sunload under mpirun: the map's sun directions traced by two ranks in turn, and a
# parked day's moments handed out to two ranks, give the numbers of one process (all but the
# run time).
set -euo pipefail
mpirun=$1 imphoton=$2 scene=$3 out=$4
mkdir -p "$out"
map="sunload $scene --time 0 --photons-per-round 2000 --azimuth-step 15 --elevation-step 15 --quiet"
day="sunload $scene --date 2026-06-21 --heading 300 --step-min 30 --photons 5000 --quiet"
"$imphoton" $map --json "$out/map1.json" > /dev/null
"$mpirun" -np 2 --oversubscribe "$imphoton" $map --json "$out/map2.json" > /dev/null
"$imphoton" $day > "$out/day1.json"
"$mpirun" -np 2 --oversubscribe "$imphoton" $day > "$out/day2.json"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def load(name):
    d = json.load(open(os.path.join(out, name)))
    d.pop("time_s", None)
    return d
m1, m2 = load("map1.json"), load("map2.json")
assert len(m1["cells"]) == 24 * 7 and m1["cells"] == m2["cells"], "the maps differ"
assert m1 == m2
d1, d2 = load("day1.json"), load("day2.json")
assert len(d1["points"]) == 49 and d1 == d2, "the series differ"
assert any(p["mean_w_m2"] > 0 for p in d1["points"])
PY
echo "sunload mpi test passed"
