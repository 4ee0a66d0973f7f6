#!/usr/bin/env python3
"""The routes of a siftvs_benchmark run through a visual memory, on the view hemisphere.

  /usr/bin/python3 scripts/route_figure.py OUT_DIR FIGURE.png [--method decoupled:full]

OUT_DIR is a siftvs_benchmark --out directory run with --key-views rings:... (it holds memory/memory.json,
the key views' teach poses, and runs.csv, the starts and the routes). The hemisphere is drawn as a
polar plot seen from above the target: the radius is the angle off the target's normal (deg, through
its centre, on the goal camera's side), the angle the azimuth about it (0 towards the goal camera's
x). Key views are grey dots (darker at a larger distance), starts are circles (filled green when the
run ended within 0.5 mm and 0.5 deg, red crosses otherwise), and each start's route is a line
through its key views to the goal at the centre. The target's centre is taken on the goal camera's
axis at the goal view's Z*, as the ring key views look at it.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def inverse(M):
    """The inverse of a 4x4 rigid transform given as rows."""
    R = [[M[j][i] for j in range(3)] for i in range(3)]
    t = [-sum(R[i][k] * M[k][3] for k in range(3)) for i in range(3)]
    return [R[0] + [t[0]], R[1] + [t[1]], R[2] + [t[2]], [0, 0, 0, 1]]


def times(A, B):
    """The product of two 4x4 transforms."""
    return [[sum(A[i][k] * B[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def polar(centre, depth):
    """(azimuth rad, off-axis deg, distance m) of a camera centre given in the goal camera's frame."""
    d = [centre[0], centre[1], centre[2] - depth]  # from the target's centre (0, 0, Z*)
    r = math.sqrt(sum(x * x for x in d))
    off = math.degrees(math.acos(max(-1.0, min(1.0, -d[2] / r))))
    return math.atan2(-d[1], d[0]), off, r


def key_views(memory_path):
    """Polar positions of the key views, and the goal's Z*."""
    with open(memory_path) as f:
        memory = json.load(f)
    goal = memory["goal"]
    views = memory["views"]
    pose = lambda v: [v["wMc"][4 * r:4 * r + 4] for r in range(4)]
    g_inv = inverse(pose(views[goal]))
    depth = views[goal]["desired_depth_m"]
    positions = []
    for v in views:
        gMk = times(g_inv, pose(v))
        positions.append(polar([gMk[0][3], gMk[1][3], gMk[2][3]], depth))
    return positions, depth, goal


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out_dir")
    parser.add_argument("figure")
    parser.add_argument("--method", default="decoupled:full")
    args = parser.parse_args(argv[1:])
    try:
        views, depth, goal = key_views(os.path.join(args.out_dir, "memory", "memory.json"))
        with open(os.path.join(args.out_dir, "runs.csv"), newline="") as f:
            runs = [r for r in csv.DictReader(f) if r["method"] == args.method]
    except (OSError, KeyError, ValueError) as e:
        print("route_figure.py: %s" % e, file=sys.stderr)
        return 1
    if not runs:
        print("route_figure.py: no run of %s in %s" % (args.method, args.out_dir), file=sys.stderr)
        return 1
    fig = plt.figure(figsize=(6.4, 6.4), dpi=110)
    ax = fig.add_subplot(projection="polar")
    far = max(r for _, _, r in views)
    for k, (az, off, r) in enumerate(views):
        if k != goal:
            ax.scatter(az, off, s=18, color=str(0.75 - 0.5 * r / far), zorder=3)
    ok = failed = 0
    for run in runs:
        start = polar([float(run["dx_mm"]) / 1e3, float(run["dy_mm"]) / 1e3, float(run["dz_mm"]) / 1e3], depth)
        success = run["strict_success"] == "1"
        route = [int(v) for v in run["route"].split(">")] if run["route"] else []
        points = [start] + [views[v] for v in route]
        ax.plot([p[0] for p in points], [p[1] for p in points], lw=0.6, alpha=0.6,
                color="tab:green" if success else "tab:red", zorder=2)
        if success:
            ok += 1
            ax.scatter(start[0], start[1], s=14, facecolors="tab:green", edgecolors="none", zorder=4)
        else:
            failed += 1
            ax.scatter(start[0], start[1], s=22, marker="x", color="tab:red", zorder=4)
    ax.scatter(0, 0, s=40, marker="*", color="black", zorder=5)
    ax.set_rmax(90)
    ax.set_rticks([20, 40, 60, 80])
    ax.set_title("%s: %d of %d starts within 0.5 mm; key views in grey" % (args.method, ok, ok + failed), fontsize=9)
    fig.savefig(args.figure, metadata={"Software": None})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
