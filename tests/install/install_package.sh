#!/usr/bin/env bash
# The fixture of the install tests: installs the build once into PREFIX, which the out-of-tree
# builds of plugins/template and of the worked examples (docs/plugins/examples) share.
set -euo pipefail
build=$1 prefix=$2
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >"$prefix.install.log"
# The installed copy of the template would shadow the out-of-tree build of it: take it out, so
# that only that build can provide "template_energy".
rm "$prefix/lib/quicksand/plugins/libquicksand_template.so"
[ -f "$prefix/include/quicksand/testing/plugin_test.hpp" ] || { echo "FAIL: the install has no quicksand/testing/plugin_test.hpp"; exit 1; }
[ -f "$prefix/lib/cmake/Quicksand/QuicksandPluginTest.cmake" ] || { echo "FAIL: the install has no QuicksandPluginTest.cmake"; exit 1; }
echo "PASS: installed into $prefix"
