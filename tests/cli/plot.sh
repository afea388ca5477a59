#!/usr/bin/env bash
# usage: plot.sh COBUILD FIXTURE WORK
# `cobuild plot` draws non-empty PNGs (and SVGs) from a fixture sweep
# (tests/data/sweep: board box, mass and uniform, 2 seeds each, and a
# partition.jsonl of two `cobuild partition --json` rows), and names
# the package when matplotlib is missing.
set -euo pipefail
cobuild=$1; fixture=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
"$cobuild" plot "$fixture" --output "$work/plots" --svg > "$work/out.txt"
for name in availability throughput parts_per_robot makespan partition_sigma; do
  [ "$(stat -c %s "$work/plots/$name.png")" -gt 10000 ]
  head -c 8 "$work/plots/$name.png" | od -An -c | grep -q 'P   N   G'
  grep -q '<svg' "$work/plots/$name.svg"
done
grep -q "plots: availability" "$work/out.txt"
# a python that has no matplotlib
mkdir -p "$work/fake/matplotlib"
echo 'raise ImportError("no matplotlib here")' > "$work/fake/matplotlib/__init__.py"
set +e
PYTHONPATH="$work/fake" "$cobuild" plot "$fixture" --output "$work/none" 2> "$work/err.txt"
code=$?
set -e
[ "$code" -eq 2 ]
grep -q "needs matplotlib: apt-get install python3-matplotlib" "$work/err.txt"
# not a sweep directory
set +e
"$cobuild" plot "$work" 2> "$work/err2.txt"
code=$?
set -e
[ "$code" -eq 2 ]
grep -q "no runs.csv" "$work/err2.txt"
echo "plot: ok"
