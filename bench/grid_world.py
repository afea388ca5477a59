#!/usr/bin/env python3
"""Writes the 10^4-part floor of the run benchmarks (bench/run_bench.sh,
bench/run_all.sh): 100 x 100 tiles, entries along x = 0, 4-neighbour access.
Usage: python3 bench/grid_world.py OUT.yaml"""
import sys

n = 100
lines = ["format_version: 1", "name: grid-10k", "blueprint:", "  types:", "    tile: {box: [0.09, 0.09, 0.02], mass: 0.1}", "  parts:"]
for y in range(n):
    for x in range(n):
        acc = [f"t{x+dx}_{y+dy}" for dx, dy in ((-1, 0), (1, 0), (0, -1), (0, 1)) if 0 <= x + dx < n and 0 <= y + dy < n]
        lines.append(f"    - {{id: t{x}_{y}, type: tile, at: [{0.1*x:.2f}, {0.1*y:.2f}, 0.01], entry: {'true' if x == 0 else 'false'}, access_from: [{', '.join(acc)}]}}")
lines += ["robots: {assembly: 5, delivery: 4, comm_radius: 3.0}"]
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
