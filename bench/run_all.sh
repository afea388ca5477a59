#!/usr/bin/env bash
# The goals table of the performance issue (#22), measured now, each figure
# against its baseline from the same run where the goal is a ratio:
#   - the partition, 500 points / 12 robots, swap variant, against an exact
#     centralized solver on the same sets (bench/partition_bench);
#   - the partition at 10^5 points / 32 robots (median of RUNS processes);
#   - the partition in 3-D against 2-D on the same sets (bench/partition_table.sh's rows);
#   - a local stability check in a 10 x 10 x 10 cube, its verdicts against the naive scheme
#     (bench/stability_bench);
#   - the airplane with physics, 3 + 2 robots (median wall time of RUNS runs);
#   - the cost per part of generated airplanes, 9 against 36 stations (physics and paths);
#   - a 10^4-part floor without physics, placements per second (bench/construction_bench);
#   - the frame pipeline at 1280 x 720 (bench/render_bench).
# The paper's full matrix within 2 hours is `scripts/reproduce.sh` (hours: not run here).
# Usage: bash bench/run_all.sh     env: COBUILD, BENCH_DIR, RUNS (3), SETS (300), SETS_3D (30)
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
bench_dir=${BENCH_DIR:-./build/bench}
runs=${RUNS:-3}
sets=${SETS:-300}
sets_3d=${SETS_3D:-30}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { python3 -c "import statistics,sys; print(f'{statistics.median(float(x) for x in sys.argv[1:]):.3f}')" "$@"; }
row() { echo "| $1 | $2 | $3 | $4 |"; }

echo "| goal | measured | baseline, same run | met |"
echo "| --- | --- | --- | --- |"

# partition 500 / 12, swap, against the centralized reference
"$bench_dir/partition_bench" 500 12 "$sets" swap uniform > "$tmp/partition.txt"
read -r hvs_ms hvs_sigma hvs_worst ref_ms ref_sigma ratio < <(python3 - "$tmp/partition.txt" <<'PY'
import sys
rows = [l.split("|") for l in open(sys.argv[1]) if l.startswith("| hull") or l.startswith("| balanced")]
h, r = [[c.strip() for c in row] for row in rows]
print(h[2], h[4], h[5], r[2], r[4], float(h[2]) / float(r[2]))
PY
)
met=$(python3 -c "print('yes' if $hvs_ms <= 2.6 else 'no')")
row "partition 500/12 swap: median ≤ 2.6 ms, σ unchanged ($sets sets)" \
    "$hvs_ms ms, σ/mean point $hvs_sigma mean, $hvs_worst worst" \
    "network simplex $ref_ms ms, σ $ref_sigma mean (ratio $(printf %.1f "$ratio"))" "$met"

# partition 10^5 / 32
walls=()
for _ in $(seq "$runs"); do
  "$cobuild" partition --random 100000 --robots 32 --comm-radius 3 --json > "$tmp/big.json"
  walls+=("$(python3 -c "import json; print(json.load(open('$tmp/big.json'))['wall_ms_median'] / 1000)")")
done
w=$(median "${walls[@]}")
row "partition 10^5 points / 32 robots ≤ 2 s" "$w s (median of $runs)" "-" "$(python3 -c "print('yes' if $w <= 2 else 'no')")"

# 3-D against 2-D, both variants
for variant in plain swap; do
  "$cobuild" partition --random 500 --robots 12 --sets "$sets_3d" --space cones3d --variant "$variant" --json > "$tmp/c3.json" || true
  "$cobuild" partition --random 500 --robots 12 --sets "$sets_3d" --space floor --variant "$variant" --json > "$tmp/c2.json"
  python3 - "$tmp/c3.json" "$tmp/c2.json" "$variant" "$sets_3d" <<'PY'
import json, sys
r3, r2 = (json.load(open(f)) for f in sys.argv[1:3])
ok = r3["disjoint_hulls"] and r3["hulls_match_partitions"] and r3["converged"]
ratio = r3["wall_ms_median"] / r2["wall_ms_median"]
print(f"| partition 3-D 500/12 {sys.argv[3]}: disjoint, converged, ≤ 10x 2-D ({sys.argv[4]} sets) | "
      f"{r3['wall_ms_median']:.2f} ms, {'disjoint and converged' if ok else 'INVARIANT OR CONVERGENCE FAILED'} | "
      f"2-D {r2['wall_ms_median']:.2f} ms (ratio {ratio:.1f}) | {'yes' if ok and ratio <= 10 else 'no'} |")
PY
done

