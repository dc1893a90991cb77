#!/usr/bin/env bash
# The setup scripts (tools/install-deps.sh, tools/quickstart.sh, tools/cold_quickstart)
# answer --help with their usage and status 0, and refuse an unknown option with status
# 2 before doing anything (nothing installed, built or run). install-deps.sh's two
# groups together are everything it installs, each package once.
#   setup_scripts_test.sh SOURCE_DIR
set -uo pipefail
src=$1
fail() { echo "setup_scripts_test: $*"; exit 1; }
for script in install-deps.sh quickstart.sh cold_quickstart; do
  out=$("$src/tools/$script" --help) || fail "$script --help: status $?"
  [[ $out == *Debian* ]] || fail "$script --help: no usage: $out"
  err=$("$src/tools/$script" --no-such-option 2>&1 > /dev/null)
  status=$?
  ((status == 2)) || fail "$script --no-such-option: status $status, not 2"
  [[ $err == *"--no-such-option"* ]] || fail "$script: the error does not name the option: $err"
done
# The package lists, read from the script itself: no package in both groups.
lists=$(sed -n '/^quickstart=(/,/^)/p; /^rest=(/,/^)/p' "$src/tools/install-deps.sh" |
        sed 's/#.*//' | tr ' ' '\n' | grep -E '^[a-z0-9][a-z0-9.+-]+$')
[[ $(wc -l <<< "$lists") -ge 30 ]] || fail "fewer packages than expected: $lists"
dups=$(sort <<< "$lists" | uniq -d)
[[ -z $dups ]] || fail "packages in both groups: $dups"
echo "setup_scripts_test: ok"
