#!/usr/bin/env bash
# Installs the Fullback SDK from a build tree into a temporary prefix, then builds the plugin
# template out of tree against it and runs the template's tests.
#   scripts/check-template.sh <fullback build dir> [generator]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "$1" && pwd)"
gen="${2:-Ninja}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# Only the SDK and the testkit are needed by plugins: install those components' files.
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
cp -r "$here/templates/plugin-template" "$tmp/template"
cmake -S "$tmp/template" -B "$tmp/build" -G "$gen" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" > "$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" -j "${FULLBACK_JOBS:-2}" > "$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
test -f "$tmp/build/plugins/fullback-kick-my_kick.so" || { echo "no plugin file built"; exit 1; }
exported=$(nm -D --defined-only "$tmp/build/plugins/fullback-kick-my_kick.so" | awk '{print $3}')
[ "$exported" = "fullback_plugin_v1" ] || { echo "plugin exports more than its entry point: $exported"; exit 1; }
ctest --test-dir "$tmp/build" --output-on-failure
# A template asking for another minor version must be refused before 1.0.
sed -i 's/find_package(Fullback 0.1 REQUIRED)/find_package(Fullback 0.99 REQUIRED)/' "$tmp/template/CMakeLists.txt"
if cmake -S "$tmp/template" -B "$tmp/build2" -G "$gen" -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure2.log" 2>&1; then
  echo "find_package(Fullback 0.99) should have been refused"; exit 1
fi
echo "template check passed"
