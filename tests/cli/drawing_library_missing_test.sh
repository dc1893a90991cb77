#!/usr/bin/env bash
# A host without libirl_drawing.so (the quick start builds only what it runs): irl replay
# and irl live say the library is not built and how to build it (status 1, nothing
# else tried), and irl live --help still prints a usage with status 0 instead of
# crashing. The host is copied to a folder of its own, with libirl_core.so beside it
# and no drawing library.
#   drawing_library_missing_test.sh IRL_EXECUTABLE SOURCE_DIR
set -uo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "drawing_library_missing_test: $*"; exit 1; }
mkdir -p "$work/bin" "$work/lib"
cp "$irl" "$work/bin/irl"
cp "$(dirname "$irl")/../lib/libirl_core.so" "$work/lib/"
export LD_LIBRARY_PATH=$work/lib
# grep reads a captured output: `ldd | grep -q` under pipefail fails when grep exits
# at the first match and ldd, still writing, gets SIGPIPE.
grep -q "$work/lib/libirl_core.so" <<< "$(ldd "$work/bin/irl")" || fail "the copy does not use its own libirl_core.so"
for command in replay live; do
  "$work/bin/irl" "$command" "$src/experiments/rl_vs_irl.yaml" > "$work/out.txt" 2> "$work/err.txt"
  status=$?
  ((status == 1)) || fail "irl $command: status $status, not 1: $(cat "$work/err.txt")"
  grep -q "$work/lib/libirl_drawing.so: not built" "$work/err.txt" ||
    fail "irl $command: no 'not built' error: $(cat "$work/err.txt")"
  grep -q "cmake --build --preset release" "$work/err.txt" ||
    fail "irl $command: the error does not say how to build it"
done
"$work/bin/irl" live --help > "$work/out.txt" 2> "$work/err.txt" || fail "irl live --help: status $?"
grep -q "^  live FILE" "$work/out.txt" || fail "irl live --help: no usage: $(cat "$work/out.txt")"
grep -q "the full usage is not available" "$work/out.txt" || fail "irl live --help: no reason"
echo "drawing_library_missing_test: ok"
