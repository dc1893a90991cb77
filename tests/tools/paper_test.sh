#!/usr/bin/env bash
# experiments/paper.yaml end to end at a reduced size: small speech and gesture banks
# are generated, the recognisers and the affordance network trained, the three
# experiments run with recorded multi-modal feedback (3 agents x 30 episodes), and
# tools/report writes the report and the three figures. Checks that every point's
# metadata names the recognisers it was advised through, that the advice counts agree
# with what was offered, and that the report holds a table per experiment.
# Usage: paper_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$(realpath "$1")
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$src/tools/make_speech_bank" --out speech --speakers 2 --train-speakers 1 --snr inf > /dev/null 2>&1
IRL_BUILD_DIR=$(dirname "$(dirname "$irl")") "$src/tools/make_gesture_bank" --out gestures \
  --subjects 3 --train-subjects 2 --takes 2 > /dev/null 2>&1

overrides=(run.agents=3 run.episodes=30 run.replicates=1
           feedback.modalities.speech.bank="$work/speech/manifest.csv"
           feedback.modalities.gestures.bank="$work/gestures/manifest.csv")
"$irl" run "$src/experiments/paper.yaml" --results results --quiet "${overrides[@]}" > run.log

for e in thresholds modalities affordances; do
  [[ -f results/$e/summary.csv ]] || { echo "no summary for $e"; exit 1; }
done
points=$(ls -d results/*/*/ | wc -l)
[[ $points -eq 25 ]] || { echo "expected 25 points, found $points"; exit 1; }

# Every advised point went through both recognisers; RL points through none.
grep -q 'recognizer: "speech_docks"' results/thresholds/irl_theta_0_25/metadata.yaml
grep -q 'recognizer: "gesture_gwr"' results/thresholds/irl_theta_0_25/metadata.yaml
grep -q 'integration: "unimodal"' results/modalities/speech/metadata.yaml
if grep -q '^feedback:' results/thresholds/rl/metadata.yaml; then
  echo "the RL point has a feedback channel"; exit 1
fi
# theta_min 0 accepts more advice than 0.75; accepted never exceeds offered.
accepted() {
  awk -F, -v p="$1" 'NR == 1 {for (i = 1; i <= NF; i++) c[$i] = i} $1 == p {print $c["advice_accepted"] / $c["advice_offered"]}' \
    results/thresholds/summary.csv
}
awk -v a="$(accepted irl_theta_0)" -v b="$(accepted irl_theta_0_75)" 'BEGIN {exit !(a > b && a <= 1)}' ||
  { echo "accepted shares: theta 0 $(accepted irl_theta_0), theta 0.75 $(accepted irl_theta_0_75)"; exit 1; }

# As the quick start: the two-stage suite (rl_vs_irl saving its Q tables, then
# agent_trainer reading one), the trainers and the learners.
"$irl" run "$src/experiments/robot_teaches_robot.yaml" --results results --quiet run.agents=3 run.episodes=30 > /dev/null
"$irl" run "$src/experiments/trainers.yaml" --results results --quiet run.agents=3 run.episodes=30 > /dev/null
"$irl" run "$src/experiments/learners.yaml" --results results --quiet run.agents=3 run.episodes=30 > /dev/null
# And the paper's protocol, one teacher per replicate, on the same small banks: 1 take
# of each class trains (the speech bank has 5, the gesture bank 2).
"$irl" run "$src/experiments/paper_protocol.yaml" --results results --quiet "${overrides[@]}" \
  feedback.train_per_class=1 > /dev/null
grep -q '^  split: teacher$' results/thresholds_teacher/irl_theta_0_25/metadata.yaml ||
  { echo "the protocol's point does not record its split"; exit 1; }
"$src/tools/report" results > /dev/null
for e in thresholds modalities affordances thresholds_teacher; do
  grep -q "^## $e" results/report.md || { echo "no section $e in the report"; exit 1; }
  [[ -f "results/$e.png" ]] || { echo "figure $e.png missing"; exit 1; }
  python3 "$src/tests/tools/check_png.py" "results/$e.png" 600 300  # size from IHDR, not blank
done
grep -q "gesture_gwr" results/report.md

# The experiments' comparisons (compare:): one row per comparison and sweep value.
for e in thresholds:5 modalities:4 affordances:12; do
  rows=$(($(wc -l < "results/${e%%:*}/comparisons.csv") - 1))
  [[ $rows -eq ${e##*:} ]] || { echo "${e%%:*}: $rows comparisons, expected ${e##*:}"; exit 1; }
done
grep -q '^advice_with_affordances,irl_affordances,rl_affordances,0.3,1,' results/affordances/comparisons.csv ||
  { echo "affordances: no comparison at eta 0.3"; cat results/affordances/comparisons.csv; exit 1; }
grep -q "^Comparisons" results/report.md || { echo "no comparisons in the report"; exit 1; }

# The result blocks of the README and of docs/ (each block in whichever file holds it):
# written from the results, then checked against them; a changed number fails the
# check with a diff, and the check changes nothing.
cp "$src/README.md" readme.md
# The claims block needs the claims map's results, which this test does not make
# (tests/tools/claims_map_test.sh writes that block from a tiny map).
sed -i '/^<!-- report:claims/,/^<!-- \/report:claims -->/d' readme.md
mkdir docs
cp "$src"/docs/*.md docs/
pages=(readme.md docs/*.md)
block() { cat "${pages[@]}" | grep -A"$2" "^<!-- report:$1"; }       # NAME LINES
holder() { grep -l "^<!-- report:$1" "${pages[@]}"; }                # the file with block NAME
for b in provenance paper recognisers comparisons rl_vs_irl; do
  grep -q "^<!-- report:$b" readme.md || { echo "readme: no block $b"; exit 1; }
done
for b in trainers agent_trainer learners affordances protocol protocol_recognisers protocol_comparisons; do
  [[ $(holder $b | wc -l) -eq 1 ]] || { echo "block $b is in $(holder $b | wc -l) files, not one"; exit 1; }
done
# The blocks are written and checked without drawing the figures again (--no-figures:
# the same tables, and a report that links no figure).
"$src/tools/report" results --no-figures --readme "${pages[@]}" > /dev/null
if grep -q '\.png)' results/report.md; then echo "--no-figures: the report links a figure"; exit 1; fi
grep -q '^| `irl_theta_0_25` ' results/report.md || { echo "--no-figures: the report has no table"; exit 1; }
grep -q '| thresholds | `irl_theta_0_25` − `rl` |' <<< "$(block comparisons 3)" ||
  { echo "readme: the comparisons block was not written"; block comparisons 3; exit 1; }
grep -q '^| `sarsa_lambda` | -\?[0-9.]* \[' <<< "$(block learners 5)" ||
  { echo "docs: the learners block was not written"; block learners 5; exit 1; }
grep -q '^| `agent_trainer` | -\?[0-9.]* \[' <<< "$(block agent_trainer 5)" ||
  { echo "docs: the agent_trainer block was not written"; block agent_trainer 5; exit 1; }
grep -q '^| `paper` | -\?[0-9.]* \[' <<< "$(block trainers 5)" ||
  { echo "docs: the trainers block was not written"; block trainers 5; exit 1; }
grep -q '^| 0.3 | -\?[0-9.]* \[' <<< "$(block affordances 3)" ||
  { echo "docs: the affordances block was not written"; block affordances 3; exit 1; }
grep -q '^| thresholds_teacher | RL | -\?[0-9.]* \[' <<< "$(block protocol 3)" ||
  { echo "docs: the protocol block was not written"; block protocol 3; exit 1; }
"$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log
grep -q "report: $(holder learners): its result blocks match the results" check.log ||
  { echo "the check does not name the docs page it checked"; cat check.log; exit 1; }
cp -r docs docs.written
sed -i '/^<!-- report:paper/,/^<!-- \/report:paper/ s/| thresholds | RL | -/| thresholds | RL | 9/' readme.md
cp readme.md changed.md
if "$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log 2>&1; then
  echo "the check passed a changed README"; exit 1
fi
grep -q '^-| thresholds | RL | 9' check.log || { echo "no diff line in the check's output"; cat check.log; exit 1; }
cmp -s readme.md changed.md || { echo "--check-readme changed the file"; exit 1; }
# A changed number in a block of a docs page fails too, naming that page.
"$src/tools/report" results --no-figures --readme "${pages[@]}" > /dev/null
trainers=$(holder trainers)
sed -i '/^<!-- report:trainers/,/^<!-- \/report:trainers/ s/^| `rl` | -/| `rl` | 9/' "$trainers"
if "$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log 2>&1; then
  echo "the check passed a changed docs page"; exit 1
fi
grep -q "^--- $trainers (committed)" check.log && grep -q '^-| `rl` | 9' check.log ||
  { echo "the check does not name the changed docs page"; cat check.log; exit 1; }
rm -r docs && cp -r docs.written docs
# One file without blocks is an error; among several it is skipped (docs/method.md has
# none), but not when none of them has any.
printf '# no blocks here\n' > none.md
if "$src/tools/report" results --no-figures --check-readme none.md 2> none.log; then
  echo "a file without blocks passed the check alone"; exit 1
fi
grep -q "none.md: no '<!-- report:NAME -->' blocks" none.log || { echo "unclear error:"; cat none.log; exit 1; }
"$src/tools/report" results --no-figures --check-readme none.md "${pages[@]}" > /dev/null ||
  { echo "a file without blocks among several failed the check"; exit 1; }
if "$src/tools/report" results --no-figures --check-readme none.md docs/method.md 2> none.log; then
  echo "files none of which has blocks passed the check"; exit 1
fi
grep -q "none of none.md, docs/method.md holds" none.log || { echo "unclear error:"; cat none.log; exit 1; }
# Tables made on another release (another provenance line, in the README: it stands for
# the docs pages' blocks too): a moved number of a row that hears the speech bank passes
# and is counted, and so does a comparison's verdict (listed); a moved RL number fails
# and is named.
sed -i '/^<!-- report:provenance/,/^<!-- \/report:provenance/ s/ on [^`]* by / on Another OS 99 by /' readme.md
grep -q "Another OS 99" readme.md || { echo "the provenance block was not rewritten"; grep -A2 'report:provenance' readme.md; exit 1; }
cp readme.md elsewhere.md
sed -i '/^<!-- report:paper/,/^<!-- \/report:paper/ s/^\(| thresholds | IRL, θ_min = 0.25 | \)-\?[0-9.]*/\1-9.999/' readme.md
"$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log 2>&1 ||
  { echo "a moved speech-dependent number failed the check elsewhere"; cat check.log; exit 1; }
grep -q "made elsewhere" check.log && grep -q " 1 of the rows that hear the speech bank moved" check.log ||
  { echo "the check elsewhere does not say what moved"; cat check.log; exit 1; }
cp elsewhere.md readme.md
affordances=$(holder affordances)
sed -i '/^<!-- report:affordances/,/^<!-- \/report:affordances/ s/^\(| 0.3 | [^|]* | \)-\?[0-9.]*/\1-9.999/' "$affordances"
"$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log 2>&1 ||
  { echo "a moved speech-dependent number of a docs page failed the check elsewhere"; cat check.log; exit 1; }
grep -q "report: $affordances: its tables were made elsewhere" check.log ||
  { echo "the docs page was not checked as made elsewhere"; cat check.log; exit 1; }
sed -i '/^<!-- report:trainers/,/^<!-- \/report:trainers/ s/^| `rl` | -/| `rl` | 9/' "$trainers"
if "$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log 2>&1; then
  echo "the check elsewhere passed a changed trainers row"; exit 1
fi
grep -q "$trainers:[0-9]*: block 'trainers': a cell that does not depend on the speech bank differs" check.log ||
  { echo "the check elsewhere does not name the trainers row"; cat check.log; exit 1; }
rm -r docs && cp -r docs.written docs
sed -i '/^<!-- report:paper/,/^<!-- \/report:paper/ s/| thresholds | RL | -/| thresholds | RL | 9/' readme.md
if "$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log 2>&1; then
  echo "the check elsewhere passed a changed RL row"; exit 1
fi
grep -q "block 'paper': a cell that does not depend on the speech bank differs" check.log ||
  { echo "the check elsewhere does not name the RL row"; cat check.log; exit 1; }
cp elsewhere.md readme.md
sed -i '/^<!-- report:comparisons/,/^<!-- \/report:comparisons/ s/^\(| modalities | `multimodal` − `speech` |.*\)| [^|]* |$/\1| `zzz` |/' readme.md
if ! cmp -s readme.md elsewhere.md; then
  "$src/tools/report" results --no-figures --check-readme "${pages[@]}" > check.log 2>&1 ||
    { echo "the check elsewhere failed a moved verdict of a comparison that hears the speech bank"; cat check.log; exit 1; }
  grep -q "the verdict of .* moved: \`zzz\` -> " check.log ||
    { echo "the check elsewhere does not list the moved verdict"; cat check.log; exit 1; }
fi
cp elsewhere.md readme.md
# rl_vs_irl's block needs that experiment: a clear error naming the file and line.
if "$src/tools/report" results/thresholds --no-figures --check-readme "${pages[@]}" 2> missing.log; then
  echo "a results root without the paper passed the check"; exit 1
fi
grep -q "readme.md:[0-9]*: block 'paper' needs the experiment 'modalities'" missing.log ||
  { echo "unclear error for a missing experiment:"; cat missing.log; exit 1; }

# Three replicates of the threshold experiment: points of their own, each its own draw
# of the banks (the gesture bank's 3 subjects split anew), summarised over replicates.
"$irl" run "$src/experiments/thresholds.yaml" --results replicated --quiet "${overrides[@]}" \
  run.replicates=3 > /dev/null
points=$(ls -d replicated/thresholds/*/ | wc -l)
[[ $points -eq 15 ]] || { echo "expected 15 replicate points, found $points"; exit 1; }
grep -q ",replicate,.*,replicates,replicate_mean,replicate_ci95_low,replicate_ci95_high$" <<< "$(head -1 replicated/thresholds/summary.csv)" ||
  { echo "summary.csv lacks the replicate columns"; head -1 replicated/thresholds/summary.csv; exit 1; }
splits=$(for r in 1 2 3; do grep -A4 'name: "gestures"' "replicated/thresholds/irl_theta_0+replicate=$r/metadata.yaml" | grep accuracy; done | sort -u | wc -l)
echo "paper_test: replicates' gesture accuracies: $splits distinct of 3"
"$src/tools/report" replicated > /dev/null
grep -q "^Over replicates" replicated/report.md || { echo "no table over replicates"; exit 1; }
grep -q '| `irl_theta_0_25` (IRL, θ_min = 0.25) | 3 |' replicated/report.md ||
  { echo "the table over replicates lacks irl_theta_0_25 with 3 replicates"; exit 1; }
echo "paper_test: ok"
