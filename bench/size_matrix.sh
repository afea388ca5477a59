#!/usr/bin/env bash
# Generated box worlds over sizes, layer counts, hallway widths and robot
# counts (issue #17): generate (refused sizes are counted), then run with
# physics; one CSV row a run and a summary line.
# Usage: bash bench/size_matrix.sh
#   env: COBUILD, SIZES ("2 3 4 5 6 7"), LAYERS ("1 3 5"), HALLS ("default fill"),
#        ROBOTS ("2+2 5+4"), SEEDS ("1"), KINDS ("solid-box empty-box"), CSV (a file)
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
csv=${CSV:-$tmp/size_matrix.csv}
echo "kind,size,layers,hallway,assembly,delivery,seed,generated,complete,placed,parts,violations,refused,makespan_s,wall_s" > "$csv"
for kind in ${KINDS:-solid-box empty-box}; do
  for n in ${SIZES:-2 3 4 5 6 7}; do
    for layers in ${LAYERS:-1 3 5}; do
      for hall in ${HALLS:-default fill}; do
        opt=()
        [ "$hall" = fill ] && opt=(--hallway-width "$(python3 -c "print($n * 0.2)")")
        world=$tmp/$kind-$n-$layers-$hall.yaml
        if ! "$cobuild" generate "$kind" --size "$n" --layers "$layers" "${opt[@]}" --output "$world" 2> "$tmp/err"; then
          echo "$kind,$n,$layers,$hall,,,,refused,,,,,,," >> "$csv"
          continue
        fi
        for robots in ${ROBOTS:-2+2 5+4}; do
          for seed in ${SEEDS:-1}; do
            "$cobuild" run "$world" --assembly "${robots%+*}" --delivery "${robots#*+}" --seed "$seed" \
              --report "$tmp/r.json" > /dev/null || true
            python3 - "$tmp/r.json" "$kind,$n,$layers,$hall,${robots%+*},${robots#*+},$seed" >> "$csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},yes,{int(r['complete'])},{r['placed']},{r['parts']},{len(r['violations'])},{r['refusals']},{r['makespan_s']:.1f},{r['wall_s']:.2f}")
PY
          done
        done
      done
    done
  done
done
python3 - "$csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ran = [r for r in rows if r["generated"] == "yes"]
ok = [r for r in ran if r["complete"] == "1" and r["violations"] == "0"]
refused = [r for r in rows if r["generated"] == "refused"]
print(f"{len(ran)} runs, {len(ok)} complete without violations, {sum(int(r['violations']) for r in ran)} violations, "
      f"{len(refused)} sizes refused by the generator")
for r in ran:
    if r not in ok:
        print(f"  not built: {r['kind']} {r['size']}x{r['layers']} hallway {r['hallway']} {r['assembly']}+{r['delivery']} "
              f"seed {r['seed']}: {r['placed']}/{r['parts']}")
PY
