#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and run the main job on the
# bundled default world. Outputs land in ./out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
world=worlds/default.yaml
echo "== cobuild validate $world"
status=0
./build/engine/cobuild validate "$world" --report out/validate.json || status=$?
echo "== cobuild inspect $world (the demanding mass of every part)"
./build/engine/cobuild inspect "$world" | head -n 40
echo "report: out/validate.json"
exit $status
