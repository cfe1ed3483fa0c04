#!/usr/bin/python3
"""hfr_avoidability tells a contact nothing could prevent from one a drive
would have avoided: in walked_into.yaml (a corridor too narrow to pass, the
person faster than the robot) it must find no escape in either envelope, in
walked_through.yaml (a stopped robot on open floor) an escape in both, from
at most 2 s before the contact; the same with --clearance 0.45 for the times
the person comes within 0.45 m. Usage: test_avoidability.py HFR_AVOIDABILITY [rosunit args]"""
import os
import re
import subprocess
import sys
import unittest

import rosunit

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else "hfr_avoidability"
LINE = re.compile(r"^(\w+):\d+ .* escape from: controller (none|[\d.]+ s) drive (none|[\d.]+ s)  knew [H-][A-][T-](  was .*)?$")


class Avoidability(unittest.TestCase):
    def leads(self, *extra):
        out = subprocess.run([TOOL, "--config", os.path.join(ROOT, "config"), "--seeds", "2",
                              "--scenario", os.path.join(ROOT, "test/python/walked_into.yaml"),
                              "--scenario", os.path.join(ROOT, "test/python/walked_through.yaml"), *extra],
                             check=True, capture_output=True, text=True).stdout
        leads = {}
        for line in out.splitlines():
            m = LINE.match(line)
            if m:
                leads.setdefault(m.group(1), []).append((m.group(2), m.group(3)))
        self.assertEqual(sorted(leads), ["walked_into", "walked_through"], out)
        self.assertTrue(all(e == ("none", "none") for e in leads["walked_into"]), out)
        for envelopes in leads["walked_through"]:
            for lead in envelopes:
                self.assertNotEqual(lead, "none", out)
                self.assertLessEqual(float(lead.split()[0]), 2.0, out)
        return out, len(leads["walked_into"]) + len(leads["walked_through"])

    def test_unavoidable_and_avoidable_contacts(self):
        out, events = self.leads()
        self.assertIn(f"{events} human contacts in 4 runs", out)

    def test_unavoidable_and_avoidable_times_near(self):
        out, events = self.leads("--clearance", "0.45")
        self.assertIn(f"{events} times someone came within the clearance in 4 runs", out)
        self.assertIn("clearance: 0.45 m from every person", out)

if __name__ == "__main__":
    rosunit.unitrun("human_friendly_robot", "avoidability", Avoidability, sysargs=sys.argv)
