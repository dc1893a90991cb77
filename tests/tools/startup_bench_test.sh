#!/usr/bin/env bash
# tools/startup_bench: one set on experiments/rl_vs_irl.yaml prints its line (validate,
# run, computation, ratio) with numbers that add up, and bad input is refused with
# status 2 before anything runs.
#   startup_bench_test.sh IRL SOURCE_DIR
set -uo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "startup_bench_test: $*"; exit 1; }
out=$("$src/tools/startup_bench" --irl "$irl" --sets 1 --repeat 1 "$src/experiments/rl_vs_irl.yaml") ||
  fail "status $? on a good run"
echo "$out"
re='^set 1: validate ([0-9.]+) ms; run --threads 1 ([0-9.]+) ms; computation ([0-9.]+) ms; run / computation ([0-9.]+)$'
[[ $out =~ $re ]] || fail "unexpected line: $out"
run=${BASH_REMATCH[2]} comp=${BASH_REMATCH[3]} ratio=${BASH_REMATCH[4]}
# The ratio is computed before rounding: the times are shown to 0.05 ms, the ratio to
# 0.005, so it must lie within those bounds of run / computation (a check of the shown
# numbers alone failed about one run in 20).
python3 -c "
import sys
r, c, q = map(float, sys.argv[1:])
low, high = (r - 0.05) / (c + 0.05), (r + 0.05) / (c - 0.05) if c > 0.05 else float('inf')
sys.exit(0 if c > 0 and low - 0.005 - 1e-9 <= q <= high + 0.005 + 1e-9 else 1)" \
  "$run" "$comp" "$ratio" || fail "the ratio $ratio is not $run / $comp"
"$src/tools/startup_bench" --irl "$irl" --sets 1 --repeat 1 /nonexistent.yaml 2> "$work/err.txt"
[[ $? == 2 ]] || fail "a missing experiment: not status 2"
grep -q "/nonexistent.yaml: no such experiment file" "$work/err.txt" ||
  fail "a missing experiment: $(cat "$work/err.txt")"
"$src/tools/startup_bench" --irl /nonexistent/irl --sets 1 2> "$work/err.txt"
[[ $? == 2 ]] || fail "a missing irl: not status 2"
"$src/tools/startup_bench" --irl "$irl" --repeat 0 2> "$work/err.txt"
[[ $? == 2 ]] || fail "--repeat 0: not status 2"
echo "startup_bench_test: ok"
