#!/usr/bin/env bash
# Ctrl-C finishes the running phase and writes everything (exit status 130), the run's state
# included; the same command with a longer budget then resumes it.
set -u
BIN="$1"; SCENE="$2"; OUT="$3"
rm -f "$OUT.exr" "$OUT.png" "$OUT.log.json" "$OUT.state"
"$BIN" render "$SCENE" -o "$OUT.exr" --time 60 --target-error 0 --width 64 --height 64 --quiet \
  --resume "$OUT.state" &
pid=$!
sleep 2
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || { echo "exit status $rc, expected 130"; exit 1; }
for f in "$OUT.exr" "$OUT.png" "$OUT.log.json" "$OUT.state"; do
  [ -s "$f" ] || { echo "missing $f"; exit 1; }
done
grep -q '"stop_reason": "interrupted"' "$OUT.log.json" || { echo "log does not say interrupted"; exit 1; }
# Resumed: its clock goes on from the interrupted run's, so a 4 s budget adds about 2 s.
msg="$("$BIN" render "$SCENE" -o "$OUT.exr" --time 4 --target-error 0 --width 64 --height 64 \
  --quiet --resume "$OUT.state")" || { echo "resume failed"; exit 1; }
echo "$msg" | grep -q "resumed), .* (time budget reached)" || { echo "resume did not go on: $msg"; exit 1; }
echo "interrupt test passed"