# stability check at 10^3 parts, verdicts against the naive scheme
"$bench_dir/stability_bench" 10 100 > "$tmp/stability.txt"
python3 - "$tmp/stability.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
local = float(re.search(r"\| local \(2 hops, early stop\) and the screen \| \d+ \| ([\d.]+)", text).group(1))
naive = float(re.search(r"\| naive [^|]*\| \d+ \| ([\d.]+)", text).group(1))
disagree = int(re.search(r"verdicts that disagree: (\d+)", text).group(1))
digest = re.search(r"verdict hash ([0-9a-f]+)", text).group(1)
print(f"| stability check at 10^3 parts ≤ 2 ms, verdicts as the naive scheme's | {local:.3f} ms, hash {digest}, "
      f"{disagree} verdicts differ | naive {naive:.1f} ms a check | {'yes' if local <= 2 and disagree == 0 else 'no'} |")
PY

# the airplane with physics
walls=()
for _ in $(seq "$runs"); do
  "$cobuild" run worlds/airplane.yaml --assembly 3 --delivery 2 --seed 1 --report "$tmp/air.json" > /dev/null || true
  walls+=("$(python3 -c "import json; r = json.load(open('$tmp/air.json')); print(r['wall_s'] if r['complete'] else 1e9)")")
done
w=$(median "${walls[@]}")
row "airplane 689 parts, physics, 3 + 2 ≤ 2 s" "$w s (median of $runs)" "-" "$(python3 -c "print('yes' if $w <= 2 else 'no')")"

# cost per part, 9 against 36 stations
for n in 9 36; do
  "$cobuild" generate airplane --size "$n" --layers 4 --output "$tmp/air$n.yaml" > /dev/null
  "$cobuild" run "$tmp/air$n.yaml" --assembly 3 --delivery 2 --seed 1 --report "$tmp/air$n.json" > /dev/null || true
done
python3 - "$tmp/air9.json" "$tmp/air36.json" <<'PY'
import json, sys
small, big = (json.load(open(f)) for f in sys.argv[1:3])
def per(r, k): return r["wall_shares_s"][k] / r["parts"] * 1000
ratios = {k: per(big, k) / per(small, k) for k in ("physics", "paths")}
# each share split: physics into the placements' checks and the final check,
# paths into the robots' planning and the engine's sweeps of the drives
def split(r):
    s = {k: per(r, k) for k in ("physics", "final_check", "paths", "path_checks")}
    return (f"physics {s['physics']:.2f} ms (placements {s['physics'] - s['final_check']:.2f}, final check "
            f"{s['final_check']:.2f}), paths {s['paths']:.2f} ms (planning {s['paths'] - s['path_checks']:.2f}, "
            f"sweeps {s['path_checks']:.2f})")
print(f"| cost per part, 36 stations ≤ 1.2x 9 stations, physics and paths | "
      f"36: {split(big)} a part ({big['parts']} parts) | "
      f"9: {split(small)} ({small['parts']} parts); "
      f"ratios {ratios['physics']:.2f}, {ratios['paths']:.2f} | {'yes' if max(ratios.values()) <= 1.2 else 'no'} |")
PY

# 10^4 parts without physics
python3 bench/grid_world.py "$tmp/grid.yaml"
"$bench_dir/construction_bench" "$tmp/grid.yaml" 9 > "$tmp/grid.txt"
python3 - "$tmp/grid.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
rate = int(re.search(r"-> (\d+) placements/s", text).group(1))
shares = re.search(r"partitioning ([\d.]+) s, ordering ([\d.]+) s, the rest ([\d.]+) s", text).groups()
print(f"| 10^4 parts without physics ≥ 5·10^5 placements/s | {rate} placements/s (median of 9) | "
      f"partitioning {shares[0]} s, ordering {shares[1]} s, the rest {shares[2]} s | {'yes' if rate >= 500000 else 'no'} |")
PY

# the frame pipeline (median of RUNS runs of 60 frames)
for k in $(seq "$runs"); do "$bench_dir/render_bench" 60 > "$tmp/render$k.txt"; done
python3 - "$runs" "$tmp"/render*.txt <<'PY'
import re, statistics, sys
texts = [open(f).read() for f in sys.argv[2:]]
def median(label):
    return statistics.median(float(re.search(label + r" \| ([\d.]+)", t).group(1)) for t in texts)
overlapped, serial = median("frame dump, encoding overlapped"), median("frame dump, serial")
print(f"| frames 1280 x 720, render + PNG overlapped ≥ 60 frames/s | {overlapped:.1f} frames/s (median of {sys.argv[1]}) | "
      f"serial {serial:.1f} frames/s | {'yes' if overlapped >= 60 else 'no'} |")
PY
echo "| the paper's full matrix with physics within 2 h at -j 2 | not run here: \`bash scripts/reproduce.sh\` | - | - |"
