#!/usr/bin/env python3
"""Tests of scripts/plot_run.py, scripts/paper_figures.py and scripts/siftvs_plotting.py.

Synthetic run directories in the documented format (docs/figures.md) are written to a temporary
directory: 4DOF coupled/decoupled Katana runs, a 6DOF coupled/decoupled free-camera pair, a
'points' run, an extra 4DOF run with the other controller, and figure2.csv. The scripts run as
subprocesses of this interpreter (sys.executable, which must have matplotlib: /usr/bin/python3).

  /usr/bin/python3 test/scripts/test_plotting.py [-v]

SIFTVS_SCRIPTS_DIR overrides where the scripts are looked for (default: ../../scripts from here).
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPTS_DIR = os.environ.get("SIFTVS_SCRIPTS_DIR") or os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
sys.path.insert(0, SCRIPTS_DIR)
import siftvs_plotting as sp  # noqa: E402  (needs the path above)

PLOT_RUN = os.path.join(SCRIPTS_DIR, "plot_run.py")
BENCHMARK_FIGURES = os.path.join(SCRIPTS_DIR, "benchmark_figures.py")
PAPER_FIGURES = os.path.join(SCRIPTS_DIR, "paper_figures.py")

# The log.csv header exactly as the siftvs_servo format specifies it (kept independent of the
# module's constant on purpose: the test checks the module against the specification).
SPEC_COLUMNS = ("iteration,time_s,keypoints,matches,inliers,tracked,feature_error_norm,e1,e2,e3,e4,e5,e6,"
                "vx,vy,vz,wx,wy,wz,tx_mm,ty_mm,tz_mm,rx_deg,ry_deg,rz_deg,"
                "t_render_ms,t_extract_ms,t_match_ms,t_verify_ms,t_features_ms,t_control_ms").split(",")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
NAMES_4DOF = ["f_x", "f_y", "f_z", "f_gamma"]
NAMES_6DOF = ["f_x", "f_y", "f_z", "f_alpha", "f_beta", "f_gamma"]

# Crossings the fixtures are built to have (first row = iteration 0):
#  coupled 4DOF:   f_x = 0.05 * 0.6^k -> below 5 % first at k = 6  (0.6^5 = 0.078, 0.6^6 = 0.047);
#                  tx = 20 * 0.85^k   -> k = 19 (0.85^18 = 0.054, 0.85^19 = 0.046);
#  decoupled 4DOF: both 0.75^k        -> k = 11 (0.75^10 = 0.056, 0.75^11 = 0.042).
EXPECTED = {
    "k4_coupled": {"iterations": 30, "ex": 6, "tx": 19},
    "k4_decoupled": {"iterations": 14, "ex": 11, "tx": 11},
}


def csv_cell(value):
    """A log.csv cell: empty for None, full precision for floats."""
    if value is None:
        return ""
    return repr(value) if isinstance(value, float) else str(value)


def write_run(run_dir, config, rows, feature_names, converged=True, stop_reason="converged"):
    """Writes log.csv (rows: list of dicts, missing e-columns left empty) and summary.json."""
    os.makedirs(run_dir, exist_ok=True)
    with open(os.path.join(run_dir, "log.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(SPEC_COLUMNS)
        for row in rows:
            writer.writerow([csv_cell(row.get(c)) for c in SPEC_COLUMNS])
    last = rows[-1]
    summary = {
        "converged": converged,
        "stop_reason": stop_reason,
        "iterations": len(rows),
        "final_task_error": {"t_mm": [last["tx_mm"], last["ty_mm"], last["tz_mm"]],
                             "thetau_deg": [last["rx_deg"], last["ry_deg"], last["rz_deg"]]},
        "max_abs_task_error": {
            "t_mm": [max(abs(r[c]) for r in rows) for c in ("tx_mm", "ty_mm", "tz_mm")],
            "thetau_deg": [max(abs(r[c]) for r in rows) for c in ("rx_deg", "ry_deg", "rz_deg")]},
        "path_length_ratio": 1.25,
        "mean_matches": 150.5,
        "median_times_ms": {"render": 3.0, "extract": 40.0, "match": 5.0, "verify": 1.0,
                            "features": 0.5, "control": 0.1},
        "config": config,
        "feature_names": feature_names,
    }
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)


def base_row(k):
    """The columns every fixture row has: counters, twist and stage times."""
    row = {"iteration": k, "time_s": 0.05 * k, "keypoints": 300, "matches": 150, "inliers": 140,
           "tracked": 0, "t_render_ms": 3.0, "t_extract_ms": 40.0, "t_match_ms": 5.0,
           "t_verify_ms": 1.0, "t_features_ms": 0.5, "t_control_ms": 0.1}
    row.update({c: 0.0 for c in ("vx", "vy", "vz", "wx", "wy", "wz")})
    return row


def rows_4dof(n, ex_rate, tx_rate, y_bump):
    """A 4DOF log: f_x decays with ex_rate, tx with tx_rate, z and gamma as tx, y a bump."""
    rows = []
    for k in range(n):
        row = base_row(k)
        e = [0.05 * ex_rate ** k, 0.0, 0.08 * tx_rate ** k, 0.43 * 0.75 ** k]
        row.update({"e1": e[0], "e2": e[1], "e3": e[2], "e4": e[3],
                    "feature_error_norm": math.sqrt(sum(v * v for v in e)),
                    "tx_mm": 20.0 * tx_rate ** k, "ty_mm": y_bump * (k / 6.0) * math.exp(1 - k / 6.0),
                    "tz_mm": 40.0 * tx_rate ** k, "rx_deg": 0.0, "ry_deg": 0.0,
                    "rz_deg": 25.0 * 0.75 ** k})
        rows.append(row)
    return rows


def rows_6dof(n, overshoot):
    """A 6DOF log; with overshoot the translations swing past zero (damped oscillation)."""
    rows = []
    start = (30.0, -20.0, 40.0, 10.0, -8.0, 15.0)
    for k in range(n):
        row = base_row(k)
        decay = 0.8 ** k
        swing = math.cos(0.35 * k) if overshoot else 1.0
        t = [start[0] * decay * swing * (1 + (0.6 * k * 0.8 ** k if overshoot else 0.0)),
             start[1] * decay * swing, start[2] * decay * swing, *[s * decay for s in start[3:]]]
        e = [v / 400.0 for v in t[:3]] + [math.radians(v) for v in t[3:]]
        row.update({f"e{i + 1}": e[i] for i in range(6)})
        row.update({"feature_error_norm": math.sqrt(sum(v * v for v in e)),
                    "tx_mm": t[0], "ty_mm": t[1], "tz_mm": t[2],
                    "rx_deg": t[3], "ry_deg": t[4], "rz_deg": t[5]})
        rows.append(row)
    return rows


def rows_points(n):
    """A 'points' log: only feature_error_norm is meaningful, e1..e6 empty."""
    rows = []
    for k in range(n):
        row = base_row(k)
        row.update({"feature_error_norm": 0.3 * 0.7 ** k, "tx_mm": 20.0 * 0.7 ** k,
                    "ty_mm": 0.0, "tz_mm": 40.0 * 0.7 ** k, "rx_deg": 0.0, "ry_deg": 0.0,
                    "rz_deg": 25.0 * 0.7 ** k})
        rows.append(row)
    return rows


def config(scene, dof, scheme, controller, initial="20 0 40 0 0 25"):
    """A summary.json config block."""
    return {"scene": scene, "dof": dof, "scheme": scheme, "controller": controller,
            "initial": initial, "gain": 0.3, "width": 640, "height": 480}


def write_figure2(path):
    """A figure2.csv: conventional current moves linearly with dx (slope depends on z), desired
    constant at 120 px; weighted current constant 0, desired nonlinear in dx."""
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["series", "z_offset_mm", "dx_mm", "current_u_px", "desired_u_px"])
        for z in (-40.0, 0.0, 40.0):
            for dx in range(-40, 41, 5):
                writer.writerow(["conventional", z, float(dx), 500.0 * (72.0 - dx) / (300.0 + z),
                                 120.0])
                writer.writerow(["weighted", z, float(dx), 0.0, -1.6 * dx + 0.012 * dx * dx])


def build_results(root):
    """Writes the fixture results directory; returns {name: run_dir}."""
    runs = {
        "k4_coupled": (config("katana", 4, "coupled", "one-to-one"), rows_4dof(30, 0.6, 0.85, 5.0),
                       NAMES_4DOF),
        "k4_decoupled": (config("katana", 4, "decoupled", "one-to-one"),
                         rows_4dof(14, 0.75, 0.75, 0.0), NAMES_4DOF),
        "k4_decoupled_full": (config("katana", 4, "decoupled", "full"),
                              rows_4dof(13, 0.75, 0.75, 0.0), NAMES_4DOF),
        "f6_coupled": (config("free", 6, "coupled", "full", "30 -20 40 10 -8 15"),
                       rows_6dof(40, True), NAMES_6DOF),
        "f6_decoupled": (config("free", 6, "decoupled", "full", "30 -20 40 10 -8 15"),
                         rows_6dof(25, False), NAMES_6DOF),
        "k4_points": (config("katana", 4, "points", "full"), rows_points(20), []),
    }
    dirs = {}
    for name, (cfg, rows, names) in runs.items():
        dirs[name] = os.path.join(root, "runs", name)
        write_run(dirs[name], cfg, rows, names)
    write_figure2(os.path.join(root, "figure2.csv"))
    return dirs


def run_script(*args):
    """Runs a script with this interpreter; returns the CompletedProcess (text output)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env,
                          timeout=120, check=False)


