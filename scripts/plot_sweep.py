#!/usr/bin/env python3
"""Plots of a `cobuild sweep --out DIR` result directory (`cobuild plot DIR`).

  availability.png  parts with positive mass over time, mean and 10-90 % band
                    over runs, one line per ordering (the paper's Fig. 5)
  throughput.png    assembly robots holding a placeable part, likewise
  parts_per_robot.png  parts each assembly robot placed, over runs
  makespan.png      makespan against the number of assembly robots, a line per
                    delivery count and ordering (complete runs, mean and sd)
  partition_sigma.png  when DIR holds partition.jsonl (lines of `cobuild
                    partition --json`): σ of partition masses against points
                    and robots, mean and worst over the sets
Each also as SVG with --svg. One panel per configuration (controller and
robot counts), at most 25.
Exit: 0 ok, 2 bad input or matplotlib missing.
"""
import argparse
import csv
import json
import math
import os
import sys


def fail(message):
    print(f"cobuild: error: {message}", file=sys.stderr)
    sys.exit(2)


try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    fail("'cobuild plot' needs matplotlib: apt-get install python3-matplotlib (Debian 12)")

COLOURS = {"mass": "tab:blue", "uniform": "tab:orange"}
MAX_PANELS = 25


def read_runs(directory):
    path = os.path.join(directory, "runs.csv")
    if not os.path.exists(path):
        fail(f"{directory}: no runs.csv (a directory written by 'cobuild sweep --out DIR')")
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f)]
    if not rows:
        fail(f"{path}: no runs")
    return rows


