#!/usr/bin/env bash
# tools/make_speech_bank --out: refuses a non-empty folder that is not a speech bank (and
# leaves it as it was), and replaces a bank of its own whole, so that a bank made again
# with fewer speakers keeps no WAV of the first; nothing is left beside the bank;
# --takes extends the bank it makes without changing its first takes; --none adds
# utterances of class none (no advice) without changing the others.
# Usage: speech_bank_test.sh SOURCE_DIR
set -euo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tool="$src/tools/make_speech_bank"
echo "go_left: [left]" > "$work/sentences.yaml"
small=(--train-speakers 1 --snr inf --sentences "$work/sentences.yaml" --jobs 2)

mkdir "$work/mine"
echo "notes" > "$work/mine/notes.txt"
status=0
"$tool" --out "$work/mine" --speakers 2 "${small[@]}" > /dev/null 2> "$work/err" || status=$?
[[ $status -eq 2 ]] || { echo "a non-empty folder: status $status, expected 2"; exit 1; }
grep -q "make_speech_bank: error: --out $work/mine: a folder that is neither empty nor a speech bank" \
  "$work/err" || { echo "no clear message:"; cat "$work/err"; exit 1; }
[[ $(ls -A "$work/mine") == notes.txt ]] || { echo "the folder was written into"; ls -A "$work/mine"; exit 1; }

echo "x" > "$work/file"
status=0
"$tool" --out "$work/file" --speakers 2 "${small[@]}" > /dev/null 2> "$work/err" || status=$?
[[ $status -eq 2 ]] && grep -q "exists and is not a folder" "$work/err" || {
  echo "a file as --out: status $status"; cat "$work/err"; exit 1; }

"$tool" --out "$work/bank" --speakers 3 "${small[@]}" > /dev/null 2>&1
[[ -d "$work/bank/test/s02" ]] || { echo "the first bank has no speaker s02"; exit 1; }
"$tool" --out "$work/bank" --speakers 2 "${small[@]}" > /dev/null 2>&1
[[ ! -e "$work/bank/test/s02" ]] || { echo "stale WAVs of speaker s02 remain"; exit 1; }
wavs=$(find "$work/bank" -name '*.wav' | wc -l)
rows=$(($(wc -l < "$work/bank/manifest.csv") - 1))
[[ $wavs -eq $rows && $rows -gt 0 ]] || { echo "$wavs WAVs for $rows manifest rows"; exit 1; }
# --takes: take t says sentence t mod S; the first S are the bank without --takes bit
# for bit, a later take says its sentence again with a pitch of its own.
echo "go_left: [left, go left]" > "$work/two.yaml"
takes=(--speakers 1 --train-speakers 0 --snr inf --sentences "$work/two.yaml" --jobs 2)
"$tool" --out "$work/plain" "${takes[@]}" > /dev/null 2>&1
"$tool" --out "$work/takes" "${takes[@]}" --takes 3 > /dev/null 2>&1
for t in 0 1; do
  cmp -s "$work/plain/test/s00/go_left_${t}_clean.wav" "$work/takes/test/s00/go_left_${t}_clean.wav" ||
    { echo "take $t differs from the bank without --takes"; exit 1; }
done
row() { grep "^test/s00/go_left_$1_clean.wav," "$work/takes/manifest.csv"; }
[[ $(row 2 | cut -d, -f6) == left ]] || { echo "take 2 does not say sentence 0: $(row 2)"; exit 1; }
[[ $(row 2 | cut -d, -f12) != $(row 0 | cut -d, -f12) ]] ||
  { echo "take 2 has take 0's pitch:"; row 0; row 2; exit 1; }
! cmp -s "$work/takes/test/s00/go_left_0_clean.wav" "$work/takes/test/s00/go_left_2_clean.wav" ||
  { echo "take 2 is take 0's utterance"; exit 1; }
status=0
"$tool" --out "$work/none" "${takes[@]}" --takes 0 > /dev/null 2> "$work/err" || status=$?
[[ $status -eq 2 ]] && grep -q -- "--takes 0 is not in \[1, 1000\]" "$work/err" ||
  { echo "--takes 0: status $status"; cat "$work/err"; exit 1; }
# --none N: N utterances of class none per speaker, from --none-sentences; the advice
# utterances are those of the bank without it, bit for bit.
echo "none: [what time is it, hello there]" > "$work/none.yaml"
"$tool" --out "$work/withnone" "${takes[@]}" --none 3 --none-sentences "$work/none.yaml" > /dev/null 2>&1
[[ $(grep -c "^test/s00/none_[0-9]_clean.wav,none,s00," "$work/withnone/manifest.csv") -eq 3 ]] ||
  { echo "not 3 utterances of none:"; cat "$work/withnone/manifest.csv"; exit 1; }
[[ $(grep "^test/s00/none_1_clean.wav," "$work/withnone/manifest.csv" | cut -d, -f6) == "hello there" ]] ||
  { echo "take 1 of none does not say sentence 1"; exit 1; }
cmp -s "$work/plain/test/s00/go_left_1_clean.wav" "$work/withnone/test/s00/go_left_1_clean.wav" ||
  { echo "--none changed an advice utterance"; exit 1; }
left=$(ls -A "$work" | grep -v -x -e mine -e file -e bank -e err -e sentences.yaml -e two.yaml \
  -e plain -e takes -e none.yaml -e withnone || true)
[[ -z $left ]] || { echo "left beside the bank: $left"; exit 1; }
echo "ok"