class PlottingTest(unittest.TestCase):
    """End-to-end and unit tests on one set of fixtures, written once."""

    def test_parse_initial_reads_the_list_and_the_older_string(self):
        self.assertEqual(sp.parse_initial([20, 0, 40, 0, 0, 25]), (20.0, 0.0, 40.0, 0.0, 0.0, 25.0))
        self.assertEqual(sp.parse_initial("20 0 40 0 0 25"), (20.0, 0.0, 40.0, 0.0, 0.0, 25.0))
        self.assertIsNone(sp.parse_initial([1, 2, 3]))
        self.assertIsNone(sp.parse_initial("1 2 x 4 5 6"))
        self.assertIsNone(sp.parse_initial(None))

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="siftvs_plotting_")
        cls.root = os.path.join(cls.tmp.name, "results")     # only the fixtures
        cls.scratch = os.path.join(cls.tmp.name, "scratch")  # outputs and broken inputs
        cls.runs = build_results(cls.root)
        cls.out = os.path.join(cls.scratch, "out")
        cls.paper = run_script(PAPER_FIGURES, "--results", cls.root, "--out", cls.out)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assertPng(self, path):
        """path is a PNG file of plausible size."""
        self.assertTrue(os.path.isfile(path), f"{path} not written")
        with open(path, "rb") as f:
            data = f.read()
        self.assertEqual(data[:8], PNG_SIGNATURE, f"{path} is not a PNG")
        self.assertGreater(len(data), 5000, f"{path} is suspiciously small")

    # --- plot_run ---

    def test_plot_run_writes_both_figures(self):
        names = ["k4_coupled", "k4_decoupled", "f6_coupled", "f6_decoupled", "k4_points"]
        result = run_script(PLOT_RUN, *[self.runs[n] for n in names])
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in names:
            self.assertPng(os.path.join(self.runs[name], "task_error.png"))
            self.assertPng(os.path.join(self.runs[name], "image_error.png"))

    def test_plot_run_help(self):
        result = run_script(PLOT_RUN, "--help")
        self.assertEqual(result.returncode, 0)
        self.assertIn("task_error.png", result.stdout)

    def test_plot_run_rejects_malformed_logs(self):
        good = "\n".join([",".join(SPEC_COLUMNS), ",".join(["0"] * len(SPEC_COLUMNS))]) + "\n"
        cases = {
            "missing": None,
            "empty": "",
            "header_only": ",".join(SPEC_COLUMNS) + "\n",
            "no_tx": good.replace("tx_mm,", "", 1),
            "text_cell": good.replace("\n0,", "\nzero,", 1),
            "short_row": good.rstrip("\n").rsplit(",", 1)[0] + "\n",
            "empty_required": good.replace("\n0,", "\n,", 1),
        }
        expected = {
            "missing": "no such file", "empty": "empty file", "header_only": "no iteration rows",
            "no_tx": "lacks the column(s) tx_mm", "text_cell": "'zero' is not a number",
            "short_row": "fields, the header has", "empty_required": "empty cell in column iteration",
        }
        dirs = []
        for name, text in cases.items():
            run_dir = os.path.join(self.scratch, "bad", name)
            os.makedirs(run_dir, exist_ok=True)
            if text is not None:
                with open(os.path.join(run_dir, "log.csv"), "w") as f:
                    f.write(text)
            dirs.append(run_dir)
            with self.subTest(case=name):
                with self.assertRaises(sp.RunError) as ctx:
                    sp.read_log(os.path.join(run_dir, "log.csv"))
                self.assertIn(expected[name], str(ctx.exception))
        # the good part of the header-only check: the one-row log is accepted
        with open(os.path.join(self.scratch, "bad", "one_row.csv"), "w") as f:
            f.write(good)
        self.assertEqual(len(sp.read_log(os.path.join(self.scratch, "bad", "one_row.csv"))["e1"]), 1)

        result = run_script(PLOT_RUN, *dirs)
        self.assertNotEqual(result.returncode, 0)
        for name in cases:
            self.assertIn(expected[name], result.stderr, name)
        self.assertFalse(os.path.exists(os.path.join(dirs[1], "task_error.png")))

    # --- crossings ---

    def test_crossing_on_crafted_series(self):
        iterations = list(range(10, 17))
        ex = [1.0, 0.5, 0.2, 0.06, 0.04, -0.03, 0.01]     # 5 % of 1.0 = 0.05: first at 14
        self.assertEqual(sp.crossing_iteration(iterations, ex), 14)
        self.assertEqual(sp.crossing_iteration(iterations, ex, settled=True), 14)
        tx = [-20.0, -10.0, 0.5, 3.0, 1.5, 0.9, 0.2]      # 5 % of 20 = 1: first 12, stays from 15
        self.assertEqual(sp.crossing_iteration(iterations, tx), 12)
        self.assertEqual(sp.crossing_iteration(iterations, tx, settled=True), 15)
        self.assertEqual(sp.crossing_iteration(iterations, [1.0, 0.05, 0.05]), None)  # strict
        self.assertEqual(sp.crossing_iteration(iterations, [0.0, 0.0]), None)
        self.assertEqual(sp.crossing_iteration(iterations, [1.0, 0.01, 0.5], settled=True), None)

    def test_crossings_in_results_json(self):
        self.assertEqual(self.paper.returncode, 0, self.paper.stderr)
        with open(os.path.join(self.out, "results.json")) as f:
            results = json.load(f)
        by_name = {run["name"]: run for run in results["runs"]}
        for name, expected in EXPECTED.items():
            run = by_name[f"runs/{name}"]
            self.assertEqual(run["iterations"], expected["iterations"], name)
            self.assertEqual(run["ex_column"], "e1", name)
            self.assertEqual(run["ex_below_5pct_first"], expected["ex"], name)
            self.assertEqual(run["tx_below_5pct_first"], expected["tx"], name)
            self.assertEqual(run["tx_below_5pct_settled"], expected["tx"], name)
        self.assertIsNone(by_name["runs/k4_points"]["ex_below_5pct_first"])
        # coupled: y bump of 5 mm peaks at k = 6; decoupled: none
        self.assertAlmostEqual(by_name["runs/k4_coupled"]["max_abs_ty_mm"], 5.0, places=6)
        self.assertEqual(by_name["runs/k4_decoupled"]["max_abs_ty_mm"], 0.0)
        comparison = results["comparison"]
        self.assertEqual(comparison["4dof"]["coupled"], "runs/k4_coupled")
        self.assertEqual(comparison["4dof"]["controller"], "one-to-one")
        self.assertEqual(comparison["6dof"]["decoupled"], "runs/f6_decoupled")
        self.assertEqual(comparison["6dof"]["controller"], "full")
        overshoot = by_name["runs/f6_coupled"]["translation_excursions"]["x"]["overshoot_mm"]
        self.assertGreater(overshoot, 0.0)
        self.assertEqual(by_name["runs/f6_decoupled"]["translation_excursions"]["x"]
                         ["overshoot_mm"], 0.0)

    # --- paper_figures ---

    def test_iterations_are_those_to_converge_when_converged(self):
        run_dir = os.path.join(self.tmp.name, "converge_count")
        write_run(run_dir, {"scene": "katana", "dof": 4, "scheme": "decoupled", "controller": "full"},
                  rows_4dof(40, 0.75, 0.75, 0.0), NAMES_4DOF)
        summary_path = os.path.join(run_dir, "summary.json")
        with open(summary_path) as f:
            summary = json.load(f)
        summary["iterations_to_converge"] = 25
        for converged, expected in ((True, 25), (False, 40)):
            summary["converged"] = converged
            with open(summary_path, "w") as f:
                json.dump(summary, f)
            self.assertEqual(sp.run_metrics(sp.load_run(run_dir))["iterations"], expected)

    def test_paper_figures_written(self):
        self.assertEqual(self.paper.returncode, 0, self.paper.stderr)
        for name in ("figure3_4dof.png", "figure4_6dof.png", "figure2.png"):
            self.assertPng(os.path.join(self.out, name))

    def test_results_md(self):
        self.assertEqual(self.paper.returncode, 0, self.paper.stderr)
        with open(os.path.join(self.out, "results.md")) as f:
            text = f.read()
        rows = {line.split("|")[1].strip(): [c.strip() for c in line.strip().strip("|").split("|")]
                for line in text.splitlines() if line.startswith("| runs/")}
        self.assertEqual(sorted(rows), sorted(f"runs/{n}" for n in self.runs))
        coupled = rows["runs/k4_coupled"]
        self.assertEqual(coupled[1:8], ["katana", "4", "coupled", "one-to-one", "yes", "30",
                                        "converged"])
        self.assertEqual(coupled[8], "5.00")                     # max |ty|
        self.assertEqual(rows["runs/k4_decoupled"][6], "14")
        self.assertEqual(rows["runs/k4_points"][3], "points")
        self.assertEqual(coupled[11:], ["1.250", "150.5", "3.0", "40.0", "5.0", "1.0", "0.5", "0.1"])
        # the comparison table: paper's numbers next to the runs'
        self.assertIn("| f_x image error below 5 % of initial (iteration) | ~12 | 6 | 12 | 11 |",
                      text)
        self.assertIn("| task x error below 5 % of initial (iteration) | ~25 | 19 | 12 | 11 |", text)
        self.assertIn("| iterations to converge | ~25 (until dz is gone) | 30 | 12 | 14 |", text)
        self.assertIn("| largest \\|y\\| (mm) | ~5 | 5.00 |", text)
        self.assertIn("### 6DOF", text)

    def test_deterministic_output(self):
        self.assertEqual(self.paper.returncode, 0, self.paper.stderr)
        again = os.path.join(self.scratch, "out_again")
        result = run_script(PAPER_FIGURES, "--results", self.root, "--out", again)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("results.md", "results.json", "figure3_4dof.png", "figure2.png"):
            with open(os.path.join(self.out, name), "rb") as a, \
                    open(os.path.join(again, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), f"{name} differs between two runs")

    def test_controller_option_skips_missing_figure(self):
        out = os.path.join(self.scratch, "out_full")
        result = run_script(PAPER_FIGURES, "--results", os.path.join(self.root, "runs"),
                            "--out", out, "--controller", "full")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("figure3_4dof.png skipped", result.stderr)   # no coupled 'full' 4DOF run
        self.assertIn("figure2.png skipped", result.stderr)        # figure2.csv is one level up
        self.assertFalse(os.path.exists(os.path.join(out, "figure3_4dof.png")))
        self.assertPng(os.path.join(out, "figure4_6dof.png"))
        with open(os.path.join(out, "results.md")) as f:
            self.assertIn("No coupled/decoupled pair of 4DOF runs found", f.read())

    def test_no_runs_is_an_error(self):
        empty = os.path.join(self.scratch, "empty")
        os.makedirs(empty, exist_ok=True)
        result = run_script(PAPER_FIGURES, "--results", empty, "--out",
                            os.path.join(self.scratch, "out_empty"))
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("no run directories", result.stderr)




