#!/usr/bin/env bash
# Every command in tools/ answers --help with its usage on stdout and status 0, also
# before anything is built, and writes nothing where it runs.
#   tools_help_test.sh SOURCE_DIR
set -uo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "tools_help_test: $*"; exit 1; }
cd "$work"
count=0
for tool in "$src"/tools/*; do
  [[ -f $tool && -x $tool ]] || continue
  name=${tool#"$src/"}
  out=$(IRL_BUILD_DIR="$work/no-build" timeout 60 "$tool" --help 2> "$work/err.txt")
  status=$?
  ((status == 0)) || fail "$name --help: status $status: $(cat "$work/err.txt")"
  (($(wc -l <<< "$out") >= 2)) || fail "$name --help: no usage on stdout: $out"
  leftovers=$(ls -A "$work" | grep -v -x -e err.txt)
  [[ -z $leftovers ]] || fail "$name --help wrote $leftovers"
  count=$((count + 1))
done
((count >= 12)) || fail "only $count tools found in $src/tools"
echo "tools_help_test: ok ($count tools)"
