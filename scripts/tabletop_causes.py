#!/usr/bin/env python3
"""Why the tabletop's runs failed, start by start: how much of the goal the start image shows, and how each ended.

For every run of a method that is not a strict success (runs.csv of a siftvs_benchmark output), the start pose is
rendered with its depth (siftvs_render --depth .npy) and a 25 x 19 grid of points on the goal's top face (the
target) is projected into it: a point counts as seen when it falls inside the image and the rendered depth there is
its own (within 5 mm), so another object in front of it hides it. Printed as a Markdown table: the start, the stop,
the iterations, the initial distance and rotation, the share of the goal inside the image and the share seen
(unhidden), and the cause read from those: "settled short" (the loop settled, but beyond the strict rule), "goal out of view" (less than a third inside the image), "goal hidden"
(less than half of what is in the image is seen), "first image not matched" (the goal seen, yet the run stopped
at its first image), or "lost in the loop" otherwise.

Usage: tabletop_causes.py --runs RUNS.csv --render SIFTVS_RENDER [--scene tabletop] [--method decoupled:full]
Needs numpy (Debian's python3-numpy, a dependency of python3-matplotlib).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

FX = FY = 502.3  # the scenes' camera, 640 x 480
U0, V0 = 319.5, 239.5
# the goal's top face in the reference camera frame: centre, half extents (m) and turn about the optical axis (rad)
GOALS = {"tabletop": (0.50, 0.12, 0.09, 0.0), "tabletop_b": (0.50, 0.11, 0.08, -0.35)}


def rotation(rx, ry, rz):
    """R = Rx Ry Rz, angles in degrees (siftvs' displacement convention)."""
    a, b, c = (math.radians(v) for v in (rx, ry, rz))
    Rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    Ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    Rz = np.array([[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]])
    return Rx @ Ry @ Rz


def goal_points(scene):
    """The grid on the goal's top face, reference camera frame (m)."""
    z, hx, hy, turn = GOALS[scene]
    c, s = math.cos(turn), math.sin(turn)
    pts = []
    for i in np.linspace(-1, 1, 25):
        for j in np.linspace(-1, 1, 19):
            x, y = i * hx, j * hy
            pts.append((c * x - s * y, s * x + c * y, z))
    return np.array(pts)


def visibility(render, scene, pose, workdir):
    """(share of the goal inside the image, share seen) from the start pose (mm, deg)."""
    png = os.path.join(workdir, "start.png")
    npy = os.path.join(workdir, "start_depth.npy")
    done = subprocess.run([render, "--scene", scene, "--width", "640", "--height", "480", "--pose",
                           " ".join("%.6f" % v for v in pose), "--out", png, "--depth", npy],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise RuntimeError("%s failed for the pose %s: %s" % (render, pose, done.stderr.strip()))
    depth = np.load(npy)
    R = rotation(*pose[3:])
    t = np.array(pose[:3]) * 1e-3
    inside = seen = 0
    pts = goal_points(scene)
    for p in pts:
        q = R.T @ (p - t)  # the point in the start camera's frame
        if q[2] <= 0:
            continue
        u, v = FX * q[0] / q[2] + U0, FY * q[1] / q[2] + V0
        iu, iv = int(round(u)), int(round(v))
        if 0 <= iu < 640 and 0 <= iv < 480:
            inside += 1
            if abs(float(depth[iv, iu]) - q[2]) < 0.005:
                seen += 1
    return inside / len(pts), seen / len(pts)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", required=True)
    parser.add_argument("--render", required=True)
    parser.add_argument("--scene", default="tabletop", choices=sorted(GOALS))
    parser.add_argument("--method", default="decoupled:full")
    args = parser.parse_args(argv)
    if not os.access(args.render, os.X_OK):
        parser.error("--render %s: not an executable (build siftvs_render first)" % args.render)
    try:
        with open(args.runs, newline="") as f:
            rows = [r for r in csv.DictReader(f) if r["method"] == args.method and r["strict_success"] != "1"]
    except (OSError, KeyError) as err:
        parser.error("--runs %s: not a siftvs_benchmark runs.csv (%s)" % (args.runs, err))
    print("| start | stop | iterations | initial mm, deg | goal in the image | goal seen | cause |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for r in rows:
            pose = [float(r[k]) for k in ("dx_mm", "dy_mm", "dz_mm", "rx_deg", "ry_deg", "rz_deg")]
            try:
                inside, seen = visibility(args.render, args.scene, pose, work)
            except RuntimeError as err:
                print("tabletop_causes.py: start %s: %s" % (r["start_index"], err), file=sys.stderr)
                return 1
            cause = ("settled short (%.2f mm)" % float(r["final_t_mm"]) if r["stop_reason"] == "settled"
                     else "goal out of view" if inside < 1 / 3 else "goal hidden" if seen < 0.5 * inside
                     else "first image not matched" if r["iterations"] == "0" else "lost in the loop")
            print("| %s | %s | %s | %.0f, %.0f | %.0f %% | %.0f %% | %s |" % (
                r["start_index"], r["stop_reason"], r["iterations"], float(r["initial_t_mm"]),
                float(r["initial_r_deg"]), 100 * inside, 100 * seen, cause))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
