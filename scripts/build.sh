#!/usr/bin/env bash
# Configures and builds cobuild in ./build (Release). Warnings are errors when
# CI is set. Extra arguments go to cmake's configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
werror=OFF
if [ -n "${CI:-}" ]; then werror=ON; fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCOBUILD_WERROR="$werror" "$@" > build.log 2>&1 || {
  cat build.log; exit 1; }
if ! cmake --build build -j "$(nproc)" >> build.log 2>&1; then
  grep -E -A8 "error|Error" build.log | head -n 120
  echo "build failed; the whole log is in build.log"
  exit 1
fi
echo "build: ok (log in build.log)"
