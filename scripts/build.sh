#!/usr/bin/env bash
# Configures and builds cobuild in ./build (Release). Warnings are errors when
# CI is set. Extra arguments go to cmake's configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
werror=OFF
if [ -n "${CI:-}" ]; then werror=ON; fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCOBUILD_WERROR="$werror" "$@" > build.log 2>&1 || {
  cat build.log; exit 1; }
cmake --build build -j "$(nproc)" 2>&1 | tail -n 3
