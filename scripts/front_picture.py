#!/usr/bin/env python3
"""The README's picture from scripts/front_picture.sh's run: the annotated camera view (OUT/view.png) beside the
camera's path to the goal (OUT/log.csv: truth_x_mm, truth_y_mm, truth_z_mm, truth_deg, logged from the simulator;
the servo never read them). Writes OUT/front.png.
Usage: front_picture.py OUT_DIR"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: front_picture.py OUT_DIR")
    out = Path(sys.argv[1])
    for name in ("view.png", "log.csv"):
        if not (out / name).is_file():
            sys.exit(f"front_picture: no {out / name} (run scripts/front_picture.sh)")
    with open(out / "log.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("truth_x_mm")]
    if not rows:
        sys.exit(f"front_picture: {out / 'log.csv'} has no truth columns (a simulated robot logs them)")
    x, y, z = ([float(r[k]) for r in rows] for k in ("truth_x_mm", "truth_y_mm", "truth_z_mm"))
    deg = [float(r["truth_deg"]) for r in rows]
    mm = [(a * a + b * b + c * c) ** 0.5 for a, b, c in zip(x, y, z)]

    fig = plt.figure(figsize=(12.5, 4.6))
    view = fig.add_axes([0.0, 0.02, 0.47, 0.9])
    view.imshow(mpimg.imread(out / "view.png"))
    view.set_axis_off()
    view.set_title("the camera's view at frame 2: matches and features", fontsize=10)
    path = fig.add_axes([0.46, 0.1, 0.29, 0.8], projection="3d")
    path.plot(x, y, z, color="tab:blue")
    path.scatter([x[0]], [y[0]], [z[0]], color="tab:red", label="start")
    path.scatter([0], [0], [0], color="tab:green", marker="*", s=80, label="goal")
    path.set_xlabel("x, mm", fontsize=8)
    path.set_ylabel("y, mm", fontsize=8)
    path.set_zlabel("z, mm", fontsize=8)
    path.tick_params(labelsize=7)
    path.legend(fontsize=8, loc="upper left")
    path.set_title("the camera's path (goal camera frame)", fontsize=10)
    err = fig.add_axes([0.81, 0.16, 0.17, 0.68])
    err.semilogy(mm, label="mm")
    err.semilogy(deg, label="deg")
    err.axhline(0.5, color="grey", lw=0.8, ls="--")
    err.set_xlabel("iteration", fontsize=8)
    err.tick_params(labelsize=7)
    err.legend(fontsize=8)
    err.set_title("error to the goal (0.5: the paper's)", fontsize=10)
    fig.savefig(out / "front.png", dpi=100)


if __name__ == "__main__":
    main()
