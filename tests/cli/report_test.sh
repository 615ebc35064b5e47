#!/usr/bin/env bash
# The HTML report opens in headless Chromium: a screenshot is taken and the page logs no
# console message (errors from scripts, missing resources).
set -u
BIN="$1"; LOG="$2"; OUT="$3"
"$BIN" report "$LOG" -o "$OUT.html" || { echo "report failed"; exit 1; }
rm -rf "$OUT.profile" "$OUT.png"
timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$OUT.profile" --enable-logging=stderr --v=0 --window-size=1100,1400 \
  --screenshot="$OUT.png" "file://$OUT.html" > "$OUT.chromium.log" 2>&1
[ -s "$OUT.png" ] || { echo "no screenshot"; cat "$OUT.chromium.log"; exit 1; }
if grep -q "CONSOLE" "$OUT.chromium.log"; then
  echo "console messages:"; grep "CONSOLE" "$OUT.chromium.log"; exit 1
fi
grep -q "<h3>Glare</h3>" "$OUT.html" || { echo "no glare table"; exit 1; }
grep -q "data:image/png;base64," "$OUT.html" || { echo "no inline image"; exit 1; }
echo "report test passed"
