#!/usr/bin/env bash
# The README's first command: installs the Debian packages, builds the release
# preset, makes the speech and gesture banks (unless they exist), runs the paper's
# three experiments (experiments/paper.yaml, five replicates each: the recognisers
# and the affordance network are trained on the way, their predictions cached), the
# same under the paper's protocol, one teacher per replicate
# (experiments/paper_protocol.yaml, ten replicates, banks of its own), the
# perfect-advice baseline with a second generation taught by its agents
# (experiments/robot_teaches_robot.yaml), the simulated trainers
# (experiments/trainers.yaml) and the comparison repeated with three learners
# (experiments/learners.yaml), and writes the figures and a report.
# `tools/report results --check-readme README.md docs/*.md` then compares the result
# tables of the README and docs/ with what this run gave (CI does).
set -euo pipefail
case "${1:-}" in
  "") ;;
  -h | --help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "quickstart: no options but --help (got '$1')" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/.."

# Each phase's wall time, printed as it ends and again at the end (docs/performance.md).
phases=()
phase() {
  local name=$1 start=$SECONDS
  shift
  "$@"
  phases+=("$(printf '  %-22s %4d s' "$name" $((SECONDS - start)))")
  echo "quickstart: $name took $((SECONDS - start)) s" >&2
}
make_banks() {
  [[ -f banks/speech/manifest.csv ]] || ./tools/make_speech_bank
  [[ -f banks/gestures/manifest.csv ]] || ./tools/make_gesture_bank
  # The paper's protocol: 8 takes of every class per speaker and subject (docs/feedback.md).
  [[ -f banks/speech_teacher/manifest.csv ]] || ./tools/make_speech_bank --takes 8 --out banks/speech_teacher
  [[ -f banks/gestures_teacher/manifest.csv ]] || ./tools/make_gesture_bank --takes 8 --out banks/gestures_teacher
}
experiments() {
  ./build/release/bin/irl run experiments/paper.yaml --results results
  ./build/release/bin/irl run experiments/paper_protocol.yaml --results results
  # The perfect-advice baseline, saving its agents' Q tables, then a robot taught by one
  # of them (two stages), the simulated trainers' dials and three learners (seconds each).
  ./build/release/bin/irl run experiments/robot_teaches_robot.yaml --results results
  ./build/release/bin/irl run experiments/trainers.yaml --results results
  ./build/release/bin/irl run experiments/learners.yaml --results results
}
started=$SECONDS

phase "packages" ./tools/install-deps.sh --quickstart
# The packages only the tests need (Chromium, clang, Slurm, Festival; the README's second
# command) are downloaded and installed while the quick start builds and runs, at the
# lowest CPU and I/O priority: the compiler comes first (installing them beside the
# build at normal priority made it 1.6 times as long).
mkdir -p build
nice -n 19 ionice -c 3 ./tools/install-deps.sh --rest > build/install-deps-rest.log 2>&1 &
rest=$!
# A quick start that fails midway says that the background install goes on.
trap 'status=$?; if ((status != 0)) && kill -0 "$rest" 2> /dev/null; then
  echo "quickstart: the test packages are still being installed in the background" \
       "(pid $rest, build/install-deps-rest.log); it finishes on its own" >&2; fi' EXIT
phase "configure" cmake --preset release
# Only what the quick start runs (the host, every plugin, the gesture bank's tool): the
# tests and the drawing library of irl replay and irl live are built by the README's
# second command.
phase "build" cmake --build --preset release --target irl irl_make_gesture_bank
phase "banks" make_banks
# The recognisers and the affordance network are trained, and every prediction is
# decoded and cached, inside the first experiment that needs them.
phase "experiments" experiments
phase "report" ./tools/report results
waited=$SECONDS
if ! wait "$rest"; then
  echo "quickstart: installing the test suite's packages failed (build/install-deps-rest.log):" >&2
  tail -n 20 build/install-deps-rest.log >&2
  exit 1
fi
phases+=("$(printf '  %-22s %4d s' "test packages (wait)" $((SECONDS - waited)))")

echo
echo "quickstart: $((SECONDS - started)) s in all:"
printf '%s\n' "${phases[@]}"
echo
echo "results: $(pwd)/results/{thresholds,modalities,affordances}{,_teacher}/  (summary.csv, one folder per point)"
echo "figures: $(pwd)/results/{thresholds,modalities,affordances}{,_teacher}.png"
echo "report:  $(pwd)/results/report.md"
