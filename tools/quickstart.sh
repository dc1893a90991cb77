#!/usr/bin/env bash
# The README's first command: installs the Debian packages, builds the release
# preset, runs the main experiment and draws its figure.
set -euo pipefail
cd "$(dirname "$0")/.."

./tools/install-deps.sh
cmake --preset release
cmake --build --preset release
./build/release/bin/irl run experiments/rl_vs_irl.yaml --results results
/usr/bin/python3 tools/plot.py results/rl_vs_irl

echo
echo "results: $(pwd)/results/rl_vs_irl/  (summary.csv, one folder per point)"
echo "plot:    $(pwd)/results/rl_vs_irl/rl_vs_irl.png"
