#!/usr/bin/env bash
# Quick start 2: install what is missing, build, and run the whole test suite;
# then the unit tests under ASan + UBSan + LSan (scripts/sanitize.sh) and a
# short run of each loader's fuzzer (scripts/fuzz.sh, FUZZ_SECONDS each).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 600)
bash scripts/sanitize.sh
FUZZ_SECONDS=${FUZZ_SECONDS:-20} bash scripts/fuzz.sh
