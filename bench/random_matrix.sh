#!/usr/bin/env bash
# Random layouts nobody wrote by hand (bench/random_worlds.py), each run with
# both controllers and SEEDS, physics on, JOBS runs at a time, with the
# world's own robot counts. Prints one line per run that is not complete
# without violations and a count; CSV keeps every run's row.
# Usage: bash bench/random_matrix.sh
#   env: COBUILD, FIRST (1), LAST (40), SEEDS ("1 2"), JOBS (2), CSV (a file)
set -euo pipefail
cd "$(dirname "$0")/.."
cobuild=$(realpath "${COBUILD:-./build/cli/cobuild}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
csv=${CSV:-$tmp/random_matrix.csv}
python3 bench/random_worlds.py "${FIRST:-1}" "${LAST:-40}" "$tmp"
for w in "$tmp"/random_*.yaml; do
  for c in paper centralized; do for s in ${SEEDS:-1 2}; do echo "$w $c $s"; done; done
done > "$tmp/jobs"
# one line a run: world, controller, seed, then the summary's first line
export COBUILD_BIN=$cobuild
xargs -P "${JOBS:-2}" -L 1 sh -c \
  'printf "%s,%s,%s,%s\n" "$(basename "$1" .yaml)" "$2" "$3" "$("$COBUILD_BIN" run "$1" --controller "$2" --seed "$3" | head -n 1)"' \
  run < "$tmp/jobs" | sort -t, -k1,1V -k2,2 -k3,3n > "$tmp/out"
echo "world,controller,seed,ok,makespan_s,refused" > "$csv"
bad=0
while IFS=, read -r world controller seed summary; do
  ok=1
  if ! grep -q "complete .*, 0 violations" <<< "$summary"; then ok=0; bad=$((bad + 1)); echo "$world $controller seed $seed: $summary"; fi
  makespan=$(sed -E 's/.* parts in ([0-9.]+) s simulated.*/\1/' <<< "$summary")
  refused=$(sed -E 's/.* ([0-9]+) refused.*/\1/' <<< "$summary")
  echo "$world,$controller,$seed,$ok,$makespan,$refused" >> "$csv"
done < "$tmp/out"
echo "$(($(wc -l < "$csv") - 1)) runs of $(ls "$tmp"/random_*.yaml | wc -l) random worlds, $bad not complete without violations"
