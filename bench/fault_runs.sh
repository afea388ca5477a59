#!/usr/bin/env bash
# Fault runs (issue #21, README "Faults"): the issue's two runs over several
# seeds, then every shipped world (and the two rooms) with an assembly and a
# delivery robot lost and 10 % of the messages lost, each against the same
# run without faults. One table row a run, then a summary line.
# Usage: bash bench/fault_runs.sh
#   env: COBUILD (the binary), SEEDS ("1 2 3 4 5": the issue's runs),
#        SWEEP_SEEDS ("1 2 3 4": the shipped worlds)
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
run() {  # label, then the run's arguments
  local label=$1
  shift
  n=$((n + 1))
  "$cobuild" run "$@" --report "$tmp/$n.json" > /dev/null || true
  echo "$label" > "$tmp/$n.label"
}
for s in ${SEEDS:-1 2 3 4 5}; do
  run "solid box 5+4, loss 0.1, a1@150 d1@200, seed $s" worlds/solid_box.yaml --assembly 5 --delivery 4 \
    --message-loss 0.1 --lose-robot a1@150,d1@200 --seed "$s"
done
for s in ${SEEDS:-1 2 3 4 5}; do
  [ "$s" -le 3 ] || continue  # the airplane's runs are long: three seeds
  run "airplane 3+2, a1@300, seed $s" worlds/airplane.yaml --lose-robot a1@300 --seed "$s"
done
for w in worlds/solid_box.yaml worlds/empty_box.yaml worlds/board_box.yaml worlds/board_rows.yaml \
         tests/data/worlds/two_rooms.yaml worlds/examples/hallway_world.yaml; do
  for s in ${SWEEP_SEEDS:-1 2 3 4}; do
    ta=$(( (s * 37) % 200 + 20 )); td=$(( (s * 53) % 250 + 10 ))
    lost="a$((s % 3))@$ta,d$(((s + 1) % 3))@$td"
    run "$(basename "$w" .yaml) 3+3, loss 0.1, ${lost/,/ }, seed $s" "$w" --assembly 3 --delivery 3 \
      --message-loss 0.1 --lose-robot "$lost" --seed "$s"
  done
done
python3 - "$tmp" "$n" <<'PY'
import json, sys
tmp, n = sys.argv[1], int(sys.argv[2])
print("| run | result | makespan s | without faults s | extra s | extra messages | messages lost | claims released |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
built = violations = 0
for k in range(1, n + 1):
    label = open(f"{tmp}/{k}.label").read().strip()
    r = json.load(open(f"{tmp}/{k}.json"))
    f = r["faults"]
    ok = r["complete"] and not r["violations"]
    built += ok
    violations += len(r["violations"])
    result = "complete" if ok else ("STUCK " if r["stuck"] else "not built ") + f"{r['placed']}/{r['parts']}"
    c = f.get("cost", {})
    print(f"| {label} | {result} | {r['makespan_s']:.1f} | {c.get('fault_free_makespan_s', float('nan')):.1f} | "
          f"{c.get('extra_makespan_s', float('nan')):+.1f} | {c.get('extra_messages', 0):+d} | {f['messages_lost']} | "
          f"{f['released_claims']} |")
print(f"\n{n} fault runs, {built} complete without violations, {violations} violations")
PY
