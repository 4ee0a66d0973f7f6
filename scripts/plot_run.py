#!/usr/bin/env python3
"""Plots one or more siftvs_servo runs.

For every run directory DIR (written by `siftvs_servo --out DIR`: log.csv and summary.json, see
docs/figures.md) this writes

  DIR/task_error.png   translation (mm) and theta-u rotation (deg) error of the camera in the
                       desired camera frame vs iteration, two stacked panels (paper, Figures 3-4);
  DIR/image_error.png  the feature error components e1.. labelled with summary.json's
                       feature_names (the error norm for the 'points' scheme) vs iteration.

Titles give the scene, DOF, scheme, controller and stop reason; a dotted line marks the iteration
of convergence. A directory whose log.csv is missing, empty or malformed is reported on stderr and
makes the exit status 1 (the other directories are still plotted).

Run with Debian's interpreter, which has matplotlib:  /usr/bin/python3 scripts/plot_run.py DIR...
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import siftvs_plotting as sp  # noqa: E402  (needs the path above)

FIGURE_SIZE = (7.0, 5.2)
IMAGE_FIGURE_SIZE = (7.0, 3.6)


def plot_task_error(run, path):
    """Writes the two-panel task-space error figure of one run to path."""
    with sp.style():
        fig, axes = sp.new_figure(FIGURE_SIZE, nrows=2, sharex=True)
        sp.draw_task_translation(axes[0, 0], run)
        sp.draw_task_rotation(axes[1, 0], run)
        axes[1, 0].set_xlabel("iteration")
        fig.suptitle("Task space error\n" + sp.run_title(run))
        sp.save_figure(fig, path)


def plot_image_error(run, path):
    """Writes the feature (image) error figure of one run to path."""
    with sp.style():
        fig, axes = sp.new_figure(IMAGE_FIGURE_SIZE)
        sp.draw_image_error(axes[0, 0], run)
        axes[0, 0].set_xlabel("iteration")
        fig.suptitle("Image error\n" + sp.run_title(run))
        sp.save_figure(fig, path)


def plot_run_dir(run_dir):
    """Loads run_dir and writes its two figures into it; returns the paths written.

    Raises siftvs_plotting.RunError if the run cannot be read.
    """
    run = sp.load_run(run_dir)
    if not run["has_summary"]:
        print(f"plot_run: warning: {os.path.join(run_dir, 'summary.json')} not found; "
              "titles and feature names will be generic", file=sys.stderr)
    paths = [os.path.join(run_dir, "task_error.png"), os.path.join(run_dir, "image_error.png")]
    plot_task_error(run, paths[0])
    plot_image_error(run, paths[1])
    return paths


def parse_args(argv):
    """The command line: one or more run directories."""
    parser = argparse.ArgumentParser(
        description="Write task_error.png and image_error.png into each siftvs_servo run "
                    "directory (which must hold log.csv; summary.json is used if present).")
    parser.add_argument("run_dirs", metavar="DIR", nargs="+", help="a siftvs_servo --out directory")
    parser.add_argument("-q", "--quiet", action="store_true", help="do not list the files written")
    return parser.parse_args(argv)


def main(argv=None):
    """Plots every directory given; returns 0 if all could be plotted, else 1."""
    args = parse_args(argv)
    status = 0
    for run_dir in args.run_dirs:
        try:
            paths = plot_run_dir(run_dir)
        except sp.RunError as err:
            print(f"plot_run: error: {err}", file=sys.stderr)
            status = 1
            continue
        if not args.quiet:
            for path in paths:
                print(path)
    return status


if __name__ == "__main__":
    sys.exit(main())
