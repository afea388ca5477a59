#!/usr/bin/env bash
# Generated airplanes with physics, 3 + 2 robots, seed 1 (issue #18): the
# run with the static screen against the same world with `physics.screen:
# false`, alternating; per size the verdicts (complete, violations, what the
# final check called drift) and the physics wall-time share of each.
# Usage: bash bench/airplane_screen.sh     env: COBUILD, SIZES ("9 18 27 36 45")
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=${COBUILD:-./build/cli/cobuild}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| stations | parts | screen: complete, violations | physics s | no screen: complete, violations | physics s | ratio | drift (screen) |"
echo "| ---: | ---: | --- | ---: | --- | ---: | ---: | --- |"
for n in ${SIZES:-9 18 27 36 45}; do
  "$cobuild" generate airplane --size "$n" --layers 4 --output "$tmp/on.yaml" > /dev/null
  sed 's/tol_angle_deg: 1.0}/tol_angle_deg: 1.0, screen: false}/' "$tmp/on.yaml" > "$tmp/off.yaml"
  for v in on off; do
    "$cobuild" run "$tmp/$v.yaml" --assembly 3 --delivery 2 --seed 1 --report "$tmp/$v.json" > /dev/null || true
  done
  python3 - "$tmp/on.json" "$tmp/off.json" "$n" <<'PY'
import json, sys
on, off = (json.load(open(f)) for f in sys.argv[1:3])
def verdict(r):
    kinds = ",".join(sorted({v["kind"] for v in r["violations"]})) or "none"
    return f"{'yes' if r['complete'] else 'no'} {r['placed']}/{r['parts']}, {len(r['violations'])} ({kinds})"
pon, poff = on["wall_shares_s"]["physics"], off["wall_shares_s"]["physics"]
drift = on["checks"]["drift"] or "-"
print(f"| {sys.argv[3]} | {on['parts']} | {verdict(on)} | {pon:.2f} | {verdict(off)} | {poff:.2f} | {pon / poff:.2f} | {drift} |")
PY
done
