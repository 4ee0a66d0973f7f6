#!/usr/bin/env python3
"""Compares two siftvs_benchmark runs of the same starts on the sparse scene (scripts/run_sparse.sh):
the adaptive default against the fixed downscale, start by start: strict successes, how the others
stopped, and the verified matches per frame (runs.csv's mean_matches) where both servoed.
Usage: sparse_table.py ADAPTIVE_DIR FIXED_DIR   (Markdown on stdout)"""
import csv
import statistics
import sys
from pathlib import Path


def runs(directory):
    """runs.csv of a benchmark directory, by start index."""
    path = Path(directory) / "runs.csv"
    if not path.is_file():
        sys.exit(f"sparse_table: no {path} (run scripts/run_sparse.sh)")
    with open(path, newline="") as f:
        return {int(r["start_index"]): r for r in csv.DictReader(f)}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: sparse_table.py ADAPTIVE_DIR FIXED_DIR")
    adaptive, fixed = runs(sys.argv[1]), runs(sys.argv[2])
    common = sorted(set(adaptive) & set(fixed))
    strict = lambda rs, k: rs[k]["strict_success"] == "1"
    both = [k for k in common if float(adaptive[k]["mean_matches"]) > 0 and float(fixed[k]["mean_matches"]) > 0]
    ratios = [float(adaptive[k]["mean_matches"]) / float(fixed[k]["mean_matches"]) for k in both]
    print("# Sparse scene: adaptive detection against a fixed downscale\n")
    print(f"{len(common)} look-at starts on models/scene_sparse.xml, decoupled:full, the same starts for both "
          "(scripts/run_sparse.sh; raw runs in adaptive/ and fixed/).\n")
    print("| perception | strict (0.5 mm, 0.5°) | stopped with too few matches | verified matches per frame, median over starts |")
    print("|---|---|---|---|")
    for name, rs in (("adaptive (default: sparse reference detected at downscale 1)", adaptive),
                     ("fixed downscale 0.6 (--sparse-keypoints 0)", fixed)):
        ok = sum(strict(rs, k) for k in common)
        few = sum(rs[k]["stop_reason"] == "too few matches" for k in common)
        matches = statistics.median(float(rs[k]["mean_matches"]) for k in both) if both else float("nan")
        print(f"| {name} | {ok} / {len(common)} | {few} | {matches:.0f} |")
    if ratios:
        print(f"\nVerified matches per frame, adaptive / fixed, over the {len(both)} starts both servoed: median "
              f"{statistics.median(ratios):.2f}×, lowest {min(ratios):.2f}×.")
    rescued = [k for k in common if strict(adaptive, k) and not strict(fixed, k)]
    lost = [k for k in common if strict(fixed, k) and not strict(adaptive, k)]
    print(f"\nStrict with adaptive detection only: starts {rescued or 'none'}; with the fixed downscale only: "
          f"{lost or 'none'}.")


if __name__ == "__main__":
    main()
