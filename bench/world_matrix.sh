#!/usr/bin/env bash
# The full world matrix: every shipped world and the two rooms, 1..5 assembly
# x 1..5 delivery robots x seeds 1..3, physics on, with one controller.
# Prints one line per run that is not complete without violations, a count,
# and the mean makespan and messages per world (for comparing controllers).
#   CONTROLLER=paper|centralized (default paper)
#   WORLDS="a.yaml b.yaml" runs only those; CSV=FILE keeps every run's row;
#   RUN_TIMEOUT=S stops a run after S s of wall time (default 900), counted as not complete
set -uo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
controller=${CONTROLLER:-paper}
csv=${CSV:-$(mktemp)}
echo "world,assembly,delivery,seed,ok,makespan_s,messages,refused" > "$csv"
runs=0; bad=0
for w in ${WORLDS:-worlds/airplane.yaml worlds/solid_box.yaml worlds/empty_box.yaml worlds/board_box.yaml worlds/board_rows.yaml worlds/examples/hallway_world.yaml tests/data/worlds/two_rooms.yaml}; do
  for a in 1 2 3 4 5; do for d in 1 2 3 4 5; do for s in 1 2 3; do
    out=$(timeout "${RUN_TIMEOUT:-900}" $cobuild run "$w" --assembly $a --delivery $d --seed $s --controller "$controller" | head -n 1)
    [ -n "$out" ] || out="no report within ${RUN_TIMEOUT:-900} s"
    runs=$((runs + 1))
    ok=1
    if ! grep -q "complete .*, 0 violations" <<< "$out"; then ok=0; bad=$((bad + 1)); echo "$w $a/$d seed $s: $out"; fi
    makespan=$(sed -E 's/.* parts in ([0-9.]+) s simulated.*/\1/' <<< "$out")
    messages=$(sed -E 's/.* ([0-9]+) messages.*/\1/' <<< "$out")
    refused=$(sed -E 's/.* ([0-9]+) refused.*/\1/' <<< "$out")
    echo "$w,$a,$d,$s,$ok,$makespan,$messages,$refused" >> "$csv"
  done; done; done
done
echo "$runs runs with the $controller controller, $bad not complete without violations"
awk -F, 'NR > 1 { n[$1]++; m[$1] += $6; g[$1] += $7 } END { for (w in n) printf "%s: mean makespan %.1f s, mean messages %.0f (%d runs)\n", w, m[w] / n[w], g[w] / n[w], n[w] }' "$csv" | sort
