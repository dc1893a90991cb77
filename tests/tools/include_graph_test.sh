#!/usr/bin/env bash
# tools/include_graph --check: passes on the source tree, and fails on a copy of a
# small tree given a loop between two modules, an include that points up, an include
# of a plugin library, and a room without its README line.
#   include_graph_test.sh SOURCE_DIR
set -uo pipefail
src=$1
tool=$src/tools/include_graph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "include_graph_test: $*"; exit 1; }

out=$(/usr/bin/python3 "$tool" --check --source "$src" 2>&1) || fail "the source tree fails: $out"
grep -q '^loops: 0$' <<< "$out" || fail "no 'loops: 0' line: $out"

# A tree of two rooms, low below high, that passes...
tree=$work/tree
mkdir -p "$tree/core/src/low" "$tree/core/src/high" "$tree/core/include/irl" "$tree/plugins/lib"
printf 'May include: nothing\n' > "$tree/core/src/low/README.md"
printf 'May include: low\n' > "$tree/core/src/high/README.md"
printf '#pragma once\n#include "irl/api.h"\n' > "$tree/core/src/low/a.h"
printf '#include "low/a.h"\n' > "$tree/core/src/low/a.cpp"
printf '#pragma once\n#include "low/a.h"\n' > "$tree/core/src/high/b.h"
printf '#include "high/b.h"\n' > "$tree/core/src/high/b.cpp"
: > "$tree/core/include/irl/api.h"
/usr/bin/python3 "$tool" --check --source "$tree" > "$work/out.txt" 2>&1 || fail "a clean tree fails: $(cat "$work/out.txt")"

# ... an arrow back up (low includes high) is also a loop between the modules a and b.
printf '#include "low/a.h"\n#include "high/b.h"\n' > "$tree/core/src/low/a.cpp"
/usr/bin/python3 "$tool" --check --source "$tree" > "$work/out.txt" 2>&1 && fail "an arrow up passed"
grep -q 'core/src/low/a.cpp:2: low includes high/b.h' "$work/out.txt" || fail "the arrow up is not named: $(cat "$work/out.txt")"
grep -q 'high/b <-> low/a' "$work/out.txt" || fail "the loop is not named: $(cat "$work/out.txt")"

# A loop inside one room.
printf '#include "low/a.h"\n' > "$tree/core/src/low/a.cpp"
printf '#pragma once\n#include "low/d.h"\n' > "$tree/core/src/low/c.h"
printf '#pragma once\n' > "$tree/core/src/low/d.h"
printf '#include "low/d.h"\n#include "low/c.h"\n' > "$tree/core/src/low/d.cpp"
/usr/bin/python3 "$tool" --check --source "$tree" > "$work/out.txt" 2>&1 && fail "a loop in a room passed"
grep -q 'low/c <-> low/d' "$work/out.txt" || fail "the loop in a room is not named: $(cat "$work/out.txt")"
rm "$tree/core/src/low/c.h"
sed -i '/low\/c.h/d' "$tree/core/src/low/d.cpp"

# An include of a plugin library's header.
mkdir -p "$tree/plugins/lib/gesture"
: > "$tree/plugins/lib/gesture/skeleton.h"
printf '#include "skeleton.h"\n' >> "$tree/core/src/high/b.cpp"
/usr/bin/python3 "$tool" --check --source "$tree" > "$work/out.txt" 2>&1 && fail "an include of a plugin library passed"
grep -q 'core/src/high/b.cpp:2: includes "skeleton.h" of the plugin library plugins/lib/gesture' "$work/out.txt" || fail "the plugin include is not named: $(cat "$work/out.txt")"
printf '#include "high/b.h"\n' > "$tree/core/src/high/b.cpp"

# A room without its line, and an include of nothing.
printf '# high\n' > "$tree/core/src/high/README.md"
/usr/bin/python3 "$tool" --check --source "$tree" > "$work/out.txt" 2>&1 && fail "a room without 'May include' passed"
grep -q "high/README.md: no line 'May include" "$work/out.txt" || fail "the README is not named: $(cat "$work/out.txt")"
printf 'May include: low\n' > "$tree/core/src/high/README.md"
printf '#include "nowhere.h"\n' >> "$tree/core/src/high/b.cpp"
/usr/bin/python3 "$tool" --check --source "$tree" > "$work/out.txt" 2>&1 && fail "an include of nothing passed"
grep -q 'core/src/high/b.cpp:2: includes "nowhere.h"' "$work/out.txt" || fail "the missing file is not named: $(cat "$work/out.txt")"
echo "include_graph_test: ok"
