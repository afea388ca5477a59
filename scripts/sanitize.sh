#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (with
# LeakSanitizer), in build-asan/: every suite but the long world matrices and
# golden runs, which the normal build runs. Leaks inside libOSMesa are
# suppressed (tests/sanitizers/lsan.supp), after showing that a program which
# only creates and destroys an OSMesa context leaks them too.
# Usage: bash scripts/sanitize.sh   (after scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# -O1 -g1 (line tables): what ASan's own docs suggest, about half the compile
# time of -O2 -g, and stack traces still name each function, file and line.
# At -O1 GCC 12 takes libstdc++'s own std::regex for maybe-uninitialized (the
# -O2 builds, -Werror in CI, keep that warning for the project's code).
cmake -S . -B build-asan -DCOBUILD_SANITIZE=ON -DCOBUILD_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG -Wno-maybe-uninitialized" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCOBUILD_WERROR="${COBUILD_WERROR:-OFF}" > build-asan.log
cmake --build build-asan -j "$jobs" --target cobuild_tests >> build-asan.log

# the OSMesa leak is the library's: the smallest OSMesa program leaks the same
cc -fsanitize=address -g tests/sanitizers/osmesa_context.c -o build-asan/osmesa_context \
  $(pkg-config --cflags --libs osmesa)
leak=$(ASAN_OPTIONS=detect_leaks=1 build-asan/osmesa_context 2>&1 || true)
if grep -q "in OSMesaMakeCurrent" <<< "$leak"; then
  echo "sanitize: $(grep SUMMARY <<< "$leak" | sed 's/^SUMMARY: //') by an OSMesa-only program: suppressed in the tests"
else
  echo "sanitize: the OSMesa-only program leaks nothing now: drop the suppression in tests/sanitizers/lsan.supp"
fi

# and the assimp leak the mesh fuzzer found is the library's
c++ -fsanitize=address -g tests/sanitizers/assimp_read.cc -o build-asan/assimp_read -lassimp
leak=$(ASAN_OPTIONS=detect_leaks=1 build-asan/assimp_read tests/sanitizers/truncated.obj 2>&1 || true)
if grep -q "libassimp" <<< "$leak" && grep -q "SUMMARY" <<< "$leak"; then
  echo "sanitize: $(grep SUMMARY <<< "$leak" | sed 's/^SUMMARY: //') by an assimp-only program: suppressed"
else
  echo "sanitize: the assimp-only program leaks nothing now: drop its suppression in tests/sanitizers/lsan.supp"
fi

export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
long='*GoldenRuns*:*RunMatrix*:*StabilityProperty*:ShippedWorlds.*:FaultRuns.Airplane*'
# gtest's shards, four a core, each to whichever core is free: with one
# shard a core, one of the two held most of the slow tests (195 s against
# 71 s), and one process a test costs half a second each to start and stop
export shards=$((4 * jobs)) long
rm -rf build-asan/test_logs && mkdir -p build-asan/test_logs
run_shard='cd build-asan/tests && log="../test_logs/shard_$0.log" &&
  GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$0 ./cobuild_tests --gtest_filter="-$long" --gtest_brief=1 > "$log" 2>&1 ||
  { echo "sanitize: shard $0 failed:"; tail -n 60 "$log"; exit 1; }'
seq 0 $((shards - 1)) | xargs -P "$jobs" -n 1 bash -c "$run_shard" || exit 1
tests=$(grep -ho '^\[==========\] [0-9]* tests' build-asan/test_logs/shard_*.log | awk '{n += $2} END {print n}')
echo "sanitize: ok, $tests tests under ASan + UBSan + LSan (every suite but $long)"
