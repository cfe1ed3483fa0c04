#!/usr/bin/python3
"""scripts/compare_suites sums what hfr_run reports: two tiny generated
suites, two variants; each variant's totals must be the sums of its suites,
and each suite's figures those of hfr_run's own results JSON on that suite.
Usage: test_compare_suites.py BIN_DIR [rosunit args]"""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import rosunit

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else "."
LINE = re.compile(r"^(\S+)\s+(\d+) \(\s*(\d+)\),\s+(\d+), ([\d.]+) %, ([\d.]+) \| (.*)$")


class CompareSuites(unittest.TestCase):
    def test_totals_are_the_suites_sums(self):
        config = os.path.join(ROOT, "config")
        with tempfile.TemporaryDirectory() as tmp:
            out = subprocess.run(
                [os.path.join(ROOT, "scripts/compare_suites"), "--bin", BIN, "--seeds", "5,6", "--count", "6",
                 "--out", tmp, f"vpf=--config {config}", f"apf=--config {config} --controller apf"],
                check=True, capture_output=True, text=True).stdout
            rows = {m.group(1): m for m in map(LINE.match, out.splitlines()) if m}
            self.assertEqual(set(rows), {"vpf", "apf"}, out)
            for label, extra in (("vpf", []), ("apf", ["--controller", "apf"])):
                m = rows[label]
                each = re.findall(r"(\d+) \((\d+)\) ([\d.]+) %", m.group(7))
                self.assertEqual(len(each), 2, out)
                self.assertEqual(int(m.group(2)), sum(int(c) for c, _, _ in each), out)
                self.assertEqual(int(m.group(3)), sum(int(r) for _, r, _ in each), out)
                for seed, (contacts, touched, near) in zip((5, 6), each):
                    results = os.path.join(tmp, f"{label}{seed}.json")
                    subprocess.run([os.path.join(BIN, "hfr_run"), "--scenario", os.path.join(tmp, f"seed{seed}_n6"),
                                    "--config", config, "--quiet", "--summary-only", "--results", results] + extra,
                                   capture_output=True)
                    runs = json.load(open(results))
                    self.assertEqual(len(runs), 6)
                    self.assertEqual(int(contacts), sum(r["human_contacts"] for r in runs))
                    self.assertEqual(int(touched), sum(1 for r in runs if r["human_contacts"] > 0))
                    sim_s = sum(r["sim_time_s"] for r in runs)
                    self.assertAlmostEqual(float(near), 100.0 * sum(r["time_within_0_45m_of_human_s"] for r in runs)
                                           / sim_s, delta=0.006)


if __name__ == "__main__":
    rosunit.unitrun("human_friendly_robot", "compare_suites", CompareSuites, sysargs=sys.argv)
