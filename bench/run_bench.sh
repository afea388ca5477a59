#!/usr/bin/env bash
# Whole-run benchmarks of issue #6: a 10^4-part world without physics
# (controller work: ordering, partitioning, agents), and physics-checked runs
# of the test worlds, with the wall-time shares from the report.
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/engine/cobuild}
tmp=$(mktemp -d)
python3 - "$tmp/big.yaml" <<'PY'
import sys
n = 100  # n x n floor tiles, entries along x = 0, 4-neighbour access
lines = ["format_version: 1", "name: grid-10k", "blueprint:", "  types:", "    tile: {box: [0.09, 0.09, 0.02], mass: 0.1}", "  parts:"]
for y in range(n):
    for x in range(n):
        acc = [f"t{x+dx}_{y+dy}" for dx, dy in ((-1,0),(1,0),(0,-1),(0,1)) if 0 <= x+dx < n and 0 <= y+dy < n]
        lines.append(f"    - {{id: t{x}_{y}, type: tile, at: [{0.1*x:.2f}, {0.1*y:.2f}, 0.01], entry: {'true' if x == 0 else 'false'}, access_from: [{', '.join(acc)}]}}")
lines += ["robots: {assembly: 5, delivery: 4, comm_radius: 3.0}"]
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
for i in 1 2 3; do
  $cobuild run "$tmp/big.yaml" --no-physics --report "$tmp/r$i.json" > /dev/null || true
  python3 -c "import json; r=json.load(open('$tmp/r$i.json')); print(f\"grid-10k no physics: {r['placed']} placements, {r['events']} events, wall {r['wall_s']:.2f} s -> {r['placed']/r['wall_s']:.0f} placements/s; shares ordering {r['wall_shares_s']['ordering']:.2f} s, partitioning {r['wall_shares_s']['partitioning']:.2f} s\")"
done
for w in worlds/examples/hallway_world.yaml tests/data/worlds/two_rooms.yaml; do
  $cobuild run "$w" --assembly 3 --delivery 2 --report "$tmp/p.json" > /dev/null || true
  python3 -c "import json; r=json.load(open('$tmp/p.json')); s=r['wall_shares_s']; print(f\"{r['world']} with physics: {r['placed']} parts, wall {r['wall_s']:.3f} s: physics {s['physics']:.3f}, paths {s['paths']:.3f}, ordering {s['ordering']:.4f}, partitioning {s['partitioning']:.4f}\")"
done
rm -rf "$tmp"
