#!/usr/bin/env bash
# The claims map on a tiny grid: both experiments of experiments/claims_map.yaml over 2 x
# 2 cells, 3 replicates of 4 agents, on small virtual banks; tools/report draws the
# heatmaps (a real PNG), writes a table per map with a row per finding over 4 cells, and
# fills the README's claims block; the table's description of where a finding holds is
# checked on comparisons whose verdicts are set by hand.
# Usage: claims_map_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$src/tools/make_virtual_bank" --out banks/virtual_speech --takes 3 > /dev/null
"$src/tools/make_virtual_bank" --out banks/virtual_gestures --takes 2 > /dev/null
tiny=(run.agents=4 run.episodes=30 run.replicates=3 --quiet)
"$irl" run "$src/experiments/claims_map/accuracy.yaml" "${tiny[@]}" \
  "sweep={speech: {feedback.modalities.speech.recognizer.accuracy: [0.6, 1.0]}, gestures: {feedback.modalities.gestures.recognizer.accuracy: [0.6, 1.0]}}" > /dev/null
"$irl" run "$src/experiments/claims_map/calibration.yaml" "${tiny[@]}" \
  "sweep={accuracy: {feedback.modalities.speech.recognizer.accuracy: [0.6, 1.0], feedback.modalities.gestures.recognizer.accuracy: [0.6, 1.0]}, wrong_mean: {feedback.modalities.speech.recognizer.confidence_wrong_mean: [0.7, 0.2], feedback.modalities.gestures.recognizer.confidence_wrong_mean: [0.7, 0.2]}}" > /dev/null
/usr/bin/python3 "$src/tools/report" results > /dev/null 2> report.err || { cat report.err; exit 1; }
for m in claims_accuracy claims_calibration; do
  /usr/bin/python3 "$src/tests/tools/check_png.py" "results/${m}_map.png" 800 400
  grep -q "^| $m: finding | holds (cells) |" results/report.md || { echo "no table of $m"; exit 1; }
  rows=$(grep -c "^| [a-zA-Z].* | [0-4] of 4 | [0-4] | [0-4] | " results/report.md || true)
done
[[ $rows == 12 ]] || { echo "expected 6 findings x 2 maps over 4 cells, found $rows rows"; grep "of 4" results/report.md; exit 1; }
# The README's block, written from these results.
printf '%s\n' '<!-- report:claims -->' '<!-- /report:claims -->' > README.md
/usr/bin/python3 "$src/tools/report" results --readme README.md > /dev/null 2>&1
grep -q "^| claims_calibration: finding" README.md || { echo "no claims block written"; cat README.md; exit 1; }

# Where a finding holds, in words, from verdicts set by hand: holds at speech >= 0.8
# for gestures 0.5 and 0.6, everywhere at gestures 0.7; reversed at one cell.
PYTHONPATH="$src/tools" /usr/bin/python3 - <<'PY'
import claims_map
key_s = "feedback.modalities.speech.recognizer.accuracy"
key_g = "feedback.modalities.gestures.recognizer.accuracy"
holds = {(0.8, 0.5), (0.9, 0.5), (0.8, 0.6), (0.9, 0.6), (0.7, 0.7), (0.8, 0.7), (0.9, 0.7)}
rows = []
for s in (0.7, 0.8, 0.9):
    for g in (0.5, 0.6, 0.7):
        verdict = "a" if (s, g) in holds else "b" if (s, g) == (0.7, 0.5) else "neither"
        rows.append({"comparison": "theta_0_25_vs_0", "a": "multimodal", "b": "irl_theta_0",
                     key_s: str(s), key_g: str(g), "replicates": "10", "difference": "0.1",
                     "replicate_ci95_low": "0", "replicate_ci95_high": "0.2",
                     "agents_ci95_half": "0.01", "a_better_replicates": "9", "verdict": verdict})
assert claims_map.axes(rows) == [[key_s], [key_g]], claims_map.axes(rows)
xs, ys, diff, verdict = claims_map.grid(rows, ["theta_0_25_vs_0"])
text = claims_map.where(xs, ys, verdict, "a", "speech", "gestures")
want = "gestures 0.5–0.6: speech ≥ 0.8; gestures 0.7: speech all"
assert text == want, text
assert claims_map.where(xs, ys, verdict, "b", "speech", "gestures") == "gestures 0.5: speech 0.7"
linked = [dict(r, **{"feedback.modalities.gestures.recognizer.accuracy2": r[key_g]}) for r in rows]
assert len(claims_map.axes(linked)) == 2 and len(claims_map.axes(linked)[1]) == 2
PY
echo "claims map: heatmaps, tables, the README block and where a finding holds"
