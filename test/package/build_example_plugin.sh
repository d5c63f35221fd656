#!/usr/bin/env bash
# Installs a povbench build into a temporary prefix, builds the example
# plugin (planners/examples/goal_seeker_plugin.cc) outside the tree against
# that prefix's package (test/package/example_project: find_package(povbench)
# and povbench::plugin_abi), then lists its planners with the installed
# povbench. Registered with ctest (test/package/CMakeLists.txt).
# Usage: build_example_plugin.sh SOURCE_DIR BUILD_DIR [CMAKE] [CXX] [LAUNCHER]
set -euo pipefail
src=$1 build=$2 cmake=${3:-cmake} cxx=${4:-} launcher=${5:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/povbench-package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

step() { echo "== $*"; }
run_quiet() {  # shows the command's output only when it fails
  if ! "$@" >"$tmp/log" 2>&1; then
    cat "$tmp/log"
    echo "build_example_plugin: failed: $*" >&2
    exit 1
  fi
}

step "install $build into $prefix"
run_quiet "$cmake" --install "$build" --prefix "$prefix"
for f in bin/povbench include/povbench/plugin_abi.h \
         lib/cmake/povbench/povbenchConfig.cmake \
         lib/cmake/povbench/povbenchConfigVersion.cmake; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f" >&2; exit 1; }
done

step "configure test/package/example_project against the prefix"
args=(-S "$src/test/package/example_project" -B "$tmp/build" -G Ninja
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
      -DPLUGIN_SOURCE="$src/planners/examples/goal_seeker_plugin.cc")
if [ -n "$cxx" ]; then args+=(-DCMAKE_CXX_COMPILER="$cxx"); fi
if [ -n "$launcher" ]; then args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"); fi
run_quiet "$cmake" "${args[@]}"
# The package found must be the one just installed, not another on the system.
grep -F "from $prefix/lib/cmake/povbench" "$tmp/log" ||
  { cat "$tmp/log"; echo "povbench was not found in $prefix" >&2; exit 1; }

step "build the plugin"
run_quiet "$cmake" --build "$tmp/build" --parallel 2
plugin=$tmp/build/libmy_planner.so

step "$prefix/bin/povbench planners --plugin $plugin"
"$prefix/bin/povbench" planners --plugin "$plugin" >"$tmp/planners" 2>&1 || {
  cat "$tmp/planners"; echo "povbench planners --plugin failed" >&2; exit 1; }
if ! grep -E "^goal-seeker .*libmy_planner\.so" "$tmp/planners"; then
  cat "$tmp/planners"
  echo "goal-seeker is not among the plugin's planners" >&2
  exit 1
fi
echo "the example plugin builds outside the tree and loads"
