#!/usr/bin/env bash
# A sweep killed with SIGKILL midway and resumed gives results identical to an
# uninterrupted run (metadata aside from host and timings).
# Usage: resume_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=("$src/experiments/rl_vs_irl.yaml" run.agents=100 run.episodes=2000 run.threads=1
      'sweep={learner.alpha: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}' --quiet)

(cd "$work" && mkdir whole && cd whole && "$irl" run "${args[@]}" > /dev/null)

mkdir "$work/killed"
cd "$work/killed"
"$irl" run "${args[@]}" > /dev/null 2>&1 &
pid=$!
# Kill it once some but not all of the 12 points are written.
for _ in $(seq 600); do
  done_points=$( (find results/rl_vs_irl -mindepth 1 -maxdepth 1 -type d ! -name '.*' 2>/dev/null || true) | wc -l)
  if (( done_points >= 3 )); then break; fi
  sleep 0.05
done
kill -KILL "$pid"
wait "$pid" 2> /dev/null || true
done_points=$(find results/rl_vs_irl -mindepth 1 -maxdepth 1 -type d ! -name '.*' | wc -l)
if (( done_points >= 12 )); then echo "resume_test: the run finished before it was killed"; exit 1; fi
echo "resume_test: killed with $done_points of 12 points written"
[[ ! -e results/rl_vs_irl/summary.csv ]] || { echo "a killed run left a summary"; exit 1; }

"$irl" run "${args[@]}" --resume > /dev/null 2> "$work/resume.err"
grep -q "already finished" "$work/resume.err" || { cat "$work/resume.err"; exit 1; }
if ls -a results/rl_vs_irl | grep -q '^\.tmp\.'; then echo "a temporary folder was left"; exit 1; fi

strip() { grep -v -E '^(host|threads|seconds|steps_per_second):' "$1"; }
cd "$work"
status=0
while IFS= read -r file; do
  a="whole/$file" b="killed/$file"
  [[ -f $b ]] || { echo "missing after resume: $file"; status=1; continue; }
  if [[ $file == */metadata.yaml ]]; then
    diff <(strip "$a") <(strip "$b") > /dev/null || { echo "differs: $file"; status=1; }
  else
    cmp -s "$a" "$b" || { echo "differs: $file"; status=1; }
  fi
done < <(cd whole && find results -type f | sort)
(( status == 0 )) && echo "resume_test: ok"
exit $status
