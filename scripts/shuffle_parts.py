#!/usr/bin/env python3
"""Writes a world whose blueprint lists its parts in a shuffled order (the
same parts, ids, graphs and geometry): a part's index in the file decides
ties between parts of equal mass, so comparing runs on both files shows what
the file's order does.  usage: shuffle_parts.py WORLD.yaml OUT.yaml SEED"""
import random
import sys

src, dst, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
lines = open(src).read().split("\n")
start = next(i for i, line in enumerate(lines) if line.strip() == "parts:") + 1
end = start
while end < len(lines) and lines[end].lstrip().startswith("- {id:"):
    end += 1
if end == start:
    sys.exit(f"{src}: no flow-style part list after 'parts:'")
parts = lines[start:end]
random.Random(seed).shuffle(parts)
with open(dst, "w") as f:
    f.write("\n".join(lines[:start] + parts + lines[end:]))
