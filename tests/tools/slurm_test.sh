#!/usr/bin/env bash
# The cluster path on a real single-node Slurm: start it, submit a small sweep as a
# job array with `irl slurm --submit`, wait for the merge job, check that the merged
# results equal a local run's file for file, and stop Slurm again.
# Usage: slurm_test.sh IRL_EXECUTABLE SOURCE_DIR   (as root, with slurm-wlm and munge)
set -euo pipefail
irl=$1
src=$2
# Where a real Slurm cannot start, say why and skip (ctest's SKIP_RETURN_CODE 77)
# rather than fail: it needs root (slurmd, munged) and the packages.
if [[ $(id -u) -ne 0 ]]; then echo "slurm_test: skipped: needs root to start slurmd and munged"; exit 77; fi
for tool in slurmctld slurmd munged sbatch squeue; do
  command -v "$tool" > /dev/null || { echo "slurm_test: skipped: $tool is not installed (tools/install-deps.sh installs it)"; exit 77; }
done
work=$(mktemp -d)
chmod 755 "$work"  # munged runs as user munge and must reach its socket folder

export IRL_SLURM_DIR=$work/slurm-state
cleanup() {
  "$src/tools/slurm-local.sh" stop > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

# A MaxArraySize of 4, so that the 6 tasks need two arrays, both awaited by the merge job.
IRL_SLURM_MAX_ARRAY_SIZE=4 "$src/tools/slurm-local.sh" start > "$work/start.log" 2>&1 ||
  { cat "$work/start.log"; exit 1; }
export SLURM_CONF=$IRL_SLURM_DIR/slurm.conf

args=("$src/experiments/rl_vs_irl.yaml" run.agents=8 run.episodes=60
      'sweep={learner.alpha: [0.1, 0.3, 0.5]}')
mkdir "$work/local" "$work/cluster"
t0=$(date +%s.%N)
(cd "$work/local" && "$irl" run "${args[@]}" --quiet > /dev/null)
t1=$(date +%s.%N)

cd "$work/cluster"
"$irl" slurm "${args[@]}" --chunk 1 --parallel 2 --submit > submit.log
grep -q "6 points in 6 tasks of 1 (2 arrays)" submit.log || { echo "slurm_test: expected 2 arrays"; exit 1; }
cat submit.log
merge=$(sed -n 's/.*merge job \([0-9][0-9]*\).*/\1/p' submit.log)
[[ -n $merge ]] || { echo "slurm_test: no merge job id"; exit 1; }
for _ in $(seq 600); do
  # Finished: squeue succeeds with nothing to show, or no longer knows the job. Any other
  # error (the controller busy for a moment) is asked again, not taken for the end.
  status=0
  state=$(squeue -h -j "$merge" -o '%T %r' 2>&1) || status=$?
  if ((status != 0)); then
    [[ $state == *"Invalid job id"* ]] && break
    sleep 0.2
    continue
  fi
  [[ -z $state ]] && break
  if [[ $state == *DependencyNeverSatisfied* ]]; then
    echo "slurm_test: an array task failed"; cat results/rl_vs_irl/slurm/logs/* || true; exit 1
  fi
  sleep 0.2
done
t2=$(date +%s.%N)
[[ -z $(squeue -h -j "$merge" 2>/dev/null || true) ]] || { echo "slurm_test: merge job still queued"; exit 1; }
grep -q "merged 6 points" results/rl_vs_irl/slurm/logs/merge_*.out || {
  echo "slurm_test: the merge job did not merge"; cat results/rl_vs_irl/slurm/logs/* || true; exit 1; }
tasks=$(ls results/rl_vs_irl/slurm/logs/ | grep -c -v '^merge' || true)
[[ $tasks -eq 6 ]] || { echo "slurm_test: expected 6 task logs, found $tasks"; exit 1; }


strip() { grep -v -E '^(host|threads|seconds|steps_per_second):' "$1"; }
cd "$work"
status=0
count=0
while IFS= read -r file; do
  count=$((count + 1))
  a="local/$file" b="cluster/$file"
  [[ -f $b ]] || { echo "missing from the cluster run: $file"; status=1; continue; }
  if [[ $file == */metadata.yaml ]]; then
    diff <(strip "$a") <(strip "$b") > /dev/null || { echo "differs: $file"; status=1; }
  else
    cmp -s "$a" "$b" || { echo "differs: $file"; diff "$a" "$b" | head -5; status=1; }
  fi
done < <(cd local && find results -type f | sort)
printf 'slurm_test: %d files compared; local run %.2f s, through Slurm (submit to merged) %.2f s\n' \
  "$count" "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)"
(( status == 0 )) && echo "slurm_test: ok"
exit $status
