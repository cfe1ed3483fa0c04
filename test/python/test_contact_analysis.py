#!/usr/bin/python3
"""scripts/contact_analysis finds the human contacts the simulator counted:
runs where a person cannot be avoided (walked_into.yaml) and runs without
contact (crossing), in process with `hfr_run --trace`; the analysis must
report the same number of events and runs as the results JSON, and about
the same time within 0.45 m of people (one person each, so the person-seconds
are the results' seconds, up to the first frames the analysis skips).
Usage: test_contact_analysis.py HFR_RUN [rosunit args]"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosunit

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HFR_RUN = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else "hfr_run"


class ContactAnalysis(unittest.TestCase):
    def test_counts_what_the_simulator_counted(self):
        with tempfile.TemporaryDirectory() as tmp:
            for f in ("test/python/walked_into.yaml", "scenarios/crossing.yaml"):
                shutil.copy(os.path.join(ROOT, f), tmp)
            trace, results = os.path.join(tmp, "trace.csv"), os.path.join(tmp, "results.json")
            # Exits 1: walked_into fails its expect block, as it should.
            run = subprocess.run([HFR_RUN, "--scenario", tmp, "--seeds", "3", "--config", os.path.join(ROOT, "config"),
                                  "--trace", trace, "--results", results, "--quiet"], capture_output=True, text=True)
            self.assertTrue(os.path.exists(results), run.stderr)
            runs = json.load(open(results))
            runs = runs if isinstance(runs, list) else runs["runs"]
            contacts = sum(r["human_contacts"] for r in runs)
            touched = sum(1 for r in runs if r["human_contacts"] > 0)
            self.assertEqual(len(runs), 6)
            self.assertGreater(contacts, 0, "walked_into must end in contact")
            out = subprocess.run([os.path.join(ROOT, "scripts/contact_analysis"), trace, tmp],
                                 check=True, capture_output=True, text=True).stdout
            m = re.match(r"(\d+) human contact events in (\d+) runs", out)
            self.assertIsNotNone(m, out)
            self.assertEqual((int(m.group(1)), int(m.group(2))), (contacts, touched), out)
            near = sum(r["time_within_0_45m_of_human_s"] for r in runs)
            self.assertGreater(near, 0.0)
            m = re.search(r"^([\d.]+) person-seconds within 0.45 m", out, re.M)
            self.assertIsNotNone(m, out)
            self.assertAlmostEqual(float(m.group(1)), near, delta=0.1 + 0.01 * near, msg=out)


if __name__ == "__main__":
    rosunit.unitrun("human_friendly_robot", "contact_analysis", ContactAnalysis, sysargs=sys.argv)
