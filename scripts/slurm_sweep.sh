#!/usr/bin/env bash
# One run of a cobuild sweep as a task of a Slurm job array: task K runs the
# sweep's run K (`cobuild sweep --index K`) into the shared result directory.
# A run's directory appears whole, so tasks never see each other's halves,
# and a task that finds its run finished does nothing.
#
#   n=$(cobuild sweep WORLD [sweep options] --list | wc -l)
#   sbatch --array=0-$((n - 1)) scripts/slurm_sweep.sh WORLD OUT [sweep options]
#   cobuild sweep WORLD [sweep options] --out OUT   # afterwards: every run is
#                                                   # finished, so this only
#                                                   # writes OUT/runs.csv and
#                                                   # OUT/summary.csv
# env: COBUILD (the binary; default: cobuild on PATH, else ./build/cli/cobuild)
#SBATCH --job-name=cobuild-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=cobuild-sweep-%A_%a.out
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-N scripts/slurm_sweep.sh WORLD OUT [sweep options]" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?not a Slurm array task (sbatch --array=...)}"
cobuild=${COBUILD:-$(command -v cobuild || echo ./build/cli/cobuild)}
world=$1
out=$2
shift 2
exec "$cobuild" sweep "$world" "$@" --out "$out" --index "$SLURM_ARRAY_TASK_ID" -j 1
