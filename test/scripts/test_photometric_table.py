#!/usr/bin/env python3
"""Tests of scripts/photometric_table.py: a protocol row puts photometric's counts and intervals from
results.json beside the committed decoupled:full and points runs, lists the starts only photometric
solves, refuses runs whose starts differ; the paired rows give each method's strict count with the
median final translation of its successes, and the cost table the medians of the stage times.
Only the standard library.

  python3 test/scripts/test_photometric_table.py [-v]
"""
import csv
import io
import json
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stdout

SCRIPTS_DIR = os.environ.get("SIFTVS_SCRIPTS_DIR") or os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
sys.path.insert(0, SCRIPTS_DIR)
import photometric_table as pt  # noqa: E402  (needs the path above)

FIELDS = ["start_index", "method", "dx_mm", "dy_mm", "dz_mm", "rx_deg", "ry_deg", "rz_deg", "strict_success",
          "final_t_mm", "iterations", "t_render_ms", "t_extract_ms", "t_match_ms", "t_verify_ms", "t_features_ms",
          "t_control_ms"]


def aggregate(strict, n, reasons):
    """A method's entry of results.json with the fields the tables read."""
    return {"n": n, "strict_successes": strict, "strict_ci95": [0.11, 0.21], "vitvs_successes": strict,
            "vitvs_ci95": [0.12, 0.22], "cns_successes": strict, "cns_ci95": [0.13, 0.23],
            "median_iterations": 31.0, "median_path_ratio": 1.234, "stop_reasons": reasons}


def write_run(root, name, methods, rows):
    """A run directory: results.json from methods, runs.csv from (start, method, dx, strict, final, ms) rows."""
    os.makedirs(os.path.join(root, name))
    with open(os.path.join(root, name, "results.json"), "w") as f:
        json.dump({"methods": methods}, f)
    with open(os.path.join(root, name, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        for start, method, dx, strict, final, ms in rows:
            w.writerow([start, method, dx, 0, 0, 0, 0, 0, strict, final, 10, ms, 2 * ms, 0, 0, 0.5, 0.25])


class PhotometricTable(unittest.TestCase):
    def tables(self, root):
        out = io.StringIO()
        with redirect_stdout(out):
            self.assertEqual(pt.main(["--results", os.path.join(root, "mine"), "--committed",
                                      os.path.join(root, "committed")]), 0)
        return out.getvalue().splitlines()

    def test_protocol_row_beside_the_committed_runs(self):
        with tempfile.TemporaryDirectory() as root:
            write_run(root, "mine/lookat_clean", {"photometric": aggregate(1, 2, {"settled": 1, "controller error": 1})},
                      [(0, "photometric", 5.0, 1, 0.01, 30), (1, "photometric", 7.0, 0, 9.0, 30)])
            write_run(root, "committed/lookat/clean",
                      {"decoupled:full": aggregate(1, 2, {}), "points": aggregate(2, 2, {})},
                      [(0, "decoupled:full", 5.0, 0, 3.0, 60), (1, "decoupled:full", 7.0, 1, 0.02, 60),
                       (0, "points", 5.0, 1, 0.02, 60), (1, "points", 7.0, 1, 0.02, 60)])
            lines = self.tables(root)
        row = next(line for line in lines if line.startswith("| look-at protocol, clean"))
        cells = row.split(" | ")
        self.assertEqual(cells[1:4], ["1/2 [0.11, 0.21]", "1/2 [0.12, 0.22]", "1/2 [0.13, 0.23]"])
        self.assertEqual(cells[4], "31, 1.23")
        self.assertEqual(cells[5], "controller error 1, settled 1")
        self.assertEqual(cells[6:8], ["1/2 [0.11, 0.21]", "2/2 [0.11, 0.21]"])
        self.assertEqual(cells[8], "0 |", "start 0: photometric succeeds where decoupled:full does not")

    def test_different_starts_are_refused(self):
        with tempfile.TemporaryDirectory() as root:
            write_run(root, "mine/large", {"photometric": aggregate(0, 1, {})}, [(0, "photometric", 5.0, 0, 9, 30)])
            write_run(root, "committed/robustness/large", {"decoupled:full": aggregate(1, 1, {})},
                      [(0, "decoupled:full", 6.0, 1, 0.02, 60)])
            with self.assertRaises(SystemExit):
                self.tables(root)

    def test_paired_rows_and_cost(self):
        with tempfile.TemporaryDirectory() as root:
            methods = {m: aggregate(1, 2, {"settled": 2}) for m in ["photometric", "decoupled:full", "points"]}
            write_run(root, "mine/basin_1", methods,
                      [(0, "photometric", 1, 1, 0.004, 20), (1, "photometric", 2, 0, 4.0, 40),
                       (0, "decoupled:full", 1, 1, 0.02, 30), (1, "decoupled:full", 2, 1, 0.04, 30),
                       (0, "points", 1, 0, 2.0, 30), (1, "points", 2, 1, 0.03, 30)])
            os.makedirs(os.path.join(root, "committed"))
            lines = self.tables(root)
        row = next(line for line in lines if line.startswith("| ±10 mm"))
        self.assertIn("1/2 [0.11, 0.21], 0.004", row)
        self.assertIn("1/2 [0.11, 0.21], 0.030", row)
        cost = next(line for line in lines if line.startswith("| `photometric` |"))
        self.assertEqual(cost, "| `photometric` | 30.0 | 60.0 | 0.75 | 90.8 |", "medians of 20 and 40 ms")


if __name__ == "__main__":
    unittest.main()
