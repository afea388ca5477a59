#!/usr/bin/env bash
# The loaders' libFuzzer harnesses (tests/fuzz), built with clang-14 into
# build-fuzz/ with ASan + UBSan, each run for FUZZ_SECONDS (default 20) from
# its seed corpus. What they find goes to build-fuzz/corpus/NAME; a crash is
# written to build-fuzz/crashes/ and fails the script: add that file to
# tests/fuzz/corpus/NAME (it becomes a test of the suite) and fix the loader.
# Long run: FUZZ_SECONDS=3600 bash scripts/fuzz.sh (each harness an hour).
# Usage: bash scripts/fuzz.sh [NAME...]   (world mesh points runlog)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-20}
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(world mesh points runlog)
# -O1 -g1, as libFuzzer's docs build their harnesses (-g -O1), line tables only
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCOBUILD_FUZZ=ON -DCOBUILD_BUILD_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" > build-fuzz.log
targets=()
for n in "${names[@]}"; do targets+=("fuzz_${n}_fuzzer"); done
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}" >> build-fuzz.log
mkdir -p build-fuzz/crashes
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
status=0
for n in "${names[@]}"; do
  mkdir -p "build-fuzz/corpus/$n"
  if ! build-fuzz/tests/fuzz/fuzz_${n}_fuzzer "build-fuzz/corpus/$n" "tests/fuzz/corpus/$n" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="build-fuzz/crashes/$n-" \
      -print_final_stats=1 > "build-fuzz/$n.log" 2>&1; then
    echo "fuzz: $n found a crash: $(ls build-fuzz/crashes/ | grep "^$n-" | head -1) (build-fuzz/$n.log)"
    status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/$n.log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz: $n: $runs inputs in ${seconds} s, corpus $(ls "build-fuzz/corpus/$n" | wc -l) files"
done
exit $status
