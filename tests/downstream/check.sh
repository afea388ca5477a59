#!/usr/bin/env bash
# usage: check.sh BUILD_DIR WORK
# Installs cobuild from BUILD_DIR into WORK/prefix, then configures, builds
# and tests the downstream project (tests/downstream) against it: as
# committed every test passes (the bridge's baseline, saved by another
# build, included); with the bridge's right post removed its stability tests
# fail and the JUnit file names the plank; with the post restored they pass.
set -euo pipefail
build=$1; work=$2
src=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cp -r "$src" "$work/src"
cmake -S "$work/src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j 2 > "$work/build.log"
(cd "$work/build" && ctest --output-on-failure > "$work/ctest_good.log") || { cat "$work/ctest_good.log"; exit 1; }
tail -n 3 "$work/ctest_good.log"

# remove a support: the right post, and the plank's need of it
grep -v "id: right," "$src/bridge.yaml" | sed 's/needs: \[left, right\]/needs: [left]/' > "$work/src/bridge.yaml"
set +e
(cd "$work/build" && ctest --output-on-failure > "$work/ctest_bad.log")
rc=$?
set -e
[ "$rc" -ne 0 ] || { echo "the bridge without its right post passed"; exit 1; }
failed=$(grep -E "^\s+[0-9]+ - " "$work/ctest_bad.log" | sed -E 's/^\s+[0-9]+ - ([^ ]+).*/\1/' | sort | tr '\n' ' ')
echo "failing without the right post: $failed"
[ "$failed" = "bridge.run.seed1 bridge.validate " ] || { cat "$work/ctest_bad.log"; exit 1; }
grep -A1 '<testcase name="plank"' "$work/build/cobuild-junit/bridge.validate.xml" | grep -q "<failure message=\"missing dependency"
grep -A1 '<testcase name="unstable"' "$work/build/cobuild-junit/bridge.run.seed1.xml" | grep -q "<failure message=\"unstable plank"
ls "$work/build/cobuild-junit/bridge.run.seed1.clips" | grep -q "_plank"

# restore it
cp "$src/bridge.yaml" "$work/src/bridge.yaml"
(cd "$work/build" && ctest --output-on-failure > "$work/ctest_restored.log") || { cat "$work/ctest_restored.log"; exit 1; }
tail -n 3 "$work/ctest_restored.log"
echo "downstream: ok"
