#!/usr/bin/env bash
# usage: baseline.sh COBUILD WORLDS_DIR DATA WORK
# Baselines of run and validate: a saved one passes on the next run, another
# seed fails a strict one (the order of placements) and passes a
# completion-only one, a moved part is named with its distance, a bad file
# is bad input with its line and column.
set -euo pipefail
cobuild=$1; worlds=$2; data=$3; work=$4
mkdir -p "$work"
w=$worlds/examples/hallway_world.yaml
"$cobuild" run "$w" --seed 1 --save-baseline "$work/strict.yaml" > /dev/null
"$cobuild" run "$w" --seed 1 --save-baseline "$work/completion.yaml" --baseline-level completion > /dev/null
"$cobuild" run "$w" --seed 1 --baseline "$work/strict.yaml" | grep -q "baseline .*strict.yaml: the same"
set +e
out=$("$cobuild" run "$w" --seed 2 --baseline "$work/strict.yaml"); rc=$?
set -e
[ "$rc" -eq 1 ] || { echo "another seed passed a strict baseline"; exit 1; }
grep -q "order of a[0-9]: placement [0-9]* is " <<< "$out"
"$cobuild" run "$w" --seed 2 --baseline "$work/completion.yaml" | grep -q "the same"
# a part 5 mm off in the baseline: named, with the distance and the tolerance
python3 - "$work/strict.yaml" "$work/moved.yaml" <<'PY'
import re, sys
lines = open(sys.argv[1]).read().split("\n")
for i, l in enumerate(lines):
    m = re.match(r'  "([^"]+)": \[([-0-9.]+), (.*)\]$', l)
    if m:
        lines[i] = f'  "{m.group(1)}": [{float(m.group(2)) + 0.005:.6f}, {m.group(3)}]'
        print(m.group(1), file=open(sys.argv[2] + ".part", "w"))
        break
open(sys.argv[2], "w").write("\n".join(lines))
PY
part=$(cat "$work/moved.yaml.part")
set +e
out=$("$cobuild" run "$w" --seed 1 --baseline "$work/moved.yaml"); rc=$?
set -e
[ "$rc" -eq 1 ]
grep -q "$part: final position .* is 0.0050 m from the baseline's .*, tolerance 0.0010 m" <<< "$out"
# a bad baseline: bad input, where
printf 'kind: run\nlevel: strict\ncolour: red\n' > "$work/bad.yaml"
set +e
out=$("$cobuild" run "$w" --seed 1 --baseline "$work/bad.yaml" 2>&1); rc=$?
set -e
[ "$rc" -eq 2 ]
grep -q "bad.yaml:3:1: error: unknown key 'colour' in a baseline" <<< "$out"
# validate: the verdicts; the leaning tower's compared with the straight start of it
"$cobuild" validate "$data/worlds/leaning_tower.yaml" --save-baseline "$work/validate.yaml" > /dev/null || true
"$cobuild" validate "$data/worlds/leaning_tower.yaml" --baseline "$work/validate.yaml" | grep -q "the same"
sed 's/missing: \["b06", /missing: [/' "$work/validate.yaml" > "$work/validate_less.yaml"
set +e
out=$("$cobuild" validate "$data/worlds/leaning_tower.yaml" --baseline "$work/validate_less.yaml"); rc=$?
set -e
[ "$rc" -eq 1 ]
grep -q "missing dependency: + b06 (not in the baseline)" <<< "$out"
echo "baseline: ok"
