#!/usr/bin/env python3
"""The look-at protocol's tables (README, docs/benchmark.md) from run_lookat.sh's outputs.

Usage: lookat_table.py --results DIR [--out FILE.md]
DIR holds `clean/` and `vitvs/` (every method on the same starts, clean and with ViT-VS's
perturbation) and, optionally, `ablation_<part>/` (each part of the perturbation alone), and optionally `clean_point_stage/` and `vitvs_point_stage/` (the
SIFT-moment scheme with `--final-stage points`, a row of its own above the others). Printed:
1. method x clean/perturbed x the three success rules (strict 0.5 mm / 0.5 deg, ViT-VS's, CNS's),
   each as successes/starts with its Wilson 95 % interval, and the perturbed run's final translation
   over its strict successes (median / worst, mm);
2. the ablation: per part and method, strict successes with their interval and the median final
   translation of the strict successes.
Only the standard library is used; every number is read from results.json (counts, intervals) or
runs.csv (the final translations), so the tables trace to the committed files.
"""
import argparse
import csv
import json
import os
import statistics
import sys

#: the ablation's directories, in the perturbation's order
ABLATION = [("ablation_erase", "random erasing"), ("ablation_brightness-contrast", "brightness and contrast"),
            ("ablation_static-noise", "static noise")]
#: the runs of the SIFT-moment scheme with the final stage on the points (the tabletops' setting), when present
STAGE = ("clean_point_stage", "vitvs_point_stage")
RULES = [("strict", "strict"), ("vitvs", "ViT-VS"), ("cns", "CNS")]


def load(run_dir):
    """results.json's per-method aggregates and runs.csv's rows of one run, or None when absent."""
    path = os.path.join(run_dir, "results.json")
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        methods = json.load(f)["methods"]
    with open(os.path.join(run_dir, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    return methods, rows


def score(aggregate, rule):
    """'k/n [lo, hi]' for one rule of one method's aggregate."""
    lo, hi = aggregate[f"{rule}_ci95"]
    return f"{aggregate[f'{rule}_successes']}/{aggregate['n']} [{lo:.2f}, {hi:.2f}]"


def strict_final_mm(rows, method):
    """Final translations (mm) of a method's strict successes."""
    return [float(r["final_t_mm"]) for r in rows if r["method"] == method and r["strict_success"] == "1"]


def main_table(clean, perturbed, label=""):
    """Markdown lines of table 1, each method's name followed by \p label."""
    header = ["method"] + [f"clean: {name}" for _, name in RULES] + [f"perturbed: {name}" for _, name in RULES]
    header.append("perturbed: final mm of the strict successes, median / worst")
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for method, agg in clean[0].items():
        if method not in perturbed[0]:
            continue
        cells = [f"`{method}`{label}"] + [score(agg, rule) for rule, _ in RULES]
        cells += [score(perturbed[0][method], rule) for rule, _ in RULES]
        final = strict_final_mm(perturbed[1], method)
        cells.append(f"{statistics.median(final):.2f} / {max(final):.2f}" if final else "-")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def ablation_table(results_dir):
    """Markdown lines of table 2, or [] without ablation runs."""
    runs = [(name, label, load(os.path.join(results_dir, name))) for name, label in ABLATION]
    runs = [(name, label, run) for name, label, run in runs if run is not None]
    if not runs:
        return []
    methods = list(runs[0][2][0].keys())
    header = ["part alone"] + [f"`{m}`: strict, median mm" for m in methods]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for _, label, (aggregates, rows) in runs:
        cells = [label]
        for m in methods:
            final = strict_final_mm(rows, m)
            median = f"{statistics.median(final):.2f}" if final else "-"
            cells.append(f"{score(aggregates[m], 'strict')}, {median}" if m in aggregates else "-")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def emit(lines, out):
    """The tables' lines to stdout, and to the file \p out when given."""
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if out:
        with open(out, "w") as f:
            f.write(text)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", required=True, help="run_lookat.sh's output directory")
    parser.add_argument("--out", help="write the tables here as well as to stdout")
    args = parser.parse_args(argv)
    clean = load(os.path.join(args.results, "clean"))
    perturbed = load(os.path.join(args.results, "vitvs"))
    if clean is None or perturbed is None:
        print(f"lookat_table.py: {args.results} needs clean/results.json and vitvs/results.json", file=sys.stderr)
        return 2
    lines = main_table(clean, perturbed)
    stage = [load(os.path.join(args.results, name)) for name in STAGE]
    if all(stage):  # the scene's setting first, below the header
        lines[2:2] = main_table(*stage, label=" with `--final-stage points`")[2:]
    ablation = ablation_table(args.results)
    if ablation:
        lines += [""] + ablation
    emit(lines, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
