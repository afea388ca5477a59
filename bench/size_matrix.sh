#!/usr/bin/env bash
# Generated box worlds over sizes, layer counts, hallway widths and robot
# counts (issue #17): generate (refused sizes are counted), then run with
# physics, JOBS runs at a time; one CSV row a run and a summary line.
# Usage: bash bench/size_matrix.sh
#   env: COBUILD, SIZES ("2 3 4 5 6 7"), LAYERS ("1 3 5"), HALLS ("default fill"),
#        ROBOTS ("2+2 5+4"; "all": every A+D with A, D in 1..5), SEEDS ("1"),
#        KINDS ("solid-box empty-box"), JOBS (1), CSV (a file)
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=$(realpath "${COBUILD:-./build/cli/cobuild}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
csv=${CSV:-$tmp/size_matrix.csv}
robots=${ROBOTS:-2+2 5+4}
if [ "$robots" = all ]; then
  robots=$(for a in 1 2 3 4 5; do for d in 1 2 3 4 5; do printf '%s+%s ' "$a" "$d"; done; done)
fi
# the worlds, in order; then one line a run: key, world, assembly, delivery, seed
: > "$tmp/refused"
: > "$tmp/jobs"
n_job=0
for kind in ${KINDS:-solid-box empty-box}; do
  for n in ${SIZES:-2 3 4 5 6 7}; do
    for layers in ${LAYERS:-1 3 5}; do
      for hall in ${HALLS:-default fill}; do
        opt=()
        [ "$hall" = fill ] && opt=(--hallway-width "$(python3 -c "print($n * 0.2)")")
        world=$tmp/$kind-$n-$layers-$hall.yaml
        if ! "$cobuild" generate "$kind" --size "$n" --layers "$layers" "${opt[@]}" --output "$world" 2> "$tmp/err"; then
          echo "$kind,$n,$layers,$hall,,,,refused,,,,,,," >> "$tmp/refused"
          continue
        fi
        for r in $robots; do
          for seed in ${SEEDS:-1}; do
            n_job=$((n_job + 1))
            printf '%06d %s %s %s %s %s\n' "$n_job" "$kind,$n,$layers,$hall" "$world" "${r%+*}" "${r#*+}" "$seed" >> "$tmp/jobs"
          done
        done
      done
    done
  done
done
export cobuild tmp
run_one() {
  local id=$1 key=$2 world=$3 a=$4 d=$5 seed=$6
  "$cobuild" run "$world" --assembly "$a" --delivery "$d" --seed "$seed" --report "$tmp/r$id.json" > /dev/null || true
  python3 - "$tmp/r$id.json" "$key,$a,$d,$seed" > "$tmp/row$id" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},yes,{int(r['complete'])},{r['placed']},{r['parts']},{len(r['violations'])},{r['refusals']},{r['makespan_s']:.1f},{r['wall_s']:.2f}")
PY
  rm -f "$tmp/r$id.json"
}
export -f run_one
xargs -P "${JOBS:-1}" -L 1 bash -c 'run_one "$@"' _ < "$tmp/jobs"
{
  echo "kind,size,layers,hallway,assembly,delivery,seed,generated,complete,placed,parts,violations,refused,makespan_s,wall_s"
  cat "$tmp/refused"
  cat /dev/null $(ls "$tmp"/row* 2> /dev/null | sort)
} > "$csv.tmp" && mv "$csv.tmp" "$csv"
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
