#!/usr/bin/python3
"""hfr_generate draws every kind it names, both ways of the corridor kind,
and keeps its own promises about where people start.
Usage: test_generate.py HFR_GENERATE [rosunit args]"""
import collections
import math
import os
import subprocess
import sys
import tempfile
import unittest

import rosunit
import yaml

GENERATE = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else "hfr_generate"
KINDS = {"crossing", "head_on", "overtaking", "corridor", "standing", "heat_decoy", "crowd"}


class Generate(unittest.TestCase):
    def test_kinds_and_corridor_directions(self):
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run([GENERATE, "--seed", "2024", "--count", "140", "--out", tmp], check=True,
                           capture_output=True)
            kinds = collections.Counter()
            corridor_ways = collections.Counter()
            for name in sorted(os.listdir(tmp)):
                with open(os.path.join(tmp, name)) as f:
                    s = yaml.safe_load(f)
                kind = name[len("gen_0000_"):-len(".yaml")]
                kinds[kind] += 1
                start, goal = s["robot"]["start"], s["goal"]
                for h in s["humans"]:
                    self.assertGreaterEqual(math.dist(h["start"], start[:2]), 1.5, name)
                    self.assertGreaterEqual(math.dist(h["start"], goal), 0.5, name)
                if kind == "corridor":
                    walker = s["humans"][0]
                    corridor_ways["same way" if walker["waypoints"][0][0] > walker["start"][0] else "head-on"] += 1
            self.assertEqual(set(kinds), KINDS)
            self.assertEqual(sum(kinds.values()), 140)
            # 30 % of corridor draws walk the robot's way, the rest toward it.
            self.assertGreater(corridor_ways["same way"], 0, corridor_ways)
            self.assertGreater(corridor_ways["head-on"], corridor_ways["same way"], corridor_ways)


if __name__ == "__main__":
    rosunit.unitrun("human_friendly_robot", "generate", Generate)
