#!/usr/bin/env bash
# The bash completion offers the commands, a command's options and experiment files.
# Usage: completion_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
source "$src/tools/completion/irl.bash"
fail() { echo "completion_test: $*"; exit 1; }
complete_words() {  # complete_words WORD... : COMPREPLY for the last word
  COMP_WORDS=("$irl" "$@")
  COMP_CWORD=$#
  COMPREPLY=()
  _irl
  printf '%s\n' "${COMPREPLY[@]}"
}
[[ $(complete_words sl) == slurm ]] || fail "sl -> $(complete_words sl)"
[[ $(complete_words r | sort | tr '\n' ' ') == "recognizer replay run " ]] || fail "r -> $(complete_words r)"
grep -qx -- --threads <<< "$(complete_words run x.yaml --thr)" || fail "run --thr"
grep -qx -- --submit <<< "$(complete_words slurm x.yaml --sub)" || fail "slurm --sub"
grep -qx bench <<< "$(complete_words help be)" || fail "help be"
cd "$src"
grep -qx experiments/rl_vs_irl.yaml <<< "$(complete_words run experiments/rl_)" || fail "run experiments/rl_"
echo "completion_test: ok"
