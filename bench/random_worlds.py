#!/usr/bin/env python3
"""Writes random worlds nobody wrote by hand, for bench/random_matrix.sh: 2 to 7
structures (block towers, posts-and-beam frames, slabs with a block on top,
short walls of blocks bridged by a course above) at random places and angles
on a floor of 3-7 m by 2.5-5 m, the whole layout turned by 0, 15, 30, 45 degrees
or any angle; in 6 worlds of 10 an enclosure of walls with a door 0.8-1.6 m
wide on the depot's side; 1-4 assembly and 1-4 delivery robots of radius 0.12,
0.15 or 0.2 m and reach 0.6, 0.8 or 1.0 m. World k comes from seed k.
Usage: python3 bench/random_worlds.py FIRST LAST OUT_DIR   (writes OUT_DIR/random_K.yaml)"""
import math
import random
import sys


def world(seed):
    rng = random.Random(seed)
    turn = rng.choice([0, 0, 15, 30, 45, rng.uniform(0, 90)])
    c, s = math.cos(math.radians(turn)), math.sin(math.radians(turn))

    def turned(x, y):
        return c * x - s * y, s * x + c * y

    structures = rng.randint(2, 7)
    width, depth = rng.uniform(3, 7), rng.uniform(2.5, 5)
    parts, taken = [], []  # parts: (id, type, x, y, z, heading, needs); taken: (x, y, radius)

    def part(pid, kind, x, y, z, heading, needs=()):
        px, py = turned(x, y)
        parts.append((pid, kind, px, py, z, heading + turn, list(needs)))

    for k in range(structures):
        for _ in range(50):
            x, y = rng.uniform(0.5, width - 0.5), rng.uniform(0.5, depth - 0.5)
            kind = rng.choice(["tower", "frame", "slab", "wall"])
            r = {"tower": 0.15, "frame": 0.6, "slab": 0.4, "wall": 0.7}[kind]
            if all(math.hypot(ux - x, uy - y) >= r + ur + 0.45 for ux, uy, ur in taken):
                break
        else:
            continue
        taken.append((x, y, r))
        a = rng.uniform(0, 180)
        ca, sa = math.cos(math.radians(a)), math.sin(math.radians(a))
        if kind == "tower":
            for j in range(rng.randint(1, 5)):
                part(f"t{k}_{j}", "block", x, y, 0.05 + 0.1 * j, a, [f"t{k}_{j - 1}"] if j else [])
        elif kind == "frame":
            for side in (0, 2):
                part(f"f{k}_{side}", "post", x + (side - 1) * 0.4 * ca, y + (side - 1) * 0.4 * sa, 0.3, a)
            part(f"f{k}_b", "beam", x, y, 0.65, a, [f"f{k}_0", f"f{k}_2"])
        elif kind == "slab":
            part(f"s{k}", "slab", x, y, 0.04, a)
            if rng.random() < 0.5:
                part(f"s{k}_t", "block", x, y, 0.13, a, [f"s{k}"])
        else:
            n = rng.randint(2, 4)
            for j in range(n):
                o = (j - (n - 1) / 2) * 0.21
                part(f"w{k}_{j}", "block", x + o * ca, y + o * sa, 0.05, a)
            for j in range(n - 1):
                o = (j - (n - 2) / 2) * 0.21
                part(f"w{k}_u{j}", "block", x + o * ca, y + o * sa, 0.15, a, [f"w{k}_{j}", f"w{k}_{j + 1}"])
    walls = []
    if rng.random() < 0.6:
        t, h = 0.1, 0.5
        for cx, cy, lx, ly in [(width / 2, -0.8, width + 1.6, t), (width / 2, depth + 0.8, width + 1.6, t),
                               (width + 0.8, depth / 2, t, depth + 1.6)]:
            walls.append((lx, ly, h, *turned(cx, cy)))
        door = rng.uniform(0.8, 1.6)
        piece = (depth + 1.6 - door) / 2
        for cy in (-0.8 + piece / 2, depth + 0.8 - piece / 2):
            walls.append((t, piece, h, *turned(-0.8, cy)))
    dx, dy = turned(-1.6, depth / 2)
    out = ["format_version: 1", f"name: random_{seed}", f"depot: [{dx:.3f}, {dy:.3f}]",
           f"robots: {{assembly: {rng.randint(1, 4)}, delivery: {rng.randint(1, 4)}, "
           f"radius: {rng.choice([0.12, 0.15, 0.2]):.2f}, reach: {rng.choice([0.6, 0.8, 1.0]):.2f}}}",
           "walls:" + ("" if walls else " []")]
    for lx, ly, h, x, y in walls:
        out.append(f"  - {{box: [{lx:.3f}, {ly:.3f}, {h:.3f}], at: [{x:.4f}, {y:.4f}, {h / 2:.3f}], rot: [0, 0, {turn:.2f}]}}")
    out += ["blueprint:", "  types:",
            "    block: {box: [0.2, 0.2, 0.1], mass: 1.0}",
            "    post: {box: [0.15, 0.15, 0.6], mass: 1.0}",
            "    beam: {box: [0.95, 0.15, 0.1], mass: 1.5}",
            "    slab: {box: [0.7, 0.4, 0.08], mass: 1.0}",
            "  parts:"]
    for pid, kind, x, y, z, heading, needs in parts:
        need = f", needs: [{', '.join(needs)}]" if needs else ""
        out.append(f"    - {{id: {pid}, type: {kind}, at: [{x:.4f}, {y:.4f}, {z:.3f}], rot: [0, 0, {heading:.2f}]{need}}}")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    first, last, directory = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    for k in range(first, last + 1):
        with open(f"{directory}/random_{k}.yaml", "w") as f:
            f.write(world(k))
