#!/usr/bin/env bash
# tools/report on small stand-ins of the paper's three experiments (tests/fixtures/report):
# one table per experiment with a row per point, the figures as real PNGs, a return and
# its interval equal to ones computed here from returns.csv, recogniser accuracies read
# from metadata; bad input exits with status 2 and leaves no report behind.
# Usage: report_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
root="$work/results"

for e in thresholds modalities affordances; do
  "$irl" run "$src/tests/fixtures/report/$e.yaml" --results "$root" --quiet > /dev/null
done
# The metadata of a point delivered through recognisers carries them; fake one.
cat >> "$root/modalities/speech/metadata.yaml" <<'EOF'
feedback:
  delivery: recorded
  integration: "unimodal"
  modalities:
    - name: "speech"
      recognizer: "speech_docks"
      bank: "banks/speech/manifest.csv"
      test_recordings: 630
      accuracy: 0.597000
      above_theta_min: 0.452381
EOF

"$src/tools/report" "$root" > /dev/null
report="$root/report.md"
[[ -s $report ]] || { echo "no report"; exit 1; }

# One section per experiment, with one table row per point.
rows_of() {  # the table rows of section $1
  awk -v s="## $1" '$0 == s {on = 1; next} /^## / {on = 0} on && /^\| `/' "$report" | wc -l
}
for spec in thresholds:5 modalities:4 affordances:8; do
  name=${spec%%:*} want=${spec##*:}
  got=$(rows_of "$name")
  [[ $got -eq $want ]] || { echo "$name: $got table rows, expected $want"; exit 1; }
  grep -qF "![$name]($name.png)" "$report" || { echo "$name: figure not embedded"; exit 1; }
  png="$root/$name.png"
  python3 "$src/tests/tools/check_png.py" "$png" 600 300  # size from IHDR, not blank
done

# The return of a point and its interval over agents, from returns.csv: per agent the
# mean of its last 100 episodes; mean over the 6 agents +- t(0.975, 5) s / sqrt(6).
expected=$(awk -F, 'NR > 1 {s = 0; for (i = NF - 99; i <= NF; ++i) s += $i; m[++n] = s / 100}
  END {for (a = 1; a <= n; ++a) t += m[a]; mean = t / n
       for (a = 1; a <= n; ++a) v += (m[a] - mean) ^ 2
       half = 2.5706 * sqrt(v / (n - 1)) / sqrt(n)
       printf "%.6f %.6f %.6f\n", mean, mean - half, mean + half}' \
  "$root/thresholds/irl_theta_0_25/returns.csv")
shown=$(grep -F '| `irl_theta_0_25`' "$report" | awk -F'|' '{print $3}' | tr -d '[],')
read -r e_mean e_low e_high <<< "$expected"
read -r s_mean s_low s_high <<< "$shown"
awk -v a="$e_mean $e_low $e_high" -v b="$s_mean $s_low $s_high" 'BEGIN {
  split(a, x, " "); split(b, y, " ")
  for (i = 1; i <= 3; ++i) if (y[i] == "" || (x[i] - y[i]) ^ 2 > 0.0006 ^ 2) exit 1 }' || {
  echo "irl_theta_0_25: report shows '$shown', returns.csv gives '$expected'"; exit 1; }

# Recognisers from metadata, and "—" where there are none.
grep -qF "speech: speech_docks 0.597 (630 test, 0.452 above θ_min)" <<< "$(grep -F '| `speech`' "$report")" || {
  echo "recogniser accuracy missing"; grep -F '| `speech`' "$report"; exit 1; }
grep -q '| — |$' <<< "$(grep -F -m1 '| `rl`' "$report")" || { echo "no — for RL's recognisers"; exit 1; }
grep -q "Student-t" "$report" && grep -q "m(1) + 0.9 (max m - m(1))" "$report" || {
  echo "definitions missing"; exit 1; }

# --out elsewhere: the figures are linked relative to the report.
mkdir "$work/elsewhere"
"$src/tools/report" "$root" --out "$work/elsewhere/paper.md" > /dev/null
grep -qF "](../results/affordances.png)" "$work/elsewhere/paper.md" || {
  echo "figure link not relative to --out"; exit 1; }

expect_bad() {  # expect_bad WHAT FOLDER [options]: status 2, a message naming WHAT, no report
  local what=$1 status=0
  shift
  "$src/tools/report" "$@" 2> "$work/err" > /dev/null || status=$?
  if [[ -n ${REPORT_TEST_VERBOSE:-} ]]; then cat "$work/err"; fi
  [[ $status -eq 2 ]] || { echo "expected status 2 for: $*, got $status"; exit 1; }
  grep -q "report: error:.*$what" "$work/err" || { echo "no message naming $what: $(cat "$work/err")"; exit 1; }
  if [[ -d $1 ]] && compgen -G "$1/*report.md*" > /dev/null; then
    echo "a report was left behind for: $*"; exit 1
  fi
  if [[ -d $1 ]] && compgen -G "$1/.report.md*" > /dev/null; then
    echo "a temporary report was left behind for: $*"; exit 1
  fi
}
copy() {  # a copy of the results without report and figures
  rm -rf "$work/$1"
  cp -r "$root" "$work/$1"
  rm -f "$work/$1"/*.md "$work/$1"/*.png
}
expect_bad nothing "$work/nothing"
mkdir "$work/empty"
expect_bad "no experiments" "$work/empty"
expect_bad window "$work/empty" --window 0
copy bad_returns
sed -i '3s/,[^,]*$/,abc/' "$work/bad_returns/modalities/gestures/returns.csv"
expect_bad "modalities/gestures/returns.csv:3" "$work/bad_returns"
copy bad_curve
sed -i '$d' "$work/bad_curve/affordances/irl+affordance.eta=1.0/curve.csv"
expect_bad "irl+affordance.eta=1.0/curve.csv" "$work/bad_curve"
copy short_row
sed -i '5s/,[^,]*$//' "$work/short_row/thresholds/rl/curve.csv"
expect_bad "thresholds/rl/curve.csv:5" "$work/short_row"
copy missing_point
rm -r "$work/missing_point/thresholds/irl_theta_0_5"
expect_bad "irl_theta_0_5" "$work/missing_point"
copy bad_summary
printf 'nopoint,x\n1,2\n' > "$work/bad_summary/modalities/summary.csv"
expect_bad "modalities/summary.csv" "$work/bad_summary"
echo "report_test: ok"
