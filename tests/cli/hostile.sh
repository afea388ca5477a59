#!/usr/bin/env bash
# usage: hostile.sh COBUILD BAD
# Inputs inside the documented coordinate and size limits that once made
# cobuild allocate 160 GB (two parts 20 km apart) or run for minutes in
# gigabytes (a 999 m slab): under a 2 GiB address-space cap, validate and
# run refuse each with exit 2 and its FILE:LINE:COL message, at once.
set -euo pipefail
cobuild=$1; bad=$2
ulimit -v $((2 * 1024 * 1024))  # KiB
expect() {  # FILE PATTERN COMMAND...
  local file=$1 pattern=$2 code=0
  shift 2
  out=$(timeout 60 "$cobuild" "$@" "$bad/$file" 2>&1) || code=$?
  if [ "$code" -ne 2 ] || ! grep -q -- "$pattern" <<< "$out"; then
    echo "$* $file: exit $code, expected 2 and '$pattern'; got: $out"
    exit 1
  fi
}
for cmd in validate run; do
  expect far_apart.yaml "far_apart.yaml:8:5: error: the floor (site, walls, depot and parts) spans 20001.3 x 19999.3 m" $cmd
  expect long_slab.yaml "long_slab.yaml:5:3: error: type 'slab' is 999 m long; robots carry parts of at most 10 m" $cmd
done
echo "hostile: ok"
