#!/usr/bin/env python3
"""Tests of scripts/route_figure.py: the polar position of a camera centre (off-axis angle, azimuth,
distance), a key view's from its teach pose in memory.json, and a figure written from a synthetic
run directory; a directory without the method's runs is refused. Needs /usr/bin/python3 with
matplotlib.

  /usr/bin/python3 test/scripts/test_route_figure.py [-v]
"""
import csv
import io
import json
import math
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr

SCRIPTS_DIR = os.environ.get("SIFTVS_SCRIPTS_DIR") or os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
sys.path.insert(0, SCRIPTS_DIR)
import route_figure as rf  # noqa: E402  (needs the path above)


def orbit(off_deg, az_deg, depth):
    """The goal camera orbited about the point `depth` ahead (the ring key views' poses), as 16 numbers."""
    e, a = math.radians(off_deg), math.radians(az_deg)
    c = [depth * math.sin(e) * math.cos(a), -depth * math.sin(e) * math.sin(a), depth - depth * math.cos(e)]
    return [1, 0, 0, c[0], 0, 1, 0, c[1], 0, 0, 1, c[2], 0, 0, 0, 1]  # the rotation does not matter here


def write_output(root, rows):
    os.makedirs(os.path.join(root, "memory"))
    views = [{"wMc": orbit(0, 0, 0.6), "desired_depth_m": 0.6}, {"wMc": orbit(50, 90, 0.6), "desired_depth_m": 0.6}]
    with open(os.path.join(root, "memory", "memory.json"), "w") as f:
        json.dump({"goal": 0, "views": views}, f)
    with open(os.path.join(root, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "dx_mm", "dy_mm", "dz_mm", "strict_success", "route"])
        w.writerows(rows)


class RouteFigure(unittest.TestCase):
    def test_polar_positions(self):
        az, off, r = rf.polar([0.0, 0.0, 0.0], 0.6)  # the goal camera itself
        self.assertAlmostEqual(off, 0.0)
        self.assertAlmostEqual(r, 0.6)
        c = orbit(70, 135, 0.8)
        az, off, r = rf.polar([c[3], c[7], c[11] + 0.0], 0.8)
        self.assertAlmostEqual(off, 70.0)
        self.assertAlmostEqual(math.degrees(az), 135.0)
        self.assertAlmostEqual(r, 0.8)

    def test_key_views_and_the_figure(self):
        with tempfile.TemporaryDirectory() as root:
            write_output(root, [["decoupled:full", 500, -300, 400, 1, "1>0"], ["decoupled:full", 100, 50, 0, 0, ""]])
            views, depth, goal = rf.key_views(os.path.join(root, "memory", "memory.json"))
            self.assertEqual(goal, 0)
            self.assertAlmostEqual(views[1][1], 50.0)
            self.assertAlmostEqual(math.degrees(views[1][0]), 90.0)
            png = os.path.join(root, "routes.png")
            self.assertEqual(rf.main(["route_figure.py", root, png]), 0)
            self.assertGreater(os.path.getsize(png), 1000)
            with redirect_stderr(io.StringIO()):
                self.assertEqual(rf.main(["route_figure.py", root, png, "--method", "points"]), 1)


if __name__ == "__main__":
    unittest.main()
