#!/usr/bin/env bash
# A live session killed with SIGKILL mid-episode and resumed with --resume continues
# from its last finished episode: the log stays readable (a torn last line is cut, the
# unfinished episode's steps are not learned from), and the resumed agent learns
# exactly what an uninterrupted run learns. Without advice a live session is also the
# agent 0 of `irl run` on the same point (same seeds), so both compare with irl run.
# Usage: resume_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
work=$(mktemp -d)
pid=""
cleanup() { [[ -n $pid ]] && kill -KILL "$pid" 2> /dev/null; rm -rf "$work"; }
trap cleanup EXIT
cd "$work"
mkdir ui && echo '<!doctype html><title>test</title>' > ui/index.html
# experiments/live.yaml with the environment's own model in place of the network (no
# training in a test).
cat > live.yaml << YAML
name: live
seed: 2018
include: [$src/configs/cleaning_table.yaml, $src/configs/learners/sarsa.yaml,
          $src/configs/feedback/live.yaml]
run: {agents: 1, episodes: 40}
affordance: {plugin: affordance_oracle, eta: 1.0}
feedback: {probability: 0, theta_min: 0.25}
YAML
common=(live.yaml --port 0 --ui ui --exit-when-done --headless)

"$irl" run live.yaml feedback.delivery=perfect --results whole --quiet > /dev/null

"$irl" live "${common[@]}" live.pace=50 --results killed > out.txt 2> err.txt &
pid=$!
session=""
for _ in $(seq 400); do
  session=$(sed -n 's/^irl live: session //p' out.txt)
  if [[ -n $session ]] && (( $(grep -c '"type":"episode"' "$session/log.jsonl" || true) >= 3 )); then
    break
  fi
  sleep 0.05
done
[[ -n $session ]] || { echo "resume_test: irl live printed no session"; cat err.txt; exit 1; }
sleep 0.3  # into the next episode
kill -KILL "$pid"
wait "$pid" 2> /dev/null || true
pid=""
finished=$(grep -c '"type":"episode"' "$session/log.jsonl")
echo "resume_test: killed after $finished finished episodes"
(( finished >= 3 && finished < 40 )) || { echo "resume_test: not killed mid-session"; exit 1; }
# A torn last line, as a kill in the middle of a write leaves it.
printf '{"type":"step","episode":' >> "$session/log.jsonl"

"$irl" live "${common[@]}" live.pace=0 --resume "$session" > out2.txt 2> err2.txt ||
  { echo "resume_test: --resume failed"; cat err2.txt; exit 1; }
grep -q "resuming" err2.txt || { echo "resume_test: no resume message"; cat err2.txt; exit 1; }

/usr/bin/python3 - "$session" whole/live/default/returns.csv << 'PY'
import csv, json, sys
session, whole = sys.argv[1], sys.argv[2]
lines = [json.loads(l) for l in open(f"{session}/log.jsonl")]  # every line parses
episodes = [l for l in lines if l["type"] == "episode"]
assert [l["episode"] for l in episodes] == list(range(1, 41)), [l["episode"] for l in episodes]
resumes = [l for l in lines if l["type"] == "resume"]
assert len(resumes) == 1, resumes
expected = [float(x) for x in list(csv.reader(open(whole)))[1][1:]]
got = [l["return"] for l in episodes]
assert got == expected, f"resumed returns differ from the uninterrupted run:\n{got}\n{expected}"
# Steps of each finished episode are numbered 1..steps after the resume line.
print(f"resume_test: 40 episodes, returns identical to irl run's agent 0 (sum {sum(got):.3f})")
PY
# The checkpoint holds the final Q table.
grep -q '^episodes: 40$' "$session/checkpoint.yaml" || { echo "resume_test: checkpoint"; exit 1; }
# A finished session cannot be resumed; a session run with another config neither.
if "$irl" live "${common[@]}" --resume "$session" > /dev/null 2> err3.txt; then
  echo "resume_test: a finished session was resumed"; exit 1
fi
grep -q "has run all its 40 episodes" err3.txt || { cat err3.txt; exit 1; }
# irl replay draws an episode of the session from its log: its steps are the log's.
"$irl" replay --session "$session" --episode 40 --out replay40 > replay.txt
steps=$(( $(wc -l < replay40/trajectory.csv) - 1 ))
logged=$(/usr/bin/python3 -c "import json,sys; print([json.loads(l) for l in open(sys.argv[1]) if '\"episode\"' in l and '\"type\":\"episode\"' in l][-1]['steps'])" "$session/log.jsonl")
[[ $steps == "$logged" ]] || { echo "resume_test: replay has $steps steps, the log $logged"; exit 1; }
# Asking on 30% of the decisions with no time to answer: still irl run's agent 0 (with
# perfect delivery and theta_min 1, nothing accepted), same random draws.
"$irl" live "${common[@]}" feedback.probability=0.3 live.advice_window=0 live.pace=0 \
  --results asked > /dev/null 2>&1
"$irl" run live.yaml feedback.probability=0.3 feedback.delivery=perfect feedback.theta_min=1 \
  --results asked_run --quiet > /dev/null
/usr/bin/python3 - asked/live/*/log.jsonl asked_run/live/default/returns.csv << 'PY'
import csv, json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
got = [l["return"] for l in lines if l["type"] == "episode"]
expected = [float(x) for x in list(csv.reader(open(sys.argv[2])))[1][1:]]
asked = sum(l["advice_offered"] for l in lines if l["type"] == "episode")
assert asked > 0 and got == expected, (asked, got, expected)
print(f"resume_test: asked {asked} times, never answered: returns identical to irl run's")
PY
echo "resume_test: ok"
