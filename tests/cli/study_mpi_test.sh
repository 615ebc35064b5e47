#!/usr/bin/env bash
# imphoton study under mpirun -np 2: the conditions shared by two ranks give the summary of one
# process (every number but the render times, with a fixed phase count per render), both ranks
# render conditions, and a resumed shared study renders only the conditions not finished.
set -euo pipefail
mpirun=$1 imphoton=$2 study=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
"$imphoton" study "$study" -o "$out/one" --phases 2 --threads 1 --quiet > /dev/null
"$mpirun" -np 2 --oversubscribe "$imphoton" study "$study" -o "$out/two" --phases 2 --threads 1 \
  > "$out/two.out" 2> "$out/two.err"
grep -q "4 of 4 conditions" "$out/two.out"
grep -q "imphoton: study: rank 1: " "$out/two.err"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def numbers(path):
    def strip(o):
        if isinstance(o, dict):
            return {k: strip(v) for k, v in o.items() if not k.endswith("time_s")}
        if isinstance(o, list):
            return [strip(x) for x in o]
        return o
    return strip(json.load(open(path)))
one = numbers(os.path.join(out, "one", "summary.json"))
two = numbers(os.path.join(out, "two", "summary.json"))
assert [c["name"] for c in two["conditions"]] == [c["name"] for c in one["conditions"]], two
assert one == two, "the summaries differ"
PY
# Two conditions lost (as if the run had stopped before them): the resumed study renders those.
rm "$out/two/02-"*.result.json "$out/two/04-"*.result.json
"$mpirun" -np 2 --oversubscribe "$imphoton" study "$study" -o "$out/two" --phases 2 --threads 1 \
  --resume > "$out/resumed.out" 2> "$out/resumed.err"
grep -q "4 of 4 conditions (2 kept from before)" "$out/resumed.out"
test "$(grep -c 'finished by an earlier run, kept' "$out/resumed.err")" = 2
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
a = json.load(open(os.path.join(out, "one", "summary.json")))["conditions"]
b = json.load(open(os.path.join(out, "two", "summary.json")))["conditions"]
for x, y in zip(a, b):
    assert x["symbol_luminance_cd_m2"] == y["symbol_luminance_cd_m2"], (x["name"], y["name"])
PY
echo "study mpi test passed"
