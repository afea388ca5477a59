#!/usr/bin/env bash
# usage: sweep.sh COBUILD WORLDS SCRIPTS WORK
# A small sweep end to end (2 configurations x 3 seeds, physics on): its
# rows; the same runs.csv with -j 1 and -j 2; --index K gives run K's row;
# a sweep whose worker is killed, and one killed whole, resume to the same
# file; farmed out with GNU parallel and as a Slurm job array's tasks.
set -euo pipefail
cobuild=$1; worlds=$2; scripts=$3; work=$4
rm -rf "$work"; mkdir -p "$work"
world=$worlds/board_box.yaml
args=(--assembly 1-2 --delivery 2 --runs 3 --seed 7)

"$cobuild" sweep "$world" "${args[@]}" --out "$work/j1" -j 1 > "$work/j1.out"
[ "$(tail -n +2 "$work/j1/runs.csv" | wc -l)" -eq 6 ]
[ "$(cut -d, -f8 "$work/j1/runs.csv" | grep -c '^ok$')" -eq 6 ]
[ "$(grep -c ': board-box: complete 12/12' "$work/j1.out")" -eq 6 ]
for k in 0 1 2 3 4 5; do [ -s "$work/j1/runs/00000$k/report.json" ] && [ -s "$work/j1/runs/00000$k/timeline.csv" ]; done
# the timeline has each assembly robot's partition messages so far (V-B's measure)
head -1 "$work/j1/runs/000003/timeline.csv" | grep -q ',pmsg_a0,pmsg_a1$'
[ "$(tail -1 "$work/j1/runs/000003/timeline.csv" | awk -F, '{print $(NF-1) + $NF}')" -gt 0 ]
grep -q '^paper,mass,1,2,3,3,0,' "$work/j1/summary.csv"
grep -q '^paper,mass,2,2,3,3,0,' "$work/j1/summary.csv"
# the seeds derive from (base seed, replicate): both robot counts share them
[ "$(cut -d, -f7 "$work/j1/runs.csv" | tail -n +2 | sort -u | wc -l)" -eq 3 ]

"$cobuild" sweep "$world" "${args[@]}" --out "$work/j2" -j 2 > /dev/null
cmp "$work/j1/runs.csv" "$work/j2/runs.csv"

# run 4 alone, anywhere, is the same row
"$cobuild" sweep "$world" "${args[@]}" --index 4 --out "$work/one" > /dev/null
[ "$(tail -n +2 "$work/one/runs.csv")" = "$(sed -n 6p "$work/j1/runs.csv")" ]

# a worker killed mid-run: its run is 'crashed' (exit 1); the next sweep runs it again
"$cobuild" sweep "$world" "${args[@]}" --out "$work/k" -j 1 > "$work/k.out" 2>&1 &
parent=$!
# A worker found may finish before the signal, and a finished worker not yet
# reaped still takes SIGKILL without dying of it. So each worker found is
# stopped first and killed only once it shows as stopped (T), never when it
# has exited (Z) or is gone; then the next worker is tried.
state() { ps -o stat= -p "$1" 2> /dev/null | cut -c1 || true; }
killed=
for _ in $(seq 500); do
  for child in $(pgrep -P "$parent" || true); do
    kill -STOP "$child" 2> /dev/null || continue
    s=$(state "$child")
    for _ in $(seq 100); do
      case "$s" in T|Z|'') break ;; esac
      sleep 0.01; s=$(state "$child")
    done
    if [ "$s" = T ]; then kill -9 "$child"; killed=1; break 2; fi
  done
  sleep 0.02
done
[ -n "$killed" ]
if wait "$parent"; then echo "a sweep with a killed worker passed"; exit 1; fi
grep -q 'the worker died without a result (signal 9)' "$work/k.out"
grep -q ',crashed,' "$work/k/runs.csv"
"$cobuild" sweep "$world" "${args[@]}" --out "$work/k" -j 2 > /dev/null 2> "$work/k2.err"
grep -q 'sweep: 5 of 6 runs are finished' "$work/k2.err"
cmp "$work/j1/runs.csv" "$work/k/runs.csv"

# the whole sweep killed after its first run: the rest is done on resume.
# On a loaded machine the sweep may finish all six runs before the kill
# lands; then there is nothing to resume, and the kill is tried again.
resumable=
for _ in 1 2 3 4 5; do
  rm -rf "$work/w"
  "$cobuild" sweep "$world" "${args[@]}" --out "$work/w" -j 1 > /dev/null 2>&1 &
  parent=$!
  for _ in $(seq 500); do
    [ -d "$work/w/runs/000000" ] && break
    sleep 0.02
  done
  # the sweep stopped first, so it starts no more workers, then killed; the
  # worker it leaves finishes its run (a killed one would leave a half-written
  # directory that this test's last check forbids)
  kill -STOP "$parent" 2> /dev/null || true
  children=$(pgrep -P "$parent" || true)
  kill -9 "$parent" 2> /dev/null || true
  wait "$parent" || true
  for child in $children; do
    for _ in $(seq 1000); do
      case "$(state "$child")" in Z|'') break ;; esac
      sleep 0.02
    done
  done
  done_runs=$(find "$work/w/runs" -maxdepth 1 -name '0*' | wc -l)
  if [ "$done_runs" -ge 1 ] && [ "$done_runs" -lt 6 ]; then resumable=1; break; fi
done
[ -n "$resumable" ] || { echo "sweep: no kill landed mid-sweep in 5 tries"; exit 1; }
"$cobuild" sweep "$world" "${args[@]}" --out "$work/w" > /dev/null 2> "$work/w.err"
grep -q 'sweep: [1-5] of 6 runs are finished' "$work/w.err"
cmp "$work/j1/runs.csv" "$work/w/runs.csv"
[ -z "$(find "$work/w/runs" -maxdepth 1 -name '.*')" ]

# GNU parallel: a process per run, then the aggregate
n=$("$cobuild" sweep "$world" "${args[@]}" --list | wc -l)
[ "$n" -eq 6 ]
seq 0 $((n - 1)) | parallel -j 2 "$cobuild" sweep "$world" "${args[@]}" --out "$work/par" --index {} -j 1 > /dev/null
"$cobuild" sweep "$world" "${args[@]}" --out "$work/par" > /dev/null 2>&1
cmp "$work/j1/runs.csv" "$work/par/runs.csv"

# a Slurm job array: each task's body with its SLURM_ARRAY_TASK_ID
for k in $(seq 0 $((n - 1))); do
  SLURM_ARRAY_TASK_ID=$k COBUILD=$cobuild bash "$scripts/slurm_sweep.sh" "$world" "$work/slurm" "${args[@]}" > /dev/null
done
"$cobuild" sweep "$world" "${args[@]}" --out "$work/slurm" > /dev/null 2>&1
cmp "$work/j1/runs.csv" "$work/slurm/runs.csv"
if bash "$scripts/slurm_sweep.sh" "$world" "$work/slurm" 2> "$work/slurm.err"; then exit 1; fi
grep -q 'not a Slurm array task' "$work/slurm.err"
echo "sweep: ok"
