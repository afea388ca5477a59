#!/usr/bin/env bash
# Regenerates docs/REPRODUCTION.md: the paper's results of sections III-C and V
# measured with cobuild (sweeps with physics, -j 2), each with its command.
#
#   bash scripts/reproduce.sh            # the paper's scale (50 runs a configuration)
#   RUNS=5 MATRIX_RUNS=1 bash scripts/reproduce.sh   # a smaller, quicker version
#
# env: COBUILD (default ./build/cli/cobuild), JOBS (2), RUNS (Fig. 5 runs per
#      ordering, 50), MATRIX_RUNS (runs per robot combination of the full
#      matrix, 50; 0: none), AIRPLANE_SEEDS (V-A, 10), BOARD_RUNS (V-B, 50),
#      SETS (III-C point sets a row, 300), OUT (results, out/reproduce).
# Finished runs are kept in OUT: a second call resumes where one stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
jobs=${JOBS:-2}
runs=${RUNS:-50}
matrix_runs=${MATRIX_RUNS:-50}
airplane_seeds=${AIRPLANE_SEEDS:-10}
board_runs=${BOARD_RUNS:-50}
sets=${SETS:-300}
out=${OUT:-out/reproduce}
python=/usr/bin/python3
[ -x "$python" ] || python=python3
mkdir -p "$out"
stamp() { echo "reproduce: $(date -u +%H:%M:%S) $*" >&2; }
timed() {  # NAME COMMAND...: runs it, recording its wall time in OUT/times.txt
  local name=$1 start end
  shift
  start=$(date +%s)
  "$@" > "$out/$name.log" 2>&1 || true
  end=$(date +%s)
  # a sweep that found every run finished (resumed) keeps the time it took
  if grep -Eq '^sweep: ([0-9]+) of \1 runs are finished' "$out/$name.log"; then return; fi
  sed -i "/^$name /d" "$out/times.txt" 2>/dev/null || true
  echo "$name $((end - start))" >> "$out/times.txt"
}

# Fig. 4's layout: the solid box filling the end of the hallway (built from
# the back), its reachability derived for ground robots
"$cobuild" generate solid-box --size 5 --layers 4 --hallway-width 1.0 --output "$out/solid_box_fill.yaml"
# the same for the empty box: the shipped one's 6 x 6 x 4 blocks filling the hallway's end
"$cobuild" generate empty-box --size 6 --layers 4 --hallway-width 1.2 --output "$out/empty_box_fill.yaml"

stamp "III-C: partitions"
: > "$out/partition.jsonl"
for variant in plain swap; do
  for dist in uniform gauss; do
    for cfg in "250 5" "500 5" "500 12"; do
      set -- $cfg
      "$cobuild" partition --random "$1" --robots "$2" --dist "$dist" --sets "$sets" --variant "$variant" --json \
        >> "$out/partition.jsonl" || true
    done
  done
done

stamp "Fig. 5: $runs runs an ordering, 5 + 4 robots, two layouts"
for layout in fill shipped; do
  world=$out/solid_box_fill.yaml
  [ "$layout" = shipped ] && world=worlds/solid_box.yaml
  timed "fig5_$layout" "$cobuild" sweep "$world" --assembly 5 --delivery 4 --runs "$runs" --seed 1 \
    --orderings mass,uniform --out "$out/fig5_$layout" -j "$jobs"
done

# the same world with its parts listed in another order: a part's place in
# the file breaks ties between equal masses (uniform mass: every placeable part)
"$python" scripts/shuffle_parts.py "$out/solid_box_fill.yaml" "$out/solid_box_fill_shuffled.yaml" 1
timed fig5_shuffled "$cobuild" sweep "$out/solid_box_fill_shuffled.yaml" --assembly 5 --delivery 4 --runs "$runs" \
  --seed 1 --orderings mass,uniform --out "$out/fig5_shuffled" -j "$jobs"

stamp "V-A: the airplane, 3 + 2 robots, $airplane_seeds seeds"
timed airplane "$cobuild" sweep worlds/airplane.yaml --assembly 3 --delivery 2 --seeds "1-$airplane_seeds" \
  --out "$out/airplane" -j "$jobs"

stamp "V-B: the board box, 2 + 2 robots, $board_runs runs"
timed board_box "$cobuild" sweep worlds/board_box.yaml --assembly 2 --delivery 2 --runs "$board_runs" --seed 1 \
  --out "$out/board_box" -j "$jobs"

stamp "V: the full matrix, 1-5 x 1-5 robots, $matrix_runs runs each, three worlds"
# both boxes as in Fig. 4, filling the end of the hallway, and the airplane
for w in solid_box empty_box airplane; do
  [ "$matrix_runs" -gt 0 ] || break  # MATRIX_RUNS=0: no matrix
  world=$out/${w}_fill.yaml
  [ "$w" = airplane ] && world=worlds/airplane.yaml
  timed "matrix_$w" "$cobuild" sweep "$world" --assembly 1-5 --delivery 1-5 --runs "$matrix_runs" --seed 1 \
    --out "$out/matrix_$w" -j "$jobs"
done

"$cobuild" plot "$out" > /dev/null  # partition.jsonl: σ against points and robots
for d in "$out"/fig5_fill "$out"/fig5_shipped "$out"/fig5_shuffled "$out"/airplane "$out"/board_box; do
  "$cobuild" plot "$d" > /dev/null
done
stamp "the report"
"$python" scripts/reproduce_report.py "$out" docs/REPRODUCTION.md \
  --runs "$runs" --matrix-runs "$matrix_runs" --airplane-seeds "$airplane_seeds" --board-runs "$board_runs" --sets "$sets" \
  --jobs "$jobs"
stamp "done: docs/REPRODUCTION.md"
