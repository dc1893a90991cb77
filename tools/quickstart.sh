#!/usr/bin/env bash
# The README's first command: installs the Debian packages, builds the release
# preset, makes the speech and gesture banks (unless they exist), runs the paper's
# three experiments (experiments/paper.yaml, five replicates each: the recognisers
# and the affordance network are trained on the way, their predictions cached), the
# perfect-advice baseline with a second generation taught by its agents
# (experiments/robot_teaches_robot.yaml), the simulated trainers
# (experiments/trainers.yaml) and the comparison repeated with three learners
# (experiments/learners.yaml), and writes the figures and a report.
# `tools/report results --check-readme README.md` then compares the README's result
# tables with what this run gave (CI does).
set -euo pipefail
cd "$(dirname "$0")/.."

./tools/install-deps.sh
cmake --preset release
# Only what the quick start runs (the host, every plugin, the gesture bank's tool):
# the tests are built by the README's second command.
cmake --build --preset release --target irl irl_make_gesture_bank
[[ -f banks/speech/manifest.csv ]] || ./tools/make_speech_bank
[[ -f banks/gestures/manifest.csv ]] || ./tools/make_gesture_bank
./build/release/bin/irl run experiments/paper.yaml --results results
# The perfect-advice baseline, saving its agents' Q tables, then a robot taught by one
# of them (two stages), the simulated trainers' dials and three learners (seconds each).
./build/release/bin/irl run experiments/robot_teaches_robot.yaml --results results
./build/release/bin/irl run experiments/trainers.yaml --results results
./build/release/bin/irl run experiments/learners.yaml --results results
./tools/report results

echo
echo "results: $(pwd)/results/{thresholds,modalities,affordances}/  (summary.csv, one folder per point)"
echo "figures: $(pwd)/results/{thresholds,modalities,affordances}.png"
echo "report:  $(pwd)/results/report.md"
