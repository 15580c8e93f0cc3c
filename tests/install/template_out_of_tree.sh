#!/usr/bin/env bash
# Builds plugins/template out of tree against the package installed in PREFIX (by the fixture
# install.package, which removed the installed copy of the template) with find_package(Quicksand)
# + quicksand_add_plugin, runs the template's own tests (ctest in that build; they use the
# installed test support), loads the library and runs a case with it; checks that the docs,
# examples and plotting scripts are installed.
set -euo pipefail
prefix=$1 source=$2 work=$3 launcher=${4:-}
rm -rf "$work" && mkdir -p "$work"

args=(-DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release)
[ -n "$launcher" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
cmake -S "$source/plugins/template" -B "$work/template-build" "${args[@]}" >"$work/configure.log"
cmake --build "$work/template-build" -j 2 >"$work/build.log"
ctest --test-dir "$work/template-build" --output-on-failure >"$work/ctest.log" 2>&1 || { cat "$work/ctest.log"; exit 1; }
grep -q "100% tests passed" "$work/ctest.log" || { echo "FAIL: the template's own tests did not run"; cat "$work/ctest.log"; exit 1; }
library=$(find "$work/template-build" -name libquicksand_template.so)
[ -n "$library" ] || { echo "FAIL: the out-of-tree build made no libquicksand_template.so"; exit 1; }

export QUICKSAND_PLUGIN_PATH=$(dirname "$library")
"$prefix/bin/quicksand" plugins >"$work/plugins.txt"
grep -q "$library" "$work/plugins.txt" || { echo "FAIL: quicksand plugins does not list $library"; cat "$work/plugins.txt"; exit 1; }

# The docs, their examples and the plotting scripts are installed too; the run takes the installed example.
for f in share/doc/quicksand/conventions.md share/doc/quicksand/theory.md share/doc/quicksand/examples/free_fall.json \
         share/quicksand/figures/cli.py share/quicksand/figures/plot_cli.py share/quicksand/plot/plot_study.py; do
  [ -f "$prefix/$f" ] || { echo "FAIL: the install has no $f"; exit 1; }
done
"$prefix/bin/quicksand" run "$prefix/share/doc/quicksand/examples/free_fall.json" --output "$work/run" \
    --set /run/duration=0.01 --set /run/output/progress=none
rows=$(($(wc -l <"$work/run/energy.csv") - 1))
[ "$rows" -ge 2 ] || { echo "FAIL: energy.csv has $rows samples"; exit 1; }
grep -q "\"library\": \"$library\"" "$work/run/resolved.json" || { echo "FAIL: resolved.json does not name $library"; exit 1; }
echo "PASS: out-of-tree template plugin $library loaded and ran ($rows samples)"
