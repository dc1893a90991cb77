#!/usr/bin/env bash
# tools/plot.py on a small real run: a PNG comes out for all points, for chosen
# points and per panel; bad input exits with status 2 and writes nothing.
# Usage: plot_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$irl" run "$src/experiments/rl_vs_irl.yaml" run.agents=4 run.episodes=30 \
  'sweep={learner.alpha: [0.3, 0.5]}' --results "$work/results" --quiet > /dev/null
dir="$work/results/rl_vs_irl"
/usr/bin/python3 "$src/tools/plot.py" "$dir" > /dev/null
/usr/bin/python3 "$src/tools/plot.py" "$dir" --points rl+learner.alpha=0.3,irl+learner.alpha=0.3 \
  --window 5 --out "$work/two.png" > /dev/null
/usr/bin/python3 "$src/tools/plot.py" "$dir" --panels learner.alpha --out "$work/panels.png" > /dev/null
for png in "$dir/rl_vs_irl.png" "$work/two.png" "$work/panels.png"; do
  [[ $(head -c 8 "$png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || {
    echo "not a PNG: $png"; exit 1; }
done

expect_bad() {
  local status=0
  /usr/bin/python3 "$src/tools/plot.py" "$@" --out "$work/bad.png" 2> "$work/err" > /dev/null || status=$?
  [[ $status -eq 2 ]] || { echo "expected status 2 for: $*, got $status"; exit 1; }
  [[ ! -e "$work/bad.png" ]] || { echo "a plot was written for: $*"; exit 1; }
  grep -q "plot.py: error:" "$work/err" || { echo "no message for: $*"; cat "$work/err"; exit 1; }
}
expect_bad "$work/nothing"
expect_bad "$dir" --points nosuchpoint
expect_bad "$dir" --window 0
expect_bad "$dir" --panels feedback.theta_min
echo "plot_test: ok"
