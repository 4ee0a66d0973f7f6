#!/usr/bin/env python3
"""Tests of scripts/handover_table.py: on a synthetic benchmark output with logs, the largest twist
step within a hand-over's window and elsewhere, and the least speed during a blend; a directory
without hand-overs is reported. Only the standard library.

  python3 test/scripts/test_handover_table.py [-v]
"""
import csv
import io
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stdout, redirect_stderr

SCRIPTS_DIR = os.environ.get("SIFTVS_SCRIPTS_DIR") or os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
sys.path.insert(0, SCRIPTS_DIR)
import handover_table as ht  # noqa: E402  (needs the path above)


def write_output(root, hand_overs, vx):
    """runs.csv with one run (start 3, decoupled:full) and its log.csv with twists (vx, 0, 0, 0, 0, 0.1)."""
    with open(os.path.join(root, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["start_index", "method", "route", "hand_overs"])
        w.writerow([3, "decoupled:full", "5>0" if hand_overs else "0", hand_overs])
    log_dir = os.path.join(root, "logs", "start_0003_decoupled_full")
    os.makedirs(log_dir)
    with open(os.path.join(log_dir, "log.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["iteration", "vx", "vy", "vz", "wx", "wy", "wz"])
        for k, v in enumerate(vx):
            w.writerow([k, v, 0, 0, 0, 0, 0.1])


class HandOverTable(unittest.TestCase):
    def test_steps_at_and_away_from_the_hand_over(self):
        with tempfile.TemporaryDirectory() as root:
            # a jump of 0.05 at iteration 2 (away), a blend over iterations 5..6, a jump of 0.02 inside it
            write_output(root, "5-6", [0.10, 0.10, 0.15, 0.15, 0.15, 0.13, 0.11, 0.11, 0.11])
            runs, count, at, away, least = ht.summarize(root)
            self.assertEqual((runs, count), (1, 1))
            self.assertAlmostEqual(at[0], 0.02)
            self.assertAlmostEqual(away[0], 0.05)
            self.assertAlmostEqual(at[1], 0.0)
            self.assertAlmostEqual(least, 0.11)

    def test_no_hand_over_is_reported(self):
        with tempfile.TemporaryDirectory() as root:
            write_output(root, "", [0.1, 0.05])
            out, err = io.StringIO(), io.StringIO()
            with redirect_stdout(out), redirect_stderr(err):
                self.assertEqual(ht.main(["handover_table.py", root]), 1)
            self.assertIn("no run with a hand-over", err.getvalue())


if __name__ == "__main__":
    unittest.main()
