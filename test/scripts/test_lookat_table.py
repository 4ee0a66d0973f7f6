#!/usr/bin/env python3
"""Tests of scripts/lookat_table.py: clean/ and vitvs/ runs in siftvs_benchmark's format give one row
per method present in both, each rule's count and interval from results.json, the final
translations of the strict successes only (from runs.csv), and the ablation rows in the
perturbation's order. Only the standard library.

  python3 test/scripts/test_lookat_table.py [-v]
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
import lookat_table as lt  # noqa: E402  (needs the path above)


def aggregate(strict, vitvs, cns, n):
    """A method's entry of results.json with the fields the table reads (intervals made distinct)."""
    return {"n": n, "strict_successes": strict, "strict_ci95": [0.11, 0.21], "vitvs_successes": vitvs,
            "vitvs_ci95": [0.12, 0.22], "cns_successes": cns, "cns_ci95": [0.13, 0.23]}


def write_run(root, name, methods, rows):
    """One run directory: results.json from \\p methods, runs.csv from (method, strict, final_t_mm) rows."""
    os.makedirs(os.path.join(root, name))
    with open(os.path.join(root, name, "results.json"), "w") as f:
        json.dump({"methods": methods}, f)
    with open(os.path.join(root, name, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["start_index", "method", "strict_success", "final_t_mm"])
        for k, (method, strict, final) in enumerate(rows):
            w.writerow([k, method, strict, final])


class LookAtTable(unittest.TestCase):
    def test_rows_cells_and_ablation(self):
        with tempfile.TemporaryDirectory() as root:
            write_run(root, "clean", {"decoupled:full": aggregate(3, 3, 3, 3), "points": aggregate(2, 2, 3, 3),
                                      "moments": aggregate(1, 1, 1, 3)}, [])
            write_run(root, "vitvs", {"decoupled:full": aggregate(2, 3, 3, 3), "points": aggregate(1, 2, 2, 3)},
                      [("decoupled:full", 1, 0.04), ("decoupled:full", 1, 0.30), ("decoupled:full", 0, 7.0),
                       ("points", 0, 0.9), ("points", 1, 0.10), ("points", 0, 5.0)])
            write_run(root, "ablation_static-noise", {"decoupled:full": aggregate(1, 1, 1, 2)},
                      [("decoupled:full", 1, 0.25), ("decoupled:full", 0, 3.0)])
            write_run(root, "ablation_erase", {"decoupled:full": aggregate(2, 2, 2, 2)},
                      [("decoupled:full", 1, 0.02), ("decoupled:full", 1, 0.06)])
            out = io.StringIO()
            with redirect_stdout(out):
                self.assertEqual(lt.main(["--results", root]), 0)
            lines = out.getvalue().splitlines()
        rows = [line for line in lines if line.startswith("| `")]
        self.assertEqual(len(rows), 2, "moments is not in the perturbed run: no row")
        full = rows[0].split(" | ")
        self.assertEqual(full[0], "| `decoupled:full`")
        self.assertEqual(full[1:4], ["3/3 [0.11, 0.21]", "3/3 [0.12, 0.22]", "3/3 [0.13, 0.23]"])
        self.assertEqual(full[4], "2/3 [0.11, 0.21]")
        self.assertEqual(full[7], "0.17 / 0.30 |", "median and worst of the strict successes only")
        self.assertTrue(rows[1].endswith("0.10 / 0.10 |"))
        ablation = [line for line in lines if line.startswith("| random") or line.startswith("| static")]
        self.assertEqual([a.split(" | ")[0] for a in ablation], ["| random erasing", "| static noise"])
        self.assertIn("2/2 [0.11, 0.21], 0.04", ablation[0])
        self.assertIn("1/2 [0.11, 0.21], 0.25", ablation[1])

    def test_missing_runs_are_an_error(self):
        with tempfile.TemporaryDirectory() as root:
            err = io.StringIO()
            sys.stderr, saved = err, sys.stderr
            try:
                self.assertEqual(lt.main(["--results", root]), 2)
            finally:
                sys.stderr = saved
        self.assertIn("needs clean/results.json", err.getvalue())


if __name__ == "__main__":
    unittest.main()
