#!/usr/bin/env bash
# Installs the build into a scratch prefix, then builds and runs a planner-only
# consumer with the packages of the other components hidden from CMake, and
# configures one that loads every component.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # quiet unless it fails
  "$@" > "$work/log" 2>&1 || { cat "$work/log"; echo "package_test: failed: $*"; exit 1; }
}
run cmake --install "$build" --prefix "$work/prefix"
run cmake -S "$src/tests/package/consumer" -B "$work/planner-only" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_box2d=ON -DCMAKE_DISABLE_FIND_PACKAGE_Freetype=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON
run cmake --build "$work/planner-only"
out=$("$work/planner-only/consumer" "$src/scenarios/figure4.json")
echo "$out"
case "$out" in *", valid") ;; *) echo "package_test: unexpected output"; exit 1 ;; esac
run cmake -S "$src/tests/package/consumer" -B "$work/all" -DCMAKE_PREFIX_PATH="$work/prefix" -DWANT_ALL=ON
echo "package_test: planner-only and full consumers configured"
