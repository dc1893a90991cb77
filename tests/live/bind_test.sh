#!/usr/bin/env bash
# irl live --bind: `localhost`, an IPv6 address bare and in brackets are taken; the
# printed URL is one a browser opens (IPv6 in brackets), and the page answers there;
# an address that is none is refused with status 2, naming it.
#   bind_test.sh IRL SOURCE_DIR
set -uo pipefail
irl=$1
src=$2
work=$(mktemp -d)
pid=
trap '[[ -n $pid ]] && kill "$pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "bind_test: $*"; exit 1; }

for bind in localhost ::1 '[::1]'; do
  rm -f "$work/out.txt" "$work/err.txt"
  "$irl" live "$src/experiments/live.yaml" --port 0 --bind "$bind" --results "$work/results" \
    --ui "$src/web" > "$work/out.txt" 2> "$work/err.txt" &
  pid=$!
  for _ in $(seq 100); do [[ -s $work/out.txt ]] && break; sleep 0.1; done
  url=$(sed -n 's/^irl live: open //p' "$work/out.txt" | head -1)
  [[ -n $url ]] || fail "--bind $bind: no URL printed: $(cat "$work/out.txt" "$work/err.txt")"
  case $bind in
    localhost) [[ $url == http://127.0.0.1:* ]] || fail "--bind localhost printed $url" ;;
    *) [[ $url == 'http://[::1]:'* ]] || fail "--bind $bind printed $url, not http://[::1]:PORT/" ;;
  esac
  /usr/bin/python3 - "$url" <<'PY' || fail "--bind $bind: the page does not answer at $url"
import sys, urllib.request
with urllib.request.urlopen(sys.argv[1], timeout=10) as r:
    assert r.status == 200 and b"<" in r.read(200)
PY
  kill "$pid"; wait "$pid" 2>/dev/null; pid=
done

"$irl" live "$src/experiments/live.yaml" --port 0 --bind no-such-address --results "$work/results" \
  --ui "$src/web" > "$work/out.txt" 2> "$work/err.txt"
status=$?
((status == 2)) || fail "--bind no-such-address: status $status: $(cat "$work/err.txt")"
grep -q 'no-such-address' "$work/err.txt" || fail "--bind no-such-address: not named: $(cat "$work/err.txt")"
echo "bind_test: ok"
