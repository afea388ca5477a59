#!/usr/bin/env bash
# Whole-run benchmarks of issue #6.
#  1. A 10^4-part world without physics (controller work: ordering,
#     partitioning, agents, the event loop):
#     - in one process, loaded once and run 9 times (bench/construction_bench);
#     - as users run it, one `cobuild run` process a run, RUNS times; with
#       BASELINE=<another cobuild binary>, alternating with it run by run, so
#       that the two see the same host, and the ratio of the medians.
#  2. Physics-checked runs of the test worlds, the largest (the airplane) last,
#     with the wall-time shares from the report.
# Usage: bash bench/run_bench.sh   (env: COBUILD, BENCH_DIR, BASELINE, RUNS)
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
bench_dir=${BENCH_DIR:-./build/bench}
runs=${RUNS:-9}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 bench/grid_world.py "$tmp/big.yaml"
echo "== grid-10k without physics, in one process"
"$bench_dir/construction_bench" "$tmp/big.yaml" 9

echo "== grid-10k without physics, one cobuild run a process, $runs runs"
: > "$tmp/runs.txt"
for i in $(seq "$runs"); do
  for who in new ${BASELINE:+baseline}; do
    bin=$cobuild
    [ "$who" = baseline ] && bin=$BASELINE
    "$bin" run "$tmp/big.yaml" --no-physics --report "$tmp/r.json" > /dev/null || true
    python3 -c "import json; r=json.load(open('$tmp/r.json')); s=r['wall_shares_s']; print('$who', r['placed'], r['wall_s'], s['partitioning'], s['ordering'])" >> "$tmp/runs.txt"
  done
done
python3 - "$tmp/runs.txt" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
medians = {}
for who in ("new", "baseline"):
    mine = [list(map(float, r[1:])) for r in rows if r[0] == who]
    if not mine:
        continue
    placed = mine[0][0]
    wall = statistics.median(r[1] for r in mine)
    medians[who] = wall
    print(f"{who}: median wall {wall:.4f} s -> {placed / wall:.0f} placements/s "
          f"(partitioning {statistics.median(r[2] for r in mine):.4f} s, ordering {statistics.median(r[3] for r in mine):.4f} s;"
          f" walls {' '.join(f'{r[1]:.4f}' for r in mine)})")
if len(medians) == 2:
    print(f"baseline / new median wall: {medians['baseline'] / medians['new']:.2f}x")
PY

echo "== physics-checked runs (3 assembly, 2 delivery robots)"
for w in worlds/examples/hallway_world.yaml tests/data/worlds/two_rooms.yaml worlds/airplane.yaml; do
  "$cobuild" run "$w" --assembly 3 --delivery 2 --report "$tmp/p.json" > /dev/null || true
  python3 -c "import json; r=json.load(open('$tmp/p.json')); s=r['wall_shares_s']; print(f\"{r['world']} with physics: {r['placed']} of {r['parts']} parts, wall {r['wall_s']:.3f} s: physics {s['physics']:.3f}, paths {s['paths']:.3f}, ordering {s['ordering']:.4f}, partitioning {s['partitioning']:.4f}\")"
done