def read_timeline(directory, index, column):
    path = os.path.join(directory, "runs", f"{int(index):06d}", "timeline.csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [(float(r["t"]), float(r[column])) for r in rows]


def at(series, t):
    """A timeline's value at t: each row holds until the next one."""
    value = series[0][1]
    for ti, v in series:
        if ti > t:
            break
        value = v
    return value


def quantile(sorted_values, q):
    if len(sorted_values) == 1:
        return sorted_values[0]
    pos = q * (len(sorted_values) - 1)
    lo = math.floor(pos)
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (pos - lo)


def configurations(rows):
    keys = sorted({(r["controller"], int(r["assembly"]), int(r["delivery"])) for r in rows})
    return keys[:MAX_PANELS], len(keys)


def panels(n):
    cols = min(n, 5) if n > 1 else 1
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].set_visible(False)
    return fig, [axes[k // cols][k % cols] for k in range(n)]


def save(fig, out, name, svg):
    fig.tight_layout()
    for ext in ["png"] + (["svg"] if svg else []):
        path = os.path.join(out, f"{name}.{ext}")
        tmp = path + ".tmp." + ext
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, path)
    plt.close(fig)


def over_time(directory, rows, out, column, label, name, svg):
    keys, total = configurations(rows)
    fig, axes = panels(len(keys))
    for ax, (controller, a, d) in zip(axes, keys):
        for ordering in ("mass", "uniform"):
            runs = [r for r in rows if (r["controller"], int(r["assembly"]), int(r["delivery"])) == (controller, a, d)
                    and r["ordering"] == ordering and r["status"] != "crashed"]
            series = [s for s in (read_timeline(directory, r["index"], column) for r in runs) if s]
            if not series:
                continue
            end = max(s[-1][0] for s in series)
            grid = [end * k / 199 for k in range(200)]
            values = [sorted(at(s, t) for s in series) for t in grid]
            mean = [sum(v) / len(v) for v in values]
            ax.plot(grid, mean, color=COLOURS[ordering], label=f"{ordering} ({len(series)} runs)")
            ax.fill_between(grid, [quantile(v, 0.1) for v in values], [quantile(v, 0.9) for v in values],
                            color=COLOURS[ordering], alpha=0.25, linewidth=0)
        ax.set_title(f"{controller}, {a} + {d} robots", fontsize=9)
        ax.set_xlabel("simulated time, s")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    if total > len(keys):
        fig.suptitle(f"the first {len(keys)} of {total} configurations", fontsize=9)
    save(fig, out, name, svg)


def parts_per_robot(rows, out, svg):
    keys, total = configurations(rows)
    fig, axes = panels(len(keys))
    for ax, (controller, a, d) in zip(axes, keys):
        per = [[] for _ in range(a)]
        for r in rows:
            if (r["controller"], int(r["assembly"]), int(r["delivery"])) != (controller, a, d) or not r["placed_per_robot"]:
                continue
            for i, n in enumerate(r["placed_per_robot"].split("/")):
                per[i].append(int(n))
        if any(per):
            ax.boxplot(per, labels=[f"a{i}" for i in range(a)])
        ax.set_title(f"{controller}, {a} + {d} robots", fontsize=9)
        ax.set_ylabel("parts placed")
    save(fig, out, "parts_per_robot", svg)


def makespan(rows, out, svg):
    fig, ax = plt.subplots(figsize=(6, 4))
    lines = sorted({(r["controller"], r["ordering"], int(r["delivery"])) for r in rows})
    for controller, ordering, d in lines:
        xs, ys, es = [], [], []
        for a in sorted({int(r["assembly"]) for r in rows}):
            m = [float(r["makespan_s"]) for r in rows if (r["controller"], r["ordering"], int(r["delivery"]),
                                                          int(r["assembly"])) == (controller, ordering, d, a)
                 and r["status"] == "ok"]
            if not m:
                continue
            mean = sum(m) / len(m)
            sd = math.sqrt(sum((x - mean) ** 2 for x in m) / (len(m) - 1)) if len(m) > 1 else 0.0
            xs.append(a)
            ys.append(mean)
            es.append(sd)
        if xs:
            ax.errorbar(xs, ys, yerr=es, marker="o", capsize=3, label=f"{controller} {ordering}, {d} delivery")
    ax.set_xlabel("assembly robots")
    ax.set_ylabel("makespan of complete runs, s")
    ax.legend(fontsize=7)
    save(fig, out, "makespan", svg)


def partition_sigma(path, out, svg):
    rs = [json.loads(line) for line in open(path) if line.strip()]
    if not rs:
        return
    configs = sorted({(r["points"], r["robots"]) for r in rs})
    kinds = sorted({(r["variant"], r["source"]) for r in rs})
    fig, ax = plt.subplots(figsize=(7, 3.6))
    width = 0.8 / len(kinds)
    for k, (variant, dist) in enumerate(kinds):
        xs, mean, worst = [], [], []
        for i, c in enumerate(configs):
            r = [x for x in rs if (x["points"], x["robots"]) == c and (x["variant"], x["source"]) == (variant, dist)]
            if r:
                xs.append(i + (k - (len(kinds) - 1) / 2) * width)
                mean.append(r[0]["sigma_ratio_mean"])
                worst.append(r[0]["sigma_ratio_worst"])
        ax.bar(xs, worst, width, alpha=0.35, color=f"C{k}")
        ax.bar(xs, mean, width, color=f"C{k}", label=f"{variant}, {dist}")
    ax.axhline(2.0, color="k", linestyle="--", linewidth=1, label="paper's bound")
    ax.set_xticks(range(len(configs)), [f"{p} points / {r} robots" for p, r in configs])
    ax.set_ylabel("σ of partition masses / mean point mass")
    ax.set_title("mean (solid) and worst (light) over the sets", fontsize=9)
    ax.legend(fontsize=7)
    save(fig, out, "partition_sigma", svg)


def main():
    parser = argparse.ArgumentParser(description="plots of a cobuild sweep directory")
    parser.add_argument("dir")
    parser.add_argument("--output", help="where the plots go (default: DIR/plots)")
    parser.add_argument("--svg", action="store_true", help="SVG files too")
    args = parser.parse_args()
    out = args.output or os.path.join(args.dir, "plots")
    partitions = os.path.join(args.dir, "partition.jsonl")
    if os.path.exists(partitions) and not os.path.exists(os.path.join(args.dir, "runs.csv")):
        os.makedirs(out, exist_ok=True)
        partition_sigma(partitions, out, args.svg)
        print(f"plots: partition_sigma in {out}")
        return
    rows = read_runs(args.dir)
    os.makedirs(out, exist_ok=True)
    if os.path.exists(partitions):
        partition_sigma(partitions, out, args.svg)
    over_time(args.dir, rows, out, "availability", "parts with positive mass", "availability", args.svg)
    over_time(args.dir, rows, out, "throughput", "robots with a placeable part", "throughput", args.svg)
    parts_per_robot(rows, out, args.svg)
    makespan(rows, out, args.svg)
    print(f"plots: availability, throughput, parts_per_robot, makespan in {out}")


if __name__ == "__main__":
    main()
