#!/bin/bash
# The map of where the paper's findings hold (docs/claims_map.md): makes the two banks
# of virtual recordings if they are missing, runs experiments/claims_map.yaml into
# results/ (two experiments of 36 cells x 10 conditions x 10 replicates x 100 agents x
# 500 episodes) and prints its wall time. Then `tools/report results` draws the
# heatmaps, and `tools/report results --readme README.md docs/*.md` writes the README's
# section from them. Build first (cmake --workflow --preset release, or the quick start).
#
#   tools/claims_map.sh            # about 3 minutes on 2 cores
#   tools/claims_map.sh --help
set -euo pipefail
case "${1:-}" in
  "") ;;
  -h | --help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "claims_map: no options but --help (got '$1')" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/.."
irl=build/release/bin/irl
if [[ ! -x $irl ]]; then
  echo "claims_map: error: $irl not found; build first: cmake --workflow --preset release" >&2
  exit 2
fi
[[ -f banks/virtual_speech/manifest.csv ]] || ./tools/make_virtual_bank --out banks/virtual_speech --takes 15
[[ -f banks/virtual_gestures/manifest.csv ]] || ./tools/make_virtual_bank --out banks/virtual_gestures --takes 4
start=$SECONDS
"$irl" run experiments/claims_map.yaml --results results
echo "claims_map: experiments/claims_map.yaml took $((SECONDS - start)) s" >&2
