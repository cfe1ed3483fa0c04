#!/usr/bin/python3
"""scripts/tracking_error sorts the tracks by what their person did lately: a
made-up trace of one person who walks east for 4 s, north for 2 s and then
stands, with a tracker that keeps the old velocity for 1 s after each change
(the constant-velocity fit's lag) and right otherwise. The steady walk must
come out without error, the first second after the turn and after the stop
with it, the time after that without.
Usage: test_tracking_error.py [rosunit args]"""
import csv
import os
import re
import subprocess
import sys
import tempfile
import unittest

import rosunit

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FRAME_S = 0.05
SPEED_M_S = 0.5
LAG_S = 1.0
FIELDS = ["scenario", "seed", "t_s", "x_m", "y_m", "humans_xy_m", "walkers_xy_v", "tracks"]


def person(t):
    """Position and velocity at t: east for 4 s, north for 2 s, then standing."""
    if t < 4.0:
        return (1.0 + SPEED_M_S * t, 2.0), (SPEED_M_S, 0.0)
    if t < 6.0:
        return (3.0, 2.0 + SPEED_M_S * (t - 4.0)), (0.0, SPEED_M_S)
    return (3.0, 3.0), (0.0, 0.0)


def write_trace(path):
    """The trace; returns the number of moving tracks that have a next frame."""
    rows = []
    n = int(round(8.0 / FRAME_S))
    for k in range(n + 1):
        t = k * FRAME_S
        (x, y), _ = person(t)
        _, v = person(max(0.0, t - LAG_S) if t >= 4.0 else t)  # the lagging estimate
        walkers = "%.4f %.4f %.4f %.4f" % (x, y, v[0], v[1])
        rows.append(dict(scenario="made_up", seed="1", t_s="%.3f" % t, x_m="0.0", y_m="0.0",
                         humans_xy_m="%.4f %.4f" % (x, y), walkers_xy_v=walkers, tracks=""))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        w.writerows(rows)
    return sum(1 for r in rows[:-1] if any(abs(float(c)) > 0.2 for c in r["walkers_xy_v"].split()[2:]))


def table(out):
    """label -> (tracks, share of bad errors [%]) from the last table of the output."""
    rows = {}
    for m in re.finditer(r"^  (\S.*?)\s+(\d+)  median [\d.]+, p90 [\d.]+;\s+([\d.]+) %\s+\d+$", out, re.M):
        rows[m.group(1)] = (int(m.group(2)), float(m.group(3)))
    return rows


class TrackingError(unittest.TestCase):
    def test_sorts_tracks_by_the_change_of_walk(self):
        with tempfile.TemporaryDirectory() as tmp:
            trace = os.path.join(tmp, "trace.csv")
            moving = write_trace(trace)
            out = subprocess.run([os.path.join(ROOT, "scripts/tracking_error"), trace], check=True,
                                 capture_output=True, text=True).stdout
        m = re.search(r"over 0.3 m/s \((\d+) of (\d+)\)", out)
        self.assertIsNotNone(m, out)
        self.assertEqual(int(m.group(2)), moving, out)
        rows = table(out)
        self.assertEqual(sum(n for n, _ in rows.values()), moving, out)
        self.assertEqual(rows["steady 3 s or more"][1], 0.0, out)
        self.assertEqual(rows["changed 0.0-0.5 s ago"][1], 100.0, out)
        self.assertEqual(rows["changed 0.5-1.0 s ago"][1], 100.0, out)
        self.assertEqual(rows["changed 1.0-1.5 s ago"][1], 0.0, out)
        self.assertEqual(rows["standing, walked 0.0-0.5 s ago"][1], 100.0, out)
        self.assertNotIn("standing, walked 1.0-1.5 s ago", rows, "no moving track after the lag\n" + out)
        # 1 s of lag after each change at 20 frames a second.
        bad = sum(round(n * s / 100.0) for n, s in rows.values())
        self.assertEqual(int(m.group(1)), bad, out)
        self.assertEqual(bad, 40, out)


if __name__ == "__main__":
    rosunit.unitrun("human_friendly_robot", "tracking_error", TrackingError, sysargs=sys.argv)
