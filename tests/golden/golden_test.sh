#!/usr/bin/env bash
# The golden test: numbers that must not drift between machines, compilers' flags or
# library versions without anyone noticing. A small gesture bank is synthesised, the
# gesture recogniser and the affordance network trained on it, and a short run with
# recorded gesture advice and the affordance bypass made (tests/golden/golden.yaml);
# the SHA-256 of what each stage produced is compared with tests/golden/expected.txt.
#
#   golden_test.sh IRL_EXECUTABLE SOURCE_DIR            # the test (status 1 on drift)
#   golden_test.sh IRL_EXECUTABLE SOURCE_DIR --update   # rewrite expected.txt
#
# It also runs everything a second time as on a CPU without FMA and AVX2 (glibc's
# GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA, and IRL_MLP_BASELINE for the affordance
# trainer's own AVX2 path, plugins/lib/mlp/fixed_order.h) and requires the same hashes: the
# cross-machine identity that one machine can check. And once more on 4 threads
# instead of 1 (recognition, and one agent per thread), from a cache of its own:
# recorded delivery and the affordance network must not depend on threads either.
#
# A drift means the same commit computes other numbers here than where expected.txt
# was written: glibc picks exp and expf implementations by CPU (FMA or not), a
# compiler flag can contract a multiply-add, a library update can change a default.
# Find out which stage moved first (the list is in pipeline order) before updating.
set -euo pipefail
irl=$(realpath "$1")
src=$(realpath "$2")
update=${3:-}
expected="$src/tests/golden/expected.txt"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

IRL_BUILD_DIR=$(dirname "$(dirname "$irl")") "$src/tools/make_gesture_bank" --out gestures \
  --subjects 3 --train-subjects 2 --takes 2 --threads 1 > /dev/null 2>&1

sha() { sha256sum | cut -c1-16; }

# The pipeline in folder $1 (on $2 threads, default 1), printing one "stage hash" line
# per stage.
stages() {
  local dir=$1
  "$irl" run "$src/tests/golden/golden.yaml" --results "$dir/results" --cache "$dir/cache" --quiet \
    --threads "${2:-1}" \
    feedback.modalities.gestures.bank="$work/gestures/manifest.csv" \
    feedback.modalities.gestures_again.bank="$work/gestures/manifest.csv" \
    feedback.modalities.gestures.recognizer.model_dir="$dir/cache/gestures" \
    feedback.modalities.gestures_again.recognizer.model_dir="$dir/cache/gestures" \
    affordance.cache_dir="$dir/cache/affordance_mlp" > "$dir/run.log" 2>&1
  local points=("$dir/results/golden/fused" "$dir/results/golden/unimodal")
  echo "gesture_bank $(cat gestures/manifest.csv gestures/skeleton/*.csv | sha)"
  # The recogniser's (label, confidence) per test recording: the prediction cache's
  # rows (recording hash, label, confidence, detail), without its header.
  local tsvs
  tsvs=$(find "$dir/cache" -name '*.tsv' | sort)
  [[ $(echo "$tsvs" | wc -w) -eq 1 ]] || { echo "expected one prediction cache file, found: $tsvs" >&2; exit 1; }
  echo "gesture_predictions $(tail -n +2 $tsvs | sha)"
  local nets=("$dir"/cache/affordance_mlp/*.net)
  [[ ${#nets[@]} -eq 1 && -f ${nets[0]} ]] || { echo "expected one trained network in $dir/cache/affordance_mlp" >&2; exit 1; }
  echo "affordance_network $(grep -E '^(final_mse|w1|w2) ' "${nets[0]}" | sha)"
  local p
  for p in "${points[@]}"; do
    echo "returns_$(basename "$p") $(sha < "$p/returns.csv")"
    echo "curve_$(basename "$p") $(sha < "$p/curve.csv")"
  done
}

mkdir native masked threads
stages native > got.txt
stages threads 4 > threads.txt
if ! diff -u --label "1 thread" --label "4 threads" got.txt threads.txt; then
  echo "golden_test: the numbers depend on the number of threads (above)" >&2
  exit 1
fi
# The same on this machine as on one without FMA and AVX2: glibc then runs the other
# builds of its maths functions (the bank tool too, so the bank is made again).
mv gestures gestures.native
GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA IRL_BUILD_DIR=$(dirname "$(dirname "$irl")") \
  "$src/tools/make_gesture_bank" --out gestures --subjects 3 --train-subjects 2 --takes 2 \
  --threads 1 > /dev/null 2>&1
GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA IRL_MLP_BASELINE=1 stages masked > masked.txt
if ! diff -u --label "this machine" --label "as without FMA and AVX2" got.txt masked.txt; then
  echo "golden_test: the numbers depend on the CPU's FMA and AVX2 (above): a libm" \
       "function's result differs between glibc's builds; see core/include/irl/portable_math.h" >&2
  exit 1
fi

if [[ $update == --update ]]; then
  cp got.txt "$expected"
  echo "golden_test: wrote $expected"
  exit 0
fi
if ! diff -u "$expected" got.txt; then
  echo "golden_test: the numbers drifted (above: - expected, + this machine); see the" \
       "comments in $0 before running it with --update" >&2
  exit 1
fi
echo "golden_test: ok ($(wc -l < got.txt) stages identical)"
