#!/usr/bin/env bash
# Footprint-aware planning against the grid planner it replaced (issue #17):
# the airplane with physics (3 + 2 robots, seed 1), RUNS times, alternating
# run by run with BASELINE (a cobuild binary of the disc planner) so that both
# see the same host. Prints per run the wall time, the paths share and the
# planning time per drive (paths share / the drives and steps in the run
# log) and the physics share, then the medians and their ratios.
# Usage: BASELINE=<binary> bash bench/footprint_bench.sh   (env: COBUILD, RUNS, WORLD, ROBOTS)
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
world=${WORLD:-worlds/airplane.yaml}
runs=${RUNS:-5}
read -r assembly delivery <<< "${ROBOTS:-3 2}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: > "$tmp/runs.txt"
for i in $(seq "$runs"); do
  for who in new ${BASELINE:+baseline}; do
    bin=$cobuild
    [ "$who" = baseline ] && bin=$BASELINE
    "$bin" run "$world" --assembly "$assembly" --delivery "$delivery" --report "$tmp/r.json" --log "$tmp/log.csv" \
      > /dev/null || true
    python3 - "$who" "$tmp/r.json" "$tmp/log.csv" >> "$tmp/runs.txt" <<'PY'
import json, sys
who, report, log = sys.argv[1:4]
r = json.load(open(report))
drives = sum(1 for line in open(log) if ",move," in line)
paths = r["wall_shares_s"]["paths"]
print(who, r["placed"], r["parts"], r["wall_s"], paths, drives, 1e3 * paths / max(1, drives), r["wall_shares_s"]["physics"])
PY
  done
done
python3 - "$tmp/runs.txt" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
med = {}
for who in ("new", "baseline"):
    mine = [r for r in rows if r[0] == who]
    if not mine:
        continue
    for r in mine:
        print(f"{who}: placed {r[1]}/{r[2]}, wall {float(r[3]):.3f} s, paths {float(r[4]):.3f} s, {r[5]} drives, "
              f"{float(r[6]):.3f} ms a drive, physics {float(r[7]):.3f} s")
    med[who] = [statistics.median(float(r[k]) for r in mine) for k in (3, 4, 6, 7)]
    print(f"{who} medians of {len(mine)}: wall {med[who][0]:.3f} s, paths {med[who][1]:.3f} s, {med[who][2]:.3f} ms a drive, "
          f"physics {med[who][3]:.3f} s")
if len(med) == 2:
    print("new / baseline: wall %.2f, paths %.2f, per drive %.2f, physics %.2f" % tuple(a / b for a, b in zip(med["new"], med["baseline"])))
PY
