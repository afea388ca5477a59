#!/usr/bin/env bash
# The full matrix of issue #7: every shipped world, 1..5 assembly x 1..5
# delivery robots x seeds 1..3, physics on. Prints one line per failing run
# and a count. WORLDS="a.yaml b.yaml" runs only those.
set -uo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
runs=0; bad=0
for w in ${WORLDS:-worlds/airplane.yaml worlds/solid_box.yaml worlds/empty_box.yaml worlds/board_box.yaml worlds/board_rows.yaml worlds/examples/hallway_world.yaml tests/data/worlds/two_rooms.yaml}; do
  for a in 1 2 3 4 5; do for d in 1 2 3 4 5; do for s in 1 2 3; do
    out=$($cobuild run "$w" --assembly $a --delivery $d --seed $s | head -n 1)
    runs=$((runs + 1))
    if ! grep -q "complete .*, 0 violations" <<< "$out"; then bad=$((bad + 1)); echo "$w $a/$d seed $s: $out"; fi
  done; done; done
done
echo "$runs runs, $bad not complete without violations"
