#!/usr/bin/env python3
"""The photometric baseline's tables (README, docs/photometric.md) from run_photometric.sh's outputs.

Usage: photometric_table.py --results DIR [--committed docs/results] [--out FILE.md]
DIR holds run_photometric.sh's runs. Printed:
1. per protocol, photometric beside decoupled:full and points from the committed runs of the other
   methods (the same starts: checked start by start), strict / ViT-VS / CNS successes with their
   Wilson 95 % intervals, photometric's median iterations and path ratio over its strict successes,
   its stop reasons, and the starts it solves that decoupled:full does not;
2. the basin and the light (photometric, decoupled:full and points in one run each): strict
   successes, median final translation of the successes, and milliseconds per iteration
   (medians of the runs' means: render, SIFT = extract + match + verify, control = features + control law).
Only the standard library is used; every number is read from results.json or runs.csv.
"""
import argparse
import os
import statistics
import sys

from lookat_table import emit, load, score  # one reader and writer of siftvs_benchmark's run directories

#: (photometric run, committed run of the other methods, label)
PROTOCOLS = [
    ("default/free6", "benchmark/free6", "default protocol, 6DOF free camera (±60 mm, ±20°, ±180°)"),
    ("default/katana4", "benchmark/katana4", "default protocol, 4DOF Katana (±40 mm, ±90°)"),
    ("large", "robustness/large", "large starts, 6DOF (±100 mm, ±30°, ±180°)"),
    ("lookat_clean", "lookat/clean", "look-at protocol, clean"),
    ("lookat_vitvs", "lookat/vitvs", "look-at protocol, ViT-VS perturbation"),
]
#: (run, label) of the paired runs on the poster
PAIRED = [
    ("basin_1", "±10 mm, ±2° tilt, ±5° roll"),
    ("basin_2", "±20 mm, ±4°, ±10°"),
    ("basin_3", "±40 mm, ±8°, ±20°"),
    ("basin_4", "±80 mm, ±16°, ±40°"),
    ("light_0.8", "±20 mm, ±4°, ±10°, light × 0.8"),
]
OTHERS = ["decoupled:full", "points"]
RULES = ["strict", "vitvs", "cns"]


def by_start(rows, method):
    """The rows of one method keyed by start index."""
    return {int(r["start_index"]): r for r in rows if r["method"] == method}


def same_starts(a, b):
    """True when every start both runs hold has the same displacement (to 1e-6 mm / deg)."""
    keys = ["dx_mm", "dy_mm", "dz_mm", "rx_deg", "ry_deg", "rz_deg"]
    return all(abs(float(a[i][k]) - float(b[i][k])) < 1e-6 for i in a.keys() & b.keys() for k in keys)


def stop_reasons(aggregate):
    """'settled 3, controller error 12' from an aggregate."""
    return ", ".join(f"{reason} {count}" for reason, count in sorted(aggregate["stop_reasons"].items()))


def protocol_table(results, committed):
    """Markdown lines of table 1."""
    header = ["protocol", "photometric: strict", "ViT-VS", "CNS", "iterations, path ratio", "stop reasons"]
    header += [f"`{m}`: strict" for m in OTHERS] + ["solved only by photometric"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for run, other, label in PROTOCOLS:
        mine = load(os.path.join(results, run))
        if mine is None:
            continue
        agg = mine[0]["photometric"]
        theirs = load(os.path.join(committed, other))
        cells = [label] + [score(agg, rule) for rule in RULES]
        cells.append(f"{agg['median_iterations']:.0f}, {agg['median_path_ratio']:.2f}" if agg["strict_successes"] else "-")
        cells.append(stop_reasons(agg))
        photometric = by_start(mine[1], "photometric")
        for m in OTHERS:
            ok = theirs is not None and m in theirs[0]
            if ok and not same_starts(photometric, by_start(theirs[1], m)):
                raise SystemExit(f"photometric_table.py: {run} and {other} hold different starts")
            cells.append(score(theirs[0][m], "strict") if ok else "-")
        if theirs is not None and "decoupled:full" in theirs[0]:
            reference = by_start(theirs[1], "decoupled:full")
            only = [i for i, r in photometric.items()
                    if r["strict_success"] == "1" and i in reference and reference[i]["strict_success"] != "1"]
            cells.append(", ".join(map(str, sorted(only))) or "none")
        else:
            cells.append("-")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def milliseconds(rows, method):
    """Medians over a method's runs of the mean stage times: (render, SIFT, control) ms per iteration."""
    runs = [r for r in rows if r["method"] == method and int(r["iterations"]) > 0]
    if not runs:
        return None
    render = statistics.median(float(r["t_render_ms"]) for r in runs)
    sift = statistics.median(float(r["t_extract_ms"]) + float(r["t_match_ms"]) + float(r["t_verify_ms"]) for r in runs)
    control = statistics.median(float(r["t_features_ms"]) + float(r["t_control_ms"]) for r in runs)
    return render, sift, control


def paired_table(results):
    """Markdown lines of table 2."""
    methods = ["photometric"] + OTHERS
    header = ["starts on the poster"] + [f"`{m}`: strict, median mm" for m in methods] + ["photometric: stop reasons"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    cost = {}
    for run, label in PAIRED:
        loaded = load(os.path.join(results, run))
        if loaded is None:
            continue
        aggregates, rows = loaded
        cells = [label]
        for m in methods:
            final = [float(r["final_t_mm"]) for r in rows if r["method"] == m and r["strict_success"] == "1"]
            median = f"{statistics.median(final):.3f}" if final else "-"
            cells.append(f"{score(aggregates[m], 'strict')}, {median}")
            if run.startswith("basin"):
                cost.setdefault(m, []).append(milliseconds(rows, m))
        cells.append(stop_reasons(aggregates["photometric"]))
        lines.append("| " + " | ".join(cells) + " |")
    if cost:
        lines += ["", "| method | render | SIFT (extract, match, verify) | features and control law | total |",
                  "|---|---|---|---|---|"]
        for m in methods:
            parts = [p for p in cost.get(m, []) if p is not None]
            if not parts:
                continue
            render, sift, control = (statistics.median(p[k] for p in parts) for k in range(3))
            lines.append(f"| `{m}` | {render:.1f} | {sift:.1f} | {control:.2f} | {render + sift + control:.1f} |")
    return lines


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", required=True, help="run_photometric.sh's output directory")
    parser.add_argument("--committed", default="docs/results", help="the other methods' runs")
    parser.add_argument("--out", help="write the tables here as well as to stdout")
    args = parser.parse_args(argv)
    lines = protocol_table(args.results, args.committed) + [""] + paired_table(args.results)
    emit(lines, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
