#!/usr/bin/env python3
"""Tests of scripts/robustness_table.py: configurations named as run_robustness.sh names them,
each with a results.json in siftvs_benchmark's format, give one row per configuration in the order
of the perturbations and their strengths by value, with each method's cell, and the target runs
after them. Only the standard library.

  python3 test/scripts/test_robustness_table.py [-v]
"""
import json
import os
import sys
import tempfile
import unittest

SCRIPTS_DIR = os.environ.get("SIFTVS_SCRIPTS_DIR") or os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
sys.path.insert(0, SCRIPTS_DIR)
import robustness_table as rt  # noqa: E402  (needs the path above)


def summary(successes, n):
    """A method's entry of results.json with the fields the table reads."""
    return {"n": n, "strict_successes": successes, "strict_rate": successes / n, "strict_ci95": [0.5, 1.0],
            "median_iterations": 54.0, "median_final_t_mm": 0.123, "median_final_r_deg": 0.045}


class RobustnessTable(unittest.TestCase):
    def write(self, root, name, methods):
        os.makedirs(os.path.join(root, name))
        with open(os.path.join(root, name, "results.json"), "w") as f:
            json.dump({"methods": methods}, f)

    def test_rows_in_order_of_perturbation_then_strength_by_value(self):
        with tempfile.TemporaryDirectory() as root:
            for name in ["image_noise_10", "none", "image_noise_2", "intrinsics_5", "target_image_noise_5"]:
                self.write(root, name, {"decoupled:full": summary(9, 10), "points": summary(0, 10)})
            out = os.path.join(root, "table.md")
            self.assertEqual(rt.main(["--results", root, "--out", out]), 0)
            with open(out) as f:
                lines = f.read().splitlines()
        rows = [line for line in lines if line.startswith("| ") and "---" not in line]
        self.assertEqual([r.split(" | ")[0:2] for r in rows[1:5]],
                         [["| none", "-"], ["| image noise", "2 grey levels (std)"],
                          ["| image noise", "10 grey levels (std)"], ["| intrinsics off", "5 %"]])
        self.assertIn("9/10 = 0.90 [0.50, 1.00], 54 it, 0.12 mm / 0.04°", rows[1])
        self.assertIn("0/10 = 0.00 [0.50, 1.00] |", rows[1])  # no iterations without a success
        self.assertIn("–", rows[1])  # decoupled:one-to-one was not run
        self.assertTrue(any(r.startswith("| target_image_noise_5 | decoupled:full |") for r in rows))

    def test_target_runs_list_stops_and_the_starts_only_one_method_solves(self):
        with tempfile.TemporaryDirectory() as root:
            full = dict(summary(9, 10), stop_reasons={"settled": 9, "centroid weights": 1})
            points = dict(summary(8, 10), stop_reasons={"settled": 8, "iteration limit": 2},
                          paired_with="decoupled:full", solved_only_by_this=[4], solved_only_by_reference=[2, 7])
            self.write(root, "large", {"decoupled:full": full, "points": points})
            out = os.path.join(root, "table.md")
            self.assertEqual(rt.main(["--results", root, "--out", out]), 0)
            with open(out) as f:
                rows = [line for line in f.read().splitlines() if line.startswith("| large")]
        self.assertEqual(len(rows), 2)
        self.assertTrue(rows[0].endswith("| settled 9, centroid weights 1 | – | – |"), rows[0])
        self.assertTrue(rows[1].endswith("| settled 8, iteration limit 2 | 4 (vs decoupled:full) | "
                                         "2, 7 (vs decoupled:full) |"), rows[1])

    def test_light_and_hand_eye_strengths_come_from_the_protocol(self):
        self.assertEqual(rt.describe("light_0.6_45", {"perturbations": {"light_intensity": 0.6, "light_azimuth_deg": 45.0}}),
                         ("light change", "intensity ×0.6, azimuth 45°"))
        self.assertEqual(rt.describe("hand_eye_5", {"perturbations": {"hand_eye": [5.0, 5, 2, 3, 3, 2]}}),
                         ("hand-eye error (Katana 4DOF)", "5, 5, 2 mm / 3, 3, 2°"))
        self.assertEqual(rt.describe("hand_eye_none", {"perturbations": {"hand_eye": [0.0] * 6}})[1],
                         "none (the Katana's own baseline)")
        self.assertEqual(rt.describe("blur_2", {"perturbations": {"blur": 2.0}}), ("blur", "2 px (std)"))
        self.assertEqual(rt.describe("depth_error_15_scale"), ("Z* off", "15 % (--depth scale)"))
        self.assertEqual(rt.describe("wrong_matches_0.2_robust"), ("wrong matches", "0.2 fraction (--robust)"))
        self.assertEqual(rt.describe("image_noise_5_spread"), ("image noise", "5 grey levels (std) (--depth-feature spread)"))
        self.assertEqual(rt.describe("objects_free6_meanscale"), ("non-flat scene", "6DOF free camera (--depth-feature scale)"))
        self.assertLess(rt.natural("distortion_-0.05"), rt.natural("distortion_-0.1"))

    def test_no_results_is_an_error(self):
        with tempfile.TemporaryDirectory() as root:
            self.assertEqual(rt.main(["--results", root, "--out", os.path.join(root, "t.md")]), 1)


if __name__ == "__main__":
    unittest.main()