class BenchmarkFiguresTest(unittest.TestCase):
    """benchmark_figures.py on a hand-made runs.csv: the four figures, and a clear error for a bad file."""

    HEADER = ("start_index,method,dx_mm,dy_mm,dz_mm,rx_deg,ry_deg,rz_deg,strict_success,cns_success,"
              "stop_reason,iterations,final_t_mm,final_r_deg,path_ratio,iterations_to_converge,initial_t_mm,"
              "initial_r_deg,max_deviation_mm,max_distance_mm,mean_matches,redraws,t_render_ms,t_extract_ms,"
              "t_match_ms,t_verify_ms,t_features_ms,t_control_ms")

    def test_writes_the_four_figures(self):
        with tempfile.TemporaryDirectory(prefix="siftvs_benchmark_figures_") as tmp:
            runs = os.path.join(tmp, "runs.csv")
            with open(runs, "w") as f:
                f.write(self.HEADER + "\n")
                for k in range(12):
                    for method, ok, ratio in (("decoupled:full", 1, 1.01), ("points", k % 3 != 0, 3.0 + k)):
                        f.write(f"{k},{method},{k},0,0,0,0,{15 * k - 90},{int(ok)},{int(ok)},settled,30,0.1,0.05,"
                                f"{ratio},{20 + k},{10 + 5 * k},{15 * k},1.0,{10 + 5 * k},400,0,1,10,2,1,0.2,0.1\n")
            result = subprocess.run([sys.executable, BENCHMARK_FIGURES, "--runs", runs, "--out", tmp],
                                    capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, result.stderr)
            for name in ("success_vs_translation", "success_vs_rotation", "iterations_vs_roll",
                         "path_ratio_histogram"):
                with open(os.path.join(tmp, name + ".png"), "rb") as png:
                    self.assertEqual(png.read(8), PNG_SIGNATURE, name)

    def test_a_missing_file_is_an_error(self):
        result = subprocess.run([sys.executable, BENCHMARK_FIGURES, "--runs", "/nonexistent/runs.csv",
                                 "--out", "/tmp"], capture_output=True, text=True)
        self.assertEqual(result.returncode, 1)
        self.assertIn("cannot read", result.stderr)

if __name__ == "__main__":
    unittest.main()
