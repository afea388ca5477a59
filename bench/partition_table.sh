#!/usr/bin/env bash
# The hull vertex swap table of bench/RESULTS.md (issue #4): 300 random sets
# per configuration, uniform and Gaussian, both variants; then the growth
# curve with 32 robots. Usage: bench/partition_table.sh [SETS] (default 300).
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
sets=${1:-300}
echo "| variant | dist | points/robots | steps mean/max | msgs/robot | wall median / max (ms) | σ/mean point mean / worst | Voronoi σ ratio mean | disjoint |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for variant in plain swap; do
  for dist in uniform gauss; do
    for cfg in "250 5" "500 5" "500 12"; do
      set -- $cfg
      $cobuild partition --random "$1" --robots "$2" --dist "$dist" --sets "$sets" --variant "$variant" --json |
        python3 -c "
import json,sys
r=json.load(sys.stdin)
print(f\"| {r['variant']} | {r['source']} | {r['points']}/{r['robots']} | {r['steps_mean']:.1f}/{r['steps_max']:.0f} | {r['messages_per_robot']:.0f} | {r['wall_ms_median']:.2f} / {r['wall_ms_max']:.2f} | {r['sigma_ratio_mean']:.3f} / {r['sigma_ratio_worst']:.3f} | {r['voronoi_sigma_ratio_mean']:.1f} | {'yes' if r['disjoint_hulls'] and r['hulls_match_partitions'] else 'NO'} |\")"
    done
  done
done
echo
echo "3-D (cones3d) against the floor, 500 points / 12 robots, uniform, the same sets one after the other:"
for variant in plain swap; do
  for space in cones3d floor; do
    $cobuild partition --random 500 --robots 12 --sets "$sets" --space "$space" --variant "$variant" --json
  done | python3 -c "
import json,sys
r3,r2=[json.loads(l) for l in sys.stdin]
ok=lambda r:'yes' if r['disjoint_hulls'] and r['hulls_match_partitions'] else 'NO'
print(f\"  {r3['variant']}: 3-D median {r3['wall_ms_median']:.1f} ms (max {r3['wall_ms_max']:.1f}), σ ratio mean {r3['sigma_ratio_mean']:.3f} worst {r3['sigma_ratio_worst']:.3f}, disjoint {ok(r3)}, converged {'yes' if r3['converged'] else 'NO'}; floor median {r2['wall_ms_median']:.2f} ms; ratio {r3['wall_ms_median']/r2['wall_ms_median']:.0f}x\")"
done
echo
echo "growth, 32 robots, uniform, comm_radius 3 m, one set:"
for n in 1000 10000 100000; do
  $cobuild partition --random "$n" --robots 32 --comm-radius 3 --json |
    python3 -c "import json,sys; r=json.load(sys.stdin); print(f\"  {r['points']} points: {r['wall_ms_median']/1000:.2f} s, {r['steps_mean']:.0f} steps, σ ratio {r['sigma_ratio_mean']:.3f}\")"
done
