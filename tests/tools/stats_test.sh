#!/usr/bin/env bash
# One statistics implementation: tools/irl_stats.py, which the Python tools (plot.py,
# report, readme_blocks.py) use, gives the intervals irl writes (summary.csv over
# agents, comparisons.csv over paired replicates) on the same runs, for as many agents
# and replicates as reach both branches of the t quantile (few degrees of freedom: its
# table; 8 and more: the Cornish-Fisher expansion).
#   stats_test.sh IRL SOURCE_DIR
set -uo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "stats_test: $*"; exit 1; }
cd "$work"
cat > e.yaml <<'YAML'
name: stats
seed: 7
include: [configs/cleaning_table.yaml, configs/learners/sarsa.yaml]
run: {agents: 2, episodes: 30, max_steps: 30}
trainer: {plugin: oracle}
feedback: {probability: 0.3, delivery: perfect}
conditions:
  rl: {feedback.probability: 0.0}
  irl: {feedback.probability: 0.3}
compare: {advice_helps: [irl, rl]}
sweep: {run.agents: [2, 3, 9, 40]}
YAML
grep -v '^sweep:' e.yaml > replicates.yaml
cp -r "$src/configs" .
"$irl" run e.yaml --results out --quiet > run.txt 2>&1 || fail "irl run: $(cat run.txt)"
"$irl" run replicates.yaml run.replicates=12 run.agents=4 --results reps --quiet > run.txt 2>&1 ||
  fail "irl run replicates: $(cat run.txt)"
/usr/bin/python3 - "$src/tools" <<'PY' || exit 1
import csv, os, sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import plot
from irl_stats import mean_ci

def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))

def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))

checked = 0
for r in rows("out/stats/summary.csv"):
    returns = plot.read_returns(plot.returns_file(os.path.join("out/stats", r["point"])))
    window = int(r["window"])
    mean, low, high = mean_ci(returns[:, -window:].mean(axis=1))
    want = (float(r["return_mean"]), float(r["return_ci95_low"]), float(r["return_ci95_high"]))
    if not all(close(x, y) for x, y in zip((mean, low, high), want)):
        sys.exit(f"stats_test: {r['point']}: Python {(mean, low, high)}, irl {want}")
    checked += 1
if checked != 8:
    sys.exit(f"stats_test: {checked} points in summary.csv, 8 expected")

summary = {r["point"]: float(r["return_mean"]) for r in rows("reps/stats/summary.csv")}
(row,) = rows("reps/stats/comparisons.csv")
diffs = [summary[f"irl+replicate={k}"] - summary[f"rl+replicate={k}"] for k in range(1, 13)]
mean, low, high = mean_ci(diffs)
want = tuple(float(row[k]) for k in ("difference", "replicate_ci95_low", "replicate_ci95_high"))
if not all(close(x, y) for x, y in zip((mean, low, high), want)):
    sys.exit(f"stats_test: comparisons.csv: Python {(mean, low, high)}, irl {want}")
print("stats_test: ok (8 points over agents, 1 comparison over 12 replicates)")
PY
