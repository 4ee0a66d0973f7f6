#!/usr/bin/env python3
"""Figures of a siftvs_benchmark run, from its runs.csv (docs/benchmark.md):

  success_vs_translation.png   strict success rate against the initial translation, one line per method
  success_vs_rotation.png      the same against the initial rotation
  iterations_vs_roll.png       iterations to converge (successes) against the initial roll
  path_ratio_histogram.png     path length / straight distance of the successes, per method

Usage: benchmark_figures.py --runs OUT/runs.csv --out OUT
Only numpy, matplotlib (Debian's python3-matplotlib) and the standard library; the output does not
depend on the environment (fixed style, no metadata).
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import siftvs_plotting as sp  # noqa: E402  (needs the path above)

BINS = 6


def read_runs(path):
    """The rows of runs.csv as dicts with numbers converted, grouped by method in file order."""
    by_method = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            for key, value in row.items():
                if key not in ("method", "stop_reason", "stop_message", "route", "hand_overs"):
                    row[key] = float(value)
            by_method.setdefault(row["method"], []).append(row)
    return by_method


def binned_rate(values, successes, edges):
    """Success rate per bin of values (NaN for an empty bin) and the bin centres."""
    centres, rates = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = [(v >= lo) and (v <= hi if hi == edges[-1] else v < hi) for v in values]
        n = sum(inside)
        centres.append(0.5 * (lo + hi))
        rates.append(sum(s for s, i in zip(successes, inside) if i) / n if n else float("nan"))
    return centres, rates


def success_figure(by_method, column, label, path):
    """Strict success rate against one initial error, binned."""
    values = [r[column] for rows in by_method.values() for r in rows]
    edges = np.linspace(0.0, max(values) if values and max(values) > 0 else 1.0, BINS + 1)
    fig, axes = sp.new_figure((5.5, 3.4))
    ax = axes[0][0]
    for method, rows in by_method.items():
        centres, rates = binned_rate([r[column] for r in rows], [r["strict_success"] for r in rows], edges)
        ax.plot(centres, rates, marker="o", label=method)
    ax.set_xlabel(label)
    ax.set_ylabel("strict success rate")
    ax.set_ylim(-0.05, 1.05)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    sp.save_figure(fig, path)


def iterations_figure(by_method, path):
    """Iterations to converge of the successes against the initial roll."""
    fig, axes = sp.new_figure((5.5, 3.4))
    ax = axes[0][0]
    for method, rows in by_method.items():
        ok = [r for r in rows if r["strict_success"]]
        ax.scatter([r["rz_deg"] for r in ok], [r["iterations_to_converge"] for r in ok], s=8, label=method)
    ax.set_xlabel("initial roll (deg)")
    ax.set_ylabel("iterations to converge")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    sp.save_figure(fig, path)


def path_ratio_figure(by_method, path):
    """Histograms of the path ratios of the successes."""
    ratios = {m: [r["path_ratio"] for r in rows if r["strict_success"] and r["path_ratio"] > 0]
              for m, rows in by_method.items()}
    everything = [v for values in ratios.values() for v in values]
    top = min(max(everything), 10.0) if everything else 2.0
    edges = np.linspace(1.0 if everything and min(everything) >= 1.0 else 0.9, max(top, 1.1), 25)
    fig, axes = sp.new_figure((5.5, 3.4))
    ax = axes[0][0]
    for method, values in ratios.items():
        if values:
            ax.hist(np.clip(values, edges[0], edges[-1]), bins=edges, histtype="step", label=method)
    ax.set_xlabel("path length / straight distance (successes; clipped at the axis ends)")
    ax.set_ylabel("runs")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    sp.save_figure(fig, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Figures of a siftvs_benchmark run from its runs.csv")
    parser.add_argument("--runs", required=True, help="runs.csv of siftvs_benchmark")
    parser.add_argument("--out", required=True, help="directory for the PNG files")
    args = parser.parse_args(argv)
    try:
        by_method = read_runs(args.runs)
    except (OSError, ValueError, KeyError) as e:
        print(f"benchmark_figures.py: cannot read {args.runs}: {e}", file=sys.stderr)
        return 1
    if not by_method:
        print(f"benchmark_figures.py: {args.runs} has no run", file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    with sp.style():
        success_figure(by_method, "initial_t_mm", "initial translation (mm)",
                       os.path.join(args.out, "success_vs_translation.png"))
        success_figure(by_method, "initial_r_deg", "initial rotation |θu| (deg)",
                       os.path.join(args.out, "success_vs_rotation.png"))
        iterations_figure(by_method, os.path.join(args.out, "iterations_vs_roll.png"))
        path_ratio_figure(by_method, os.path.join(args.out, "path_ratio_histogram.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
