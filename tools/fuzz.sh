#!/usr/bin/env bash
# Builds the libFuzzer targets (the fuzz preset, build/fuzz), replays every file that
# once crashed one (tests/fuzz/regressions/<target>/), then fuzzes each target for
# SECONDS (default 30) from a copy of its seed corpus (tests/fuzz/corpus/<target>/, with
# tests/fuzz/<target>.dict if there is one; new inputs go to a temporary folder, never
# into the tree), IRL_FUZZ_JOBS (default 2) targets at a time. Prints executions per
# second and runs per target; exits non-zero on any crash, leak, timeout or
# out-of-memory, naming the input that caused it (kept in build/fuzz/artifacts/).
#
#   tools/fuzz.sh [SECONDS]
#
# The experiment target validates against the plugins of build/release if they are
# built (CI builds them first), else against plugins built here.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '1{/^#!/d}; /^#/!q; s/^# \{0,1\}//p' "$0"
  exit 0
fi
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-30}
if ! [[ $seconds =~ ^[0-9]+$ ]]; then
  echo "usage: tools/fuzz.sh [SECONDS]" >&2
  exit 2
fi
build=$root/build/fuzz
targets=(experiment wav skeleton depth manifest network gwr prediction_cache)
start=$(date +%s)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --parallel "${IRL_FUZZ_JOBS:-2}"
plugins=$root/build/release/lib/irl/plugins
if ! compgen -G "$plugins/irl_*.so" >/dev/null; then
  cmake --build "$build" --target irl_plugins --parallel "${IRL_FUZZ_JOBS:-2}"
  plugins=$build/lib/irl/plugins
fi
export IRL_FUZZ_PLUGIN_DIR=$plugins
built=$(date +%s)

work=$(mktemp -d "${TMPDIR:-/tmp}/irl-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/tmp"
export TMPDIR=$work/tmp  # the targets' scratch folders
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
artifacts=$build/artifacts
rm -rf "$artifacts"
failed=()

# Regressions: plain inputs, each must run clean.
for t in "${targets[@]}"; do
  dir=$root/tests/fuzz/regressions/$t
  compgen -G "$dir/*" >/dev/null || continue
  if ! "$build/bin/${t}_fuzz" -runs=1 -timeout=10 -rss_limit_mb=2048 "$dir"/* \
    >"$work/$t.replay.log" 2>&1; then
    tail -n 40 "$work/$t.replay.log" >&2
    echo "fuzz: $t: a regression input fails again (tests/fuzz/regressions/$t/)" >&2
    failed+=("$t (regression)")
  else
    echo "fuzz: $t: $(find "$dir" -type f | wc -l) regression inputs replayed"
  fi
done

# One target: fuzz it from a copy of its corpus; its status goes to $work/$t.status.
fuzz_one() {
  local t=$1 status=0 t0 t1 dict=()
  mkdir -p "$work/corpus/$t" "$artifacts/$t"
  cp "$root/tests/fuzz/corpus/$t"/* "$work/corpus/$t/"
  [[ -f $root/tests/fuzz/$t.dict ]] && dict=(-dict="$root/tests/fuzz/$t.dict")
  t0=$(date +%s)
  (cd "$work" && "$build/bin/${t}_fuzz" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/$t/" "${dict[@]}" \
    "$work/corpus/$t") >"$work/$t.log" 2>&1 || status=$?
  t1=$(date +%s)
  echo "$status $((t1 - t0))" >"$work/$t.status"
}

# As many targets at a time as build jobs (each fuzzer uses one core).
parallel=${IRL_FUZZ_JOBS:-2}
for t in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= parallel)); do wait -n || true; done
  fuzz_one "$t" &
done
wait

printf '%-18s %10s %12s %8s  %s\n' target seconds runs exec/s result
for t in "${targets[@]}"; do
  log=$work/$t.log
  read -r status took <"$work/$t.status"
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  result=ok
  if ((status != 0)); then
    result="FAILED (status $status)"
    failed+=("$t")
  fi
  printf '%-18s %10s %12s %8s  %s\n' "$t" "$took" "${runs:-?}" "${rate:-?}" "$result"
  if ((status != 0)); then
    grep -aE '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|terminate called|  what\(\))' "$log" |
      head -n 8 >&2 || true
    sed -n 's/^.*Test unit written to //p' "$log" | while read -r f; do
      echo "fuzz: $t: crash input: $f (add it to tests/fuzz/regressions/$t/ once fixed)" >&2
    done
    cp "$log" "$artifacts/$t/fuzz.log"
    echo "fuzz: $t: full log: $artifacts/$t/fuzz.log" >&2
  fi
done

end=$(date +%s)
echo "fuzz: build $((built - start)) s, fuzzing $((end - built)) s, total $((end - start)) s"
if ((${#failed[@]} > 0)); then
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi
