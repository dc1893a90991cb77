#!/usr/bin/env bash
# irl live with OpenNI2's Dummy depth device as the camera (built with OpenNI2 only): it
# streams (frames, none with a person), and SIGTERM stops it cleanly with status 0 (the
# driver's threads must not take the signal, nor crash the exit).
# Usage: depth_camera_test.sh IRL_EXECUTABLE SOURCE_DIR GESTURE_BANK_TOOL
set -euo pipefail
irl=$1
src=$2
bank_tool=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A small gesture bank of its own (the default one is made by the quick start, after the
# tests in CI).
"$bank_tool" --out "$work/bank" --subjects 2 --train-subjects 1 --takes 1 --threads 1 > /dev/null
status=0
timeout --preserve-status -s TERM 240 "$irl" live "$src/experiments/live_gestures.yaml" \
  "feedback.modalities.gestures.bank=$work/bank/manifest.csv" \
  --port 0 --headless --results "$work/results" --depth-camera Dummy \
  > "$work/out.txt" 2> "$work/err.txt" &
pid=$!
# Up to 200 s: the start trains the recognisers (and the affordance network on a cold
# cache), much slower under the sanitizers.
for _ in $(seq 2000); do
  grep -q "a person in" "$work/err.txt" && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.1
done
kill -TERM $pid 2> /dev/null || true
wait $pid || status=$?
cat "$work/err.txt"
[[ $status -eq 0 ]] || { echo "FAIL: irl live exited with status $status" >&2; exit 1; }
grep -Eq ': [1-9][0-9]* frames in [0-9]+ s, a person in 0$' "$work/err.txt" ||
  { echo "FAIL: no status line with frames and no person" >&2; exit 1; }
grep -q '^\[irl\] live: 0 episodes in ' "$work/err.txt" ||
  { echo "FAIL: the session did not end cleanly" >&2; exit 1; }
echo "ok"
