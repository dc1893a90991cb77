#!/usr/bin/env bash
# run.returns_format: npy end to end: the same run written as returns.csv and as
# returns.npy; numpy reads the .npy as the CSV's values rounded to float32; curve.csv
# is the same file; summary.csv agrees to float32 precision and is what irl merge computes
# from the files; irl merge, tools/plot.py and
# tools/report read it; a damaged .npy is refused by merge with status 2 and its name.
# Usage: npy_returns_test.sh IRL_EXECUTABLE SOURCE_DIR
set -euo pipefail
irl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for format in csv npy; do
  "$irl" run "$src/experiments/rl_vs_irl.yaml" run.agents=5 run.episodes=120 \
    "run.returns_format=$format" --results "$work/$format" --quiet > /dev/null
done
c="$work/csv/rl_vs_irl"
n="$work/npy/rl_vs_irl"
for point in rl irl; do
  [[ -f "$n/$point/returns.npy" && ! -e "$n/$point/returns.csv" ]] || {
    echo "$point: expected returns.npy alone"; ls "$n/$point"; exit 1; }
  cmp "$c/$point/curve.csv" "$n/$point/curve.csv" || { echo "$point: curve.csv differs"; exit 1; }
done

/usr/bin/python3 - "$c" "$n" << 'PY'
import csv, sys
import numpy as np
c, n = sys.argv[1:]
for point in ("rl", "irl"):
    a = np.load(f"{n}/{point}/returns.npy")
    assert a.dtype == np.float32 and a.shape == (5, 120), (a.dtype, a.shape)
    with open(f"{c}/{point}/returns.csv") as f:
        rows = list(csv.reader(f))[1:]
    expected = np.array([[float(x) for x in r[1:]] for r in rows], dtype=np.float32)
    assert np.array_equal(a, expected), point
def summary(root):
    with open(f"{root}/summary.csv") as f:
        return {r["point"]: r for r in csv.DictReader(f)}
sc, sn = summary(c), summary(n)
for point in ("rl", "irl"):
    for key in ("return_mean", "return_ci95_low", "return_ci95_high"):
        assert abs(float(sc[point][key]) - float(sn[point][key])) < 1e-6, (point, key)
    for key in ("agents", "episodes", "success", "steps"):
        assert sc[point][key] == sn[point][key], (point, key)
PY

# irl run summarises a point from memory; irl merge recomputes the same summary from
# the files, in both formats.
for d in "$c" "$n"; do
  cp "$d/summary.csv" "$work/summary.before"
  rm "$d/summary.csv"
  "$irl" merge "$d" > /dev/null
  cmp "$work/summary.before" "$d/summary.csv" || { echo "merge of $d: another summary"; exit 1; }
done

/usr/bin/python3 "$src/tools/plot.py" "$n" --out "$work/npy.png" > /dev/null
[[ $(head -c 8 "$work/npy.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || {
  echo "plot.py: not a PNG"; exit 1; }
/usr/bin/python3 "$src/tools/report" "$work/npy" > "$work/report.out"
grep -q "irl" "$work/npy/report.md" || { echo "report: no irl row"; cat "$work/report.out"; exit 1; }

# A cut .npy: merge names it and writes no summary.
truncate -s -4 "$n/irl/returns.npy"
rm "$n/summary.csv"
status=0
"$irl" merge "$n" > /dev/null 2> "$work/err" || status=$?
[[ $status -eq 2 ]] || { echo "merge of a cut .npy: status $status"; cat "$work/err"; exit 1; }
grep -q "irl/returns.npy: .* bytes, a (5, 120) float32 matrix takes" "$work/err" || {
  echo "merge of a cut .npy: unexpected message"; cat "$work/err"; exit 1; }
[[ ! -e "$n/summary.csv" ]] || { echo "merge of a cut .npy wrote a summary"; exit 1; }
echo "npy_returns_test: ok"
