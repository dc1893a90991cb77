#!/usr/bin/env bash
# A sweep interrupted midway and resumed gives results identical to an uninterrupted
# run (metadata aside from host and timings).
#
# The interrupted state is made by hand, so that the test cannot race a kill against
# the run: five of the twelve points finished (`--points 0-4`), the sixth killed while
# it was being written (a .tmp. folder of a process that is gone) and the third killed
# between write_point's two renames (its result moved aside to .old., no folder of its
# own). `--resume` must restore the third, drop the leftover, run the other seven and
# write the summary. Then a real SIGKILL at an arbitrary moment, whatever it hits, must
# resume to the same results too.
# Usage: resume_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=("$src/experiments/rl_vs_irl.yaml" run.agents=100 run.episodes=2000 run.threads=1
      'sweep={learner.alpha: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}' --quiet)

fail() { echo "resume_test: $*"; exit 1; }

(cd "$work" && mkdir whole && cd whole && "$irl" run "${args[@]}" > /dev/null)

# The same results as the uninterrupted run, file by file.
same_as_whole() {
  local dir=$1 status=0 file a b
  strip() { grep -v -E '^(host|threads|seconds|steps_per_second):' "$1"; }
  while IFS= read -r file; do
    a="$work/whole/$file" b="$dir/$file"
    [[ -f $b ]] || { echo "missing after resume: $file"; status=1; continue; }
    if [[ $file == */metadata.yaml ]]; then
      diff <(strip "$a") <(strip "$b") > /dev/null || { echo "differs: $file"; status=1; }
    else
      cmp -s "$a" "$b" || { echo "differs: $file"; status=1; }
    fi
  done < <(cd "$work/whole" && find results -type f | sort)
  return $status
}

# A process id that is no longer running, as a killed run's would be.
true & dead=$!
wait "$dead"
host=$(hostname | tr / _)

mkdir "$work/planted"
cd "$work/planted"
"$irl" run "${args[@]}" --points 0-4 > /dev/null
exp=results/rl_vs_irl
mapfile -t ids < <(find "$exp" -mindepth 1 -maxdepth 1 -type d ! -name '.*' -printf '%f\n' | sort)
(( ${#ids[@]} == 5 )) || fail "--points 0-4 wrote ${#ids[@]} points: ${ids[*]}"
rm -f "$exp/summary.csv" "$exp/comparisons.csv"  # a killed run writes none
third=${ids[2]}
mv "$exp/$third" "$exp/.old.$third.$host.$dead"
touch "$exp/.old.$third.$host.$dead/restored"  # tells a restored folder from a recomputed one
sixth=$(cd "$work/whole/$exp" && find . -mindepth 1 -maxdepth 1 -type d -printf '%f\n' | sort |
        grep -v -x -F -f <(printf '%s\n' "${ids[@]}") | head -n 1)
mkdir "$exp/.tmp.$sixth.$host.$dead"
echo "half a curve" > "$exp/.tmp.$sixth.$host.$dead/curve.csv"

"$irl" run "${args[@]}" --resume > /dev/null 2> "$work/resume.err"
grep -q "already finished" "$work/resume.err" || { cat "$work/resume.err"; fail "no point was taken as finished"; }
leftovers=$(ls -a "$exp" | grep -E '^\.(tmp|old)\.' || true)
[[ -z $leftovers ]] || fail "leftovers remain: $leftovers"
[[ -f $exp/$third/restored ]] || fail "$third was computed again, not restored from its .old. folder"
same_as_whole "$work/planted" || fail "the planted interruption resumed to other results"
echo "resume_test: planted interruption ok (restored $third, dropped the .tmp. of $sixth)"

# A real SIGKILL, as soon as the first point is in place: mid-run (the whole run takes
# about a second in a release build, so a fixed delay often came after its end).
mkdir "$work/killed"
cd "$work/killed"
"$irl" run "${args[@]}" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 2000); do
  compgen -G "results/rl_vs_irl/[!.]*/" > /dev/null && break
  kill -0 "$pid" 2> /dev/null || break
  sleep 0.005
done
kill -KILL "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
"$irl" run "${args[@]}" --resume > /dev/null 2> "$work/resume2.err" || { cat "$work/resume2.err"; fail "resume after SIGKILL failed"; }
leftovers=$(ls -a results/rl_vs_irl | grep -E '^\.(tmp|old)\.' || true)
[[ -z $leftovers ]] || fail "leftovers remain after SIGKILL: $leftovers"
same_as_whole "$work/killed" || fail "the killed run resumed to other results"
echo "resume_test: ok"
