#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and run the main job on the
# bundled default world: a physics-checked construction run that writes a
# report, a timeline, a run log and a movie into ./out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
world=worlds/airplane.yaml
cobuild=./build/cli/cobuild
echo "== cobuild validate $world"
$cobuild validate "$world" --report out/validate.json
echo "== cobuild run $world"
$cobuild run "$world" --report out/report.json --timeline out/timeline.csv --log out/run.csv --movie out/build.mp4
echo "outputs: out/validate.json out/report.json out/timeline.csv out/run.csv out/build.mp4"
