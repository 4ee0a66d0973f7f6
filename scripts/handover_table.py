#!/usr/bin/env python3
"""How smooth the hand-overs of routes through a visual memory are, from siftvs_benchmark outputs.

  handover_table.py DIR [DIR ...]

Each DIR is a siftvs_benchmark --out directory run with --key-views and --keep-logs. For every run
with a hand-over, reads runs.csv's hand_overs column ("start-end;...") and the run's log.csv (the
twist columns vx..wz), and reports, per directory: the largest change of the twist between two
iterations from one iteration before a hand-over's first blended twist to one after its last
(m/s, the translation; rad/s, the rotation), the same largest change elsewhere in the run for
comparison, and the smallest twist norm during the hand-overs (a servo that stopped at the
intermediate view would show 0; m/s, the translation). Prints a markdown table; exits 1 when a directory has no run
with a hand-over or its logs are missing.
"""
import csv
import math
import os
import sys

TWIST = ("vx", "vy", "vz", "wx", "wy", "wz")


def twists(log_path):
    """The twist of every iteration of a log.csv, in order."""
    with open(log_path, newline="") as f:
        return [[float(row[k]) for k in TWIST] for row in csv.DictReader(f)]


def step(a, b, first):
    """Norm of the change of three components of the twist from a to b."""
    return math.sqrt(sum((b[i] - a[i]) ** 2 for i in range(first, first + 3)))


def norm(v, first):
    """Norm of three components of a twist."""
    return math.sqrt(sum(v[i] ** 2 for i in range(first, first + 3)))


def hand_over_windows(cell):
    """[(start, end), ...] of a hand_overs cell."""
    return [tuple(int(x) for x in part.split("-")) for part in cell.split(";") if part]


def summarize(directory):
    """(runs with hand-overs, hand-overs, worst linear and angular step at them, worst elsewhere, least norm)."""
    with open(os.path.join(directory, "runs.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["hand_overs"]]
    at, away, least, count = [0.0, 0.0], [0.0, 0.0], math.inf, 0
    for r in rows:
        name = "start_%04d_%s" % (int(r["start_index"]), r["method"].replace(":", "_"))
        v = twists(os.path.join(directory, "logs", name, "log.csv"))
        windows = hand_over_windows(r["hand_overs"])
        count += len(windows)
        near = set()
        for start, end in windows:
            near.update(range(start - 1, end + 2))
            least = min([least] + [norm(v[k], 0) for k in range(start, min(end + 1, len(v)))])
        for k in range(1, len(v)):
            target = at if k in near else away
            target[0] = max(target[0], step(v[k - 1], v[k], 0))
            target[1] = max(target[1], step(v[k - 1], v[k], 3))
    return len(rows), count, at, away, least


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    print("| run | runs with a hand-over | hand-overs | largest twist step at a hand-over, m/s / rad/s | "
          "largest step elsewhere, m/s / rad/s | least speed during a hand-over, m/s |")
    print("|---|---|---|---|---|---|")
    status = 0
    for directory in argv[1:]:
        try:
            runs, count, at, away, least = summarize(directory)
        except (OSError, KeyError, ValueError) as e:
            print("handover_table.py: %s: %s" % (directory, e), file=sys.stderr)
            status = 1
            continue
        if runs == 0:
            print("handover_table.py: %s: no run with a hand-over" % directory, file=sys.stderr)
            status = 1
            continue
        print("| %s | %d | %d | %.3f / %.3f | %.3f / %.3f | %.3f |" % (
            os.path.basename(os.path.normpath(directory)), runs, count, at[0], at[1], away[0], away[1], least))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
