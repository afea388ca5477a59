#!/usr/bin/env python3
"""Writes docs/REPRODUCTION.md from the result directories of scripts/reproduce.sh.

usage: reproduce_report.py OUT REPORT.md --runs N --matrix-runs N --airplane-seeds N
                           --board-runs N --sets N --jobs N
Every figure is read from OUT; the plots are copied next to the report
(docs/reproduction/). Significance: two-sided Mann-Whitney U (scipy).
"""
import argparse
import csv
import json
import math
import os
import shutil
import statistics
import sys

import numpy
from scipy.stats import chi2, mannwhitneyu


def rows(directory):
    path = os.path.join(directory, "runs.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def timeline(directory, index):
    path = os.path.join(directory, "runs", f"{int(index):06d}", "timeline.csv")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def mean_sd(values):
    if not values:
        return "n/a"
    if len(values) == 1:
        return f"{values[0]:.2f}"
    return f"{statistics.mean(values):.2f} ± {statistics.stdev(values):.2f}"


def p_value(a, b):
    if len(a) < 2 or len(b) < 2:
        return "n/a"
    return f"{mannwhitneyu(a, b, alternative='two-sided').pvalue:.3g}"


def fig5(out, layout):
    r = rows(os.path.join(out, f"fig5_{layout}"))
    by = {o: [x for x in r if x["ordering"] == o] for o in ("mass", "uniform")}
    ok = {o: sum(1 for x in by[o] if x["status"] == "ok") for o in by}
    avail = {o: [float(x["mean_availability"]) for x in by[o] if x["status"] != "crashed"] for o in by}
    thr = {o: [float(x["mean_throughput"]) for x in by[o] if x["status"] != "crashed"] for o in by}
    span = {o: [float(x["makespan_s"]) for x in by[o] if x["status"] == "ok"] for o in by}
    ratio = lambda d: (f"{statistics.mean(d['mass']) / statistics.mean(d['uniform']):.3f}"
                       if d["mass"] and d["uniform"] and statistics.mean(d["uniform"]) > 0 else "n/a")
    return {"runs": {o: len(by[o]) for o in by}, "ok": ok, "avail": avail, "thr": thr, "span": span,
            "avail_ratio": ratio(avail), "thr_ratio": ratio(thr), "span_ratio": ratio(span),
            "avail_p": p_value(avail["mass"], avail["uniform"]), "thr_p": p_value(thr["mass"], thr["uniform"]),
            "span_p": p_value(span["mass"], span["uniform"])}


def availability_early(out, layout, fraction=0.5):
    """Mean availability over the first `fraction` of each run (where the
    orderings differ most), mass and uniform."""
    d = os.path.join(out, f"fig5_{layout}")
    res = {}
    for o in ("mass", "uniform"):
        values = []
        for x in rows(d):
            if x["ordering"] != o or x["status"] == "crashed":
                continue
            tl = timeline(d, x["index"])
            end = float(tl[-1]["t"]) * fraction
            area = 0.0
            for a, b in zip(tl, tl[1:]):
                t0, t1 = float(a["t"]), min(float(b["t"]), end)
                if t1 > t0:
                    area += (t1 - t0) * float(a["availability"])
            values.append(area / end if end > 0 else 0.0)
        res[o] = values
    return res


def order_stats(out, layout):
    """How the box goes up: the mean layer and depth (blocks from the front)
    of the first quarter of the placements, and the placement number of the
    first top-layer block (ids b<x>_<y>_<layer>, as generated)."""
    d = os.path.join(out, f"fig5_{layout}")
    res = {}
    for o in ("mass", "uniform"):
        layer, depth, top = [], [], []
        for x in rows(d):
            path = os.path.join(d, "runs", f"{int(x['index']):06d}", "report.json")
            if x["ordering"] != o or not os.path.exists(path):
                continue
            ids = [p["part"].split("_") for p in json.load(open(path))["placements"]]
            if not ids:
                continue
            q = ids[: max(1, len(ids) // 4)]
            layer.append(statistics.mean(int(i[2]) for i in q))
            depth.append(statistics.mean(int(i[0][1:]) for i in q))
            highest = max(int(i[2]) for i in ids)
            top.append(next(k for k, i in enumerate(ids) if int(i[2]) == highest) + 1)
        res[o] = (layer, depth, top)
    return res


def rebalance_messages(out):
    """V-B: per placement, the partition messages each assembly robot sent
    until the next placement; the largest per robot, over runs."""
    d = os.path.join(out, "board_box")
    worst, per_robot = [], []
    for x in rows(d):
        tl = timeline(d, x["index"])
        cols = [c for c in tl[0] if c.startswith("pmsg_a")]
        for a, b in zip(tl[1:], tl[2:]):  # from the first placement on
            sent = [int(b[c]) - int(a[c]) for c in cols]
            worst.append(max(sent))
            per_robot.extend(sent)
    return worst, per_robot


def stuck_reasons(directory, index):
    """The assembly robots' "stuck:" lines of a run's summary, as a clause."""
    path = os.path.join(directory, "runs", f"{int(index):06d}", "summary.txt")
    if not os.path.exists(path):
        return ""
    stripped = (line.strip() for line in open(path))
    lines = [line[len("stuck: "):] for line in stripped if line.startswith("stuck: a")]
    return "; the assembly robots: " + "; ".join(lines) if lines else ""


def counts(x):
    return [int(n) for n in x["placed_per_robot"].split("/")]


def spread(x):
    c = counts(x)
    return (max(c) - min(c)) / statistics.mean(c)


def random_deal(runs):
    """Pearson's chi-squared of the parts per robot against parts dealt to the
    robots uniformly at random (Alg. 3): (chi2, degrees of freedom, p, side).
    Two-sided: p is small for splits more uneven (side "uneven", the upper
    tail) or more even ("even", the lower tail) than chance."""
    stat, df = 0.0, 0
    for x in runs:
        c = counts(x)
        if len(c) < 2:
            continue
        e = sum(c) / len(c)
        stat += sum((n - e) ** 2 / e for n in c)
        df += len(c) - 1
    if not df:
        return stat, df, float("nan"), ""
    upper, lower = chi2.sf(stat, df), chi2.cdf(stat, df)
    return stat, df, min(1.0, 2 * min(upper, lower)), "uneven" if upper < lower else "even"


def dealt_spreads(parts, robots, draws=100000, seed=1):
    """Spreads (max - min) / mean of parts dealt to robots uniformly at random."""
    c = numpy.random.default_rng(seed).multinomial(parts, [1 / robots] * robots, size=draws)
    return (c.max(axis=1) - c.min(axis=1)) / c.mean(axis=1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("report")
    for name in ("runs", "matrix-runs", "airplane-seeds", "board-runs", "sets", "jobs"):
        ap.add_argument("--" + name, type=int, required=True)
    a = ap.parse_args()
    out = a.out
    pictures = os.path.join(os.path.dirname(a.report), "reproduction")
    os.makedirs(pictures, exist_ok=True)
    for layout in ("fill", "shuffled", "shipped"):
        for name in ("availability", "throughput"):
            src = os.path.join(out, f"fig5_{layout}", "plots", f"{name}.png")
            if os.path.exists(src):
                shutil.copy(src, os.path.join(pictures, f"fig5_{layout}_{name}.png"))
    for name in ("parts_per_robot",):
        src = os.path.join(out, "airplane", "plots", f"{name}.png")
        if os.path.exists(src):
            shutil.copy(src, os.path.join(pictures, f"airplane_{name}.png"))
    times = {}
    if os.path.exists(os.path.join(out, "times.txt")):
        for line in open(os.path.join(out, "times.txt")):
            k, v = line.split()
            times[k] = int(v)

    L = []
    w = L.append
    w("# Reproducing the paper's results")
    w("")
    w("Generated by `bash scripts/reproduce.sh` (this file is overwritten; edit the script). "
      f"Settings of this version: {a.runs} runs an ordering for Fig. 5, {a.matrix_runs} runs a robot "
      f"combination in the full matrix, {a.airplane_seeds} airplane seeds, {a.board_runs} board-box runs, "
      f"{a.sets} point sets a partition row, `-j {a.jobs}`; physics on everywhere (every placement checked "
      "with Bullet, every drive swept). Spread is mean ± sample standard deviation over runs; p is a two-sided "
      "Mann-Whitney U test (scipy). Seeds derive from (base seed 1, replicate), so the mass and uniform runs "
      "of one replicate share their seed.")
    w("")

    # III-C
    w("## III-C: hull vertex swap partitions")
    w("")
    w("Paper: on several hundred random point sets (uniform and Gaussian), the partition masses converged with "
      "a standard deviation below twice the average point mass; no outliers.")
    w("")
    w("| variant | points | points / robots | sets | converged, hulls disjoint | σ / mean point mass: mean, worst | wall median (ms) |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    path = os.path.join(out, "partition.jsonl")
    worst_sigma = []
    if os.path.exists(path):
        for line in open(path):
            r = json.loads(line)
            worst_sigma.append(r["sigma_ratio_worst"])
            ok = "yes" if r["converged"] and r["disjoint_hulls"] else "NO"
            w(f"| {r['variant']} | {r['source']} | {r['points']} / {r['robots']} | {r['sets']} | {ok} | "
              f"{r['sigma_ratio_mean']:.3f}, {r['sigma_ratio_worst']:.3f} | {r['wall_ms_median']:.2f} |")
    w("")
    if os.path.exists(os.path.join(out, "plots", "partition_sigma.png")):
        shutil.copy(os.path.join(out, "plots", "partition_sigma.png"), os.path.join(pictures, "partition_sigma.png"))
        w("![σ against points and robots](reproduction/partition_sigma.png)")
        w("")
    w(f"Command: `cobuild partition --random N --robots R --dist uniform|gauss --sets {a.sets} --variant plain|swap --json`. "
      + (f"The worst σ of every row is below the paper's bound of 2 (largest {max(worst_sigma):.3f}). " if worst_sigma and max(worst_sigma) < 2
         else f"Rows with a worst σ of 2 or more: {sum(1 for x in worst_sigma if x >= 2)}. ") +
      "The paper's times (15.5 min for 500 points / 12 robots, "
      "threads on a 1.2 GHz core) are not comparable to one process simulating every robot.")
    w("")

    # Fig. 5
    w("## V, Fig. 5: availability with mass ordering against uniform mass")
    w("")
    w("Paper (SPEC §9): over 50 runs of the solid cube at the end of a hallway with 5 assembly and 4 delivery "
      "robots, more parts with positive mass over time with the mass function than with uniform mass (Fig. 5; "
      "Fig. 4's caption: without the ordering the front is built first, the back gets harder to reach and fewer "
      "opportunities for parallelism are left). The paper gives curves, no figure.")
    w("")
    w("| layout | ordering | runs | complete, no violation | mean availability | mean throughput | makespan, s |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    f5 = {}
    layouts = (("fill", "Fig. 4: the box fills the hallway's end"),
               ("shuffled", "Fig. 4, its parts listed in a shuffled order"),
               ("shipped", "shipped: 0.7 m lanes round the box"))
    for layout, name in layouts:
        f = f5[layout] = fig5(out, layout)
        for o in ("mass", "uniform"):
            w(f"| {name} | {o} | {f['runs'][o]} | {f['ok'][o]} | {mean_sd(f['avail'][o])} | {mean_sd(f['thr'][o])} | "
              f"{mean_sd(f['span'][o])} |")
    w("")
    w("| layout | availability mass / uniform (p) | throughput mass / uniform (p) | makespan mass / uniform (p) |")
    w("| --- | --- | --- | --- |")
    for layout, _ in layouts:
        f = f5[layout]
        w(f"| {layout} | {f['avail_ratio']} ({f['avail_p']}) | {f['thr_ratio']} ({f['thr_p']}) | "
          f"{f['span_ratio']} ({f['span_p']}) |")
    w("")
    # the file's part order: the same box with its parts listed in another order
    def ratio(key, o):
        a, b = f5["fill"][key][o], f5["shuffled"][key][o]
        return f"{sum(b) / len(b) / (sum(a) / len(a)):.3f} (p {p_value(a, b)})" if a and b else "n/a"
    w("The part order of the file, shuffled against as generated (mean availability, makespan): "
      + "; ".join(f"{o} {ratio('avail', o)}, {ratio('span', o)}" for o in ("mass", "uniform")) + ".")
    w("")
    early = {layout: availability_early(out, layout) for layout, _ in layouts}
    w("Over the first half of each run (where the curves differ most): mean availability "
      + "; ".join(f"{layout} mass {mean_sd(early[layout]['mass'])}, uniform {mean_sd(early[layout]['uniform'])} "
                  f"(p {p_value(early[layout]['mass'], early[layout]['uniform'])})" for layout in early) + ".")
    w("")
    w("How the box goes up (first quarter of the placements: mean layer, 0 = floor, and mean depth, blocks from "
      "the hallway's side, 0..4; the placement that first reaches the top layer):")
    w("")
    w("| layout | ordering | layer | depth | first top-layer block |")
    w("| --- | --- | --- | --- | --- |")
    for layout, name in layouts:
        st = order_stats(out, layout)
        for o in ("mass", "uniform"):
            layer, depth, top = st[o]
            w(f"| {name} | {o} | {mean_sd(layer)} | {mean_sd(depth)} | {mean_sd(top)} |")
    w("")
    w("Commands: `cobuild generate solid-box --size 5 --layers 4 --hallway-width 1.0 --output solid_box_fill.yaml`; "
      "`python3 scripts/shuffle_parts.py solid_box_fill.yaml solid_box_fill_shuffled.yaml 1`; "
      f"`cobuild sweep WORLD --assembly 5 --delivery 4 --runs {a.runs} --seed 1 --orderings mass,uniform --out DIR -j {a.jobs}` "
      "(WORLD: that file, or `worlds/solid_box.yaml`); `cobuild plot DIR`.")
    w("")
    for layout in ("fill", "shuffled", "shipped"):
        w(f"![availability, {layout}](reproduction/fig5_{layout}_availability.png)")
        w("")
    w("<!-- analysis -->")
    w("")

    # V-A
    w("## V-A: the airplane's work split")
    w("")
    w("Paper: 3 assembly robots placed 220, 232 and 234 parts of 686 (spread (max − min) / mean 6.1 %).")
    w("")
    ap_rows = rows(os.path.join(out, "airplane"))
    w("| seed | complete, no violation | parts per robot | spread | makespan, s |")
    w("| --- | --- | --- | --- | --- |")
    spreads = []
    for x in ap_rows:
        s = spread(x) if x["placed_per_robot"] else float("nan")
        if x["status"] == "ok":
            spreads.append(s)
        w(f"| {x['seed']} | {'yes' if x['status'] == 'ok' else x['status']} | {x['placed_per_robot']} | {100 * s:.1f} % | "
          f"{float(x['makespan_s']) if x['makespan_s'] else float('nan'):.0f} |")
    w("")
    if spreads:
        within = sum(1 for s in spreads if s <= 0.06)
        w(f"Spread over {len(spreads)} complete runs: mean {100 * statistics.mean(spreads):.1f} %, "
          f"median {100 * statistics.median(spreads):.1f} %, worst {100 * max(spreads):.1f} %; "
          f"{within} of {len(spreads)} within the paper's 6 %.")
        w("")
        ok = [x for x in ap_rows if x["status"] == "ok"]
        parts, robots = sum(counts(ok[0])), len(counts(ok[0]))
        paper = (234 - 220) / (686 / 3)
        model = dealt_spreads(parts, robots)
        deal = random_deal(ok)
        matrix = [x for x in rows(os.path.join(out, "matrix_airplane")) if x["status"] == "ok" and int(x["assembly"]) > 1]
        w("Why: an assembly robot places the parts delivered to it, and each delivery robot chooses the assembly "
          "robot it serves uniformly at random (Alg. 3), whatever the partition balances (the demanding mass of the "
          "robots' sites, not their part counts). The counts are then those of parts dealt to the robots at random: "
          f"for {parts} parts and {robots} robots such a deal ({len(model)} draws) has a spread of "
          f"mean {100 * model.mean():.1f} %, median {100 * numpy.median(model):.1f} %, and one within the paper's "
          f"{100 * paper:.1f} % in {100 * (model <= paper).mean():.0f} % of runs. The paper reports one run.")
        tests = [deal + ("these seeds",)]
        if matrix:
            tests.append(random_deal(matrix) + (f"the full matrix's {len(matrix)} complete airplane runs with 2-5 "
                                                "assembly robots",))
        differ = sorted({t[3] for t in tests if t[2] < 0.05})
        verdict = ("agree with the random deal" if not differ else
                   "differ from the random deal (" + " and ".join(f"more {side} than chance" for side in differ) + ")")
        w(f"cobuild's counts {verdict} at the 5 % level: Pearson's χ² against it "
          + " and ".join(f"{t[0]:.1f} on {t[1]} degrees of freedom (two-sided p = {t[2]:.2g}) over {t[4]}"
                         for t in tests) + ".")
    w("")
    w(f"Command: `cobuild sweep worlds/airplane.yaml --assembly 3 --delivery 2 --seeds 1-{a.airplane_seeds} --out DIR -j {a.jobs}`.")
    w("")
    w("![parts per robot, airplane](reproduction/airplane_parts_per_robot.png)")
    w("")

    # V-B
    w("## V-B: rebalancing the board box")
    w("")
    w("Paper: on the physical box of boards, 2 assembly robots rebalanced their partitions within at most two "
      "messages sent per robot after each part placement.")
    w("")
    worst, per_robot = rebalance_messages(out)
    bb = rows(os.path.join(out, "board_box"))
    if worst:
        hist = {}
        for m in worst:
            hist[m] = hist.get(m, 0) + 1
        w(f"{len(bb)} runs (2 + 2 robots), {len(worst)} placements followed by another: hull vertex swap messages "
          f"sent by the busiest robot until the next placement: mean {statistics.mean(worst):.2f}, "
          f"median {statistics.median(worst):.0f}, max {max(worst)}; "
          f"{sum(1 for m in worst if m <= 2)} of {len(worst)} ({100 * sum(1 for m in worst if m <= 2) / len(worst):.1f} %) "
          f"within two. Per robot and placement: mean {statistics.mean(per_robot):.2f}. Distribution (messages: placements): "
          + ", ".join(f"{k}: {hist[k]}" for k in sorted(hist)) + ". "
          "These are the messages of cobuild's partition protocol between two placements (steals and swaps "
          "with their answers, SPEC §5), counted by the robot that sent them; the paper does not say how it "
          "counted its two.")
    w("")
    w(f"Command: `cobuild sweep worlds/board_box.yaml --assembly 2 --delivery 2 --runs {a.board_runs} --seed 1 --out DIR`; "
      "the timeline's `pmsg_a*` columns are each robot's partition messages so far.")
    w("")

    # matrix
    w("## V: the full matrix")
    w("")
    w("Paper: at least 50 runs of every combination of 1-5 assembly and 1-5 delivery robots on the empty box, "
      "the solid box (both at the end of a hallway) and the airplane; all completed without violating constraints.")
    w("")
    w("| world | runs | complete, no violation | failed | wall (-j %d) |" % a.jobs)
    w("| --- | --- | --- | --- | --- |")
    failures = []
    total_wall = 0
    for name, label in (("solid_box", "solid box, Fig. 4 layout"), ("empty_box", "empty box, Fig. 4 layout"),
                        ("airplane", "airplane")):
        r = rows(os.path.join(out, f"matrix_{name}"))
        okn = sum(1 for x in r if x["status"] == "ok")
        t = times.get(f"matrix_{name}")
        total_wall += t or 0
        w(f"| {label} | {len(r)} | {okn} | {len(r) - okn} | {t if t is not None else 'n/a'} s |")
        for x in r:
            if x["status"] != "ok":
                failures.append((name, x))
    w("")
    w(f"Whole matrix: {total_wall} s ({total_wall / 3600:.2f} h) with `-j {a.jobs}` on this machine, "
      f"{a.matrix_runs} runs a combination.")
    if total_wall > 0:
        measured = a.matrix_runs >= 50
        at_scale = total_wall if measured else total_wall * 50 / a.matrix_runs
        verdict = f"{'within' if at_scale <= 7200 else 'over'} the 2 hours the experiments issue asks for."
        if measured:
            w(f"Measured at the paper's scale: {verdict}")
        else:
            w(f"The paper's 50 runs a combination would take about {at_scale / 3600:.2f} h at that rate "
              f"(an extrapolation, not run): {verdict}")
    w("")
    if failures:
        w("Runs that did not complete, each with the command that reproduces it:")
        w("")
        for name, x in failures[:40]:
            world = "worlds/airplane.yaml" if name == "airplane" else f"{name}_fill.yaml"
            w(f"- {name} {x['assembly']} + {x['delivery']}, seed {x['seed']} ({x['ordering']}): {x['status']}, "
              f"{x['placed']}/{x['parts']} placed, {x['violations']} violations: "
              f"`cobuild run {world} --assembly {x['assembly']} --delivery {x['delivery']} --seed {x['seed']}`"
              + stuck_reasons(os.path.join(out, f"matrix_{name}"), x["index"]))
        if len(failures) > 40:
            w(f"- ... and {len(failures) - 40} more (`runs.csv` of each matrix directory)")
        w("")
    w(f"Command: `cobuild sweep WORLD --assembly 1-5 --delivery 1-5 --runs {a.matrix_runs} --seed 1 --out DIR -j {a.jobs}`; "
      "the boxes: `cobuild generate solid-box --size 5 --layers 4 --hallway-width 1.0 --output solid_box_fill.yaml`, "
      "`cobuild generate empty-box --size 6 --layers 4 --hallway-width 1.2 --output empty_box_fill.yaml`.")
    w("")
    text = "\n".join(L) + "\n"
    analysis = os.path.join(os.path.dirname(os.path.abspath(__file__)), "reproduction_analysis.md")
    if os.path.exists(analysis):
        text = text.replace("<!-- analysis -->", open(analysis).read().strip())
    else:
        text = text.replace("<!-- analysis -->\n\n", "")
    tmp = a.report + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, a.report)


if __name__ == "__main__":
    main()
