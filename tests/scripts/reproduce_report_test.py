#!/usr/bin/env python3
"""scripts/reproduce_report.py: the work split's statistics from hand-worked
examples, and the V-A paragraph written from a small result directory.

usage: reproduce_report_test.py SCRIPTS_DIR WORK_DIR
"""
import math
import os
import shutil
import subprocess
import sys
import unittest

SCRIPTS, WORK = sys.argv[1], sys.argv[2]
sys.path.insert(0, SCRIPTS)
import reproduce_report as report  # noqa: E402


def run(counts):
    return {"placed_per_robot": counts, "status": "ok"}


class WorkSplit(unittest.TestCase):
    def test_spread_is_max_minus_min_over_mean(self):
        # the paper's 220/232/234: 14 / (686 / 3)
        self.assertAlmostEqual(report.spread(run("220/232/234")), 14 / (686 / 3))

    def test_random_deal_sums_pearson_terms_over_runs(self):
        # 2/4: expected 3 each, (1 + 1) / 3; 3/3: 0; one robot: no degree of freedom
        stat, df, p, side = report.random_deal([run("2/4"), run("3/3"), run("7")])
        self.assertAlmostEqual(stat, 2 / 3)
        self.assertEqual(df, 2)
        # χ² with 2 degrees of freedom: upper tail exp(-x / 2) = 0.72, lower 0.28
        self.assertAlmostEqual(p, 2 * (1 - math.exp(-stat / 2)))
        self.assertEqual(side, "even")
        _, _, p, side = report.random_deal([run("1/9"), run("8/2")])  # χ² 6.4 + 3.6 on 2
        self.assertAlmostEqual(p, 2 * math.exp(-10 / 2))
        self.assertEqual(side, "uneven")

    def test_dealt_spreads_of_six_parts_and_two_robots(self):
        # X ~ Bin(6, 1/2) parts for one robot, spread |2X - 6| / 3:
        # 0 w.p. 20/64, 2/3 w.p. 30/64, 4/3 w.p. 12/64, 2 w.p. 2/64; mean 40/64
        s = report.dealt_spreads(6, 2, draws=200000, seed=3)
        self.assertAlmostEqual(float((s == 0).mean()), 20 / 64, delta=0.01)
        self.assertAlmostEqual(float(s.mean()), 40 / 64, delta=0.01)
        self.assertEqual(list(s[:100]), list(report.dealt_spreads(6, 2, draws=200000, seed=3)[:100]))


class Paragraph(unittest.TestCase):
    def test_va_says_whether_counts_fit_the_random_deal(self):
        out = os.path.join(WORK, "out")
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(os.path.join(out, "airplane"))
        header = "index,controller,ordering,assembly,delivery,replicate,seed,status,placed,parts,makespan_s,placed_per_robot\n"
        # χ² 3.94 on 6 (a deal by chance), 112.5 on 6 (too uneven), 0 (too even)
        expected = {"fair": "agree with the random deal",
                    "lopsided": "differ from the random deal (more uneven than chance)",
                    "even": "differ from the random deal (more even than chance)"}
        for name, rows in (("fair", ["108/95/97", "92/104/104", "100/110/90"]),
                           ("lopsided", ["150/75/75", "75/150/75", "75/75/150"]),
                           ("even", ["100/100/100", "100/100/100", "100/100/100"])):
            with open(os.path.join(out, "airplane", "runs.csv"), "w") as f:
                f.write(header)
                for i, counts in enumerate(rows):
                    f.write(f"{i},paper,mass,3,2,{i},{i + 1},ok,300,300,100.0,{counts}\n")
            md = os.path.join(WORK, f"{name}.md")
            subprocess.run([sys.executable, os.path.join(SCRIPTS, "reproduce_report.py"), out, md, "--runs", "1",
                            "--matrix-runs", "0", "--airplane-seeds", "3", "--board-runs", "1", "--sets", "1",
                            "--jobs", "1"], check=True)
            text = open(md).read()
            self.assertIn("for 300 parts and 3 robots such a deal", text)
            self.assertIn(f"cobuild's counts {expected[name]} at the 5 % level", text)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
