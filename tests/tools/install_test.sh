#!/usr/bin/env bash
# The installed package as a plugin author uses it: install the built tree into a
# temporary prefix (no rebuild), build examples/plugin_template against it with
# find_package(irl), run its test, and run its experiment through the installed host.
# Then the same template built against headers of another API version is refused.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install_test: $*"; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/irl lib/libirl_core.so lib/irl/plugins/irl_sarsa.so include/irl/plugin.h \
         lib/cmake/irl/irlConfig.cmake lib/cmake/irl/irlConfigVersion.cmake \
         lib/cmake/irl/irlTargets.cmake lib/cmake/irl/IrlPlugin.cmake \
         share/irl/configs/cleaning_table.yaml; do
  [[ -e $prefix/$f ]] || fail "the install has no $f"
done
# No fault plugin of the tests is installed.
if grep -q fault <<< "$(ls "$prefix/lib/irl/plugins")"; then fail "a test fault plugin was installed"; fi
grep -q '^irl [0-9.]* (commit ' <<< "$("$prefix/bin/irl" --version)" || fail "installed irl --version"

# A sanitizer build (the asan preset) installs an instrumented libirl_core: the template
# is then built with the same sanitizers, as a plugin author's sanitizer build would be.
sanitize=$(sed -n 's/^IRL_SANITIZE:STRING=//p' "$build/CMakeCache.txt")
san_flags=${sanitize:+-fsanitize=$sanitize}
cp -r "$src/examples/plugin_template" "$work/template"
cd "$work/template"
cmake -S . -B build -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="$san_flags" -DCMAKE_EXE_LINKER_FLAGS="$san_flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$san_flags" -DCMAKE_MODULE_LINKER_FLAGS="$san_flags" > "$work/configure.log" \
  || { cat "$work/configure.log"; fail "the template does not configure"; }
cmake --build build > "$work/build.log" || { cat "$work/build.log"; fail "the template does not build"; }
ctest --test-dir build --output-on-failure > "$work/ctest.log" || { cat "$work/ctest.log"; fail "the template's test"; }
[[ -f build/irl_template_expected_sarsa.so ]] || fail "no build/irl_template_expected_sarsa.so"

# The installed host sees its own plugins and the template's, not the build tree's.
"$prefix/bin/irl" plugins --plugin-path build > "$work/plugins.txt"
grep -q "^learner      template_expected_sarsa 1.0.0  ($work/template/build/irl_template_expected_sarsa.so)" \
  "$work/plugins.txt" || { cat "$work/plugins.txt"; fail "irl plugins does not list the template"; }
grep -q "($prefix/lib/irl/plugins/irl_sarsa.so)" "$work/plugins.txt" || fail "sarsa not from the prefix"
if grep -q "$build" "$work/plugins.txt"; then fail "the installed host searched the build tree"; fi

"$prefix/bin/irl" run experiment.yaml --plugin-path build --results "$work/results" --quiet \
  > "$work/run.txt" || { cat "$work/run.txt"; fail "the template's experiment did not run"; }
summary=$work/results/expected_sarsa_template/summary.csv
grep -q '^expected_sarsa,' "$summary" || fail "no expected_sarsa row in $summary"
grep -q 'plugin: template_expected_sarsa' \
  "$work/results/expected_sarsa_template/expected_sarsa/config.yaml" || fail "config names no template_expected_sarsa"

# Built against headers that speak another API: refused at load, both files named.
mkdir -p "$work/other/include"
cp -r "$prefix/include/irl" "$work/other/include/"
sed -i 's/kApiVersion = [0-9]*;/kApiVersion = 99;/' "$work/other/include/irl/plugin.h"
cmake -S . -B other_build -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="-I$work/other/include $san_flags" -DCMAKE_EXE_LINKER_FLAGS="$san_flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$san_flags" -DCMAKE_MODULE_LINKER_FLAGS="$san_flags" > /dev/null
cmake --build other_build --target irl_template_expected_sarsa > /dev/null
set +e
"$prefix/bin/irl" validate experiment.yaml --plugin-path other_build > "$work/out.txt" 2> "$work/err.txt"
status=$?
set -e
[[ $status == 2 ]] || fail "a plugin of API 99: status $status, not 2"
grep -q "other_build/irl_template_expected_sarsa.so: built for API 99, host speaks API [0-9]* ($prefix/lib/libirl_core.so)" \
  "$work/err.txt" || { cat "$work/err.txt"; fail "the API 99 plugin's message"; }
[[ ! -s $work/out.txt ]] || fail "output on refusal"
echo "install_test: ok"
