#!/usr/bin/env python3
"""Draws the paper's Figures 2-4 from siftvs results and writes the results report.

  paper_figures.py --results RESULTS_DIR --out OUT_DIR [--controller auto|one-to-one|full]

RESULTS_DIR is searched (recursively) for run directories, i.e. directories holding a log.csv and
a summary.json as written by `siftvs_servo --out`; their names do not matter, runs are selected by
summary.json's config. Written to OUT_DIR:

  figure3_4dof.png  2x2 like the paper's Figure 3: image error (top) and task error (bottom) of the
                    4DOF coupled (left) and decoupled (right) runs; katana scene preferred, else free;
  figure4_6dof.png  1x2 like Figure 4: task error of the 6DOF coupled (left) and decoupled (right)
                    runs of the free scene;
  figure2.png       from RESULTS_DIR/figure2.csv, if present: the centroid u-component (px) vs the
                    lateral error dx (mm), conventional and weighted, current and desired view;
  results.md        a table of all runs and a comparison with the numbers the paper reports;
  results.json      the same numbers, machine-readable.

The controller of the runs in Figures 3 and 4 is --controller; 'auto' (the default) takes
'one-to-one' where both a coupled and a decoupled run exist with it, else 'full'. Among several
matching 4DOF runs the one started from the paper's displacement (20 0 40 0 0 25) is preferred,
then the first by name. A figure whose runs are missing is skipped with a warning; the exit status
is 1 only if RESULTS_DIR holds no readable run at all (2 for a command-line error).

Run with Debian's interpreter: /usr/bin/python3 scripts/paper_figures.py --results R --out O
"""
import argparse
import csv
import json
import math
import os
import sys

from matplotlib.lines import Line2D
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import siftvs_plotting as sp  # noqa: E402  (needs the path above)

CONTROLLERS = ("one-to-one", "full")
FIGURE3_SIZE = (9.0, 6.4)
FIGURE4_SIZE = (9.0, 3.6)
FIGURE2_SIZE = (8.6, 4.6)
FIGURE2_COLUMNS = ("series", "z_offset_mm", "dx_mm", "current_u_px", "desired_u_px")
FIGURE2_SERIES = ("conventional", "weighted")

#: What section 5 of the paper reports for the 4DOF experiment (Katana, start 20 0 40 0 0 25).
PAPER_4DOF = {
    "coupled": {"iterations": "~25 (until dz is gone)", "ex_below_5pct": "~12",
                "tx_below_5pct": "~25", "max_abs_ty_mm": "~5", "final_t_mm": "not given",
                "final_thetau_deg": "not given"},
    "decoupled": {"iterations": "12", "ex_below_5pct": "12", "tx_below_5pct": "12",
                  "max_abs_ty_mm": "~0 (no y disturbance)", "final_t_mm": "< 0.5",
                  "final_thetau_deg": "< 0.5"},
}

#: What it reports, qualitatively, for the 6DOF simulation (Figure 4).
PAPER_6DOF = {
    "coupled": {"x": "overshoot; grows first", "y": "overshoot", "z": "overshoot; grows first",
                "summary": "substantial coupling among the DOF"},
    "decoupled": {"x": "small residual overshoot (from K_xbeta)",
                  "y": "small residual overshoot (from K_yalpha)", "z": "smooth",
                  "summary": "smooth, largely independent convergence"},
}


def warn(message):
    """Prints a warning on stderr."""
    print(f"paper_figures: warning: {message}", file=sys.stderr)


# --- finding and selecting runs -----------------------------------------------------------------

def discover_runs(results_dir):
    """Loads every run directory below results_dir (one holding log.csv), sorted by relative path.

    Runs that cannot be read, or lack summary.json, are skipped with a warning.
    """
    runs = []
    for root, dirs, files in os.walk(results_dir):
        dirs.sort()
        if "log.csv" not in files:
            continue
        name = os.path.relpath(root, results_dir)
        name = os.path.basename(os.path.abspath(results_dir)) if name == "." else name
        try:
            run = sp.load_run(root, name=name.replace(os.sep, "/"))
        except sp.RunError as err:
            warn(f"skipping run: {err}")
            continue
        if not run["has_summary"]:
            warn(f"skipping {root}: no summary.json (runs are selected by its config)")
            continue
        runs.append(run)
    runs.sort(key=lambda r: r["name"])
    return runs


def _matches(run, dof, scene, scheme, controller):
    """Whether run's config has these values."""
    config = run["config"]
    return (config.get("dof") == dof and config.get("scene") == scene
            and config.get("scheme") == scheme and config.get("controller") == controller)


def _pick(candidates, dof, label):
    """One run out of the candidates: the paper's 4DOF start first, then by name; warns if several."""
    def rank(run):
        initial = sp.parse_initial(run["config"].get("initial"))
        return (not (dof == 4 and initial == sp.PAPER_4DOF_INITIAL), run["name"])

    chosen = sorted(candidates, key=rank)
    if len(chosen) > 1:
        warn(f"{len(chosen)} runs match {label}: using {chosen[0]['name']} "
             f"(others: {', '.join(r['name'] for r in chosen[1:])})")
    return chosen[0]


def select_pair(runs, dof, scenes, controller):
    """A coupled and a decoupled run with the same scene and controller, for one figure.

    scenes: in order of preference; controller: 'auto' (one-to-one, else full) or a controller name.
    Returns {'scene', 'controller', 'coupled', 'decoupled'} or None if no scene/controller has both.
    """
    controllers = CONTROLLERS if controller == "auto" else (controller,)
    for scene in scenes:
        for ctrl in controllers:
            pair = {}
            for scheme in ("coupled", "decoupled"):
                candidates = [r for r in runs if _matches(r, dof, scene, scheme, ctrl)]
                if candidates:
                    pair[scheme] = _pick(candidates, dof, f"{dof}DOF {scene} {scheme} {ctrl}")
            if len(pair) == 2:
                return {"scene": scene, "controller": ctrl, **pair}
    return None


# --- figures ------------------------------------------------------------------------------------

def figure3(pair, path):
    """The 2x2 4DOF figure: image error (top), task error (bottom); coupled left, decoupled right."""
    with sp.style():
        fig, axes = sp.new_figure(FIGURE3_SIZE, nrows=2, ncols=2, sharex=True, sharey="row")
        for col, scheme in enumerate(("coupled", "decoupled")):
            run = pair[scheme]
            sp.draw_image_error(axes[0, col], run)
            sp.draw_task_combined(axes[1, col], run)
            axes[0, col].set_title(f"{scheme} ({run['name']}): image error")
            axes[1, col].set_title(f"{scheme}: task space error")
            axes[1, col].set_xlabel("iteration")
            axes[1, col].tick_params(labelleft=True)
            axes[0, col].tick_params(labelleft=True)
        fig.suptitle(f"4DOF visual servoing, {pair['scene']} scene, {pair['controller']} "
                     "controller: coupled (left) vs decoupled (right)")
        sp.save_figure(fig, path)


def figure4(pair, path):
    """The 1x2 6DOF figure: task error of the coupled (left) and decoupled (right) runs."""
    with sp.style():
        fig, axes = sp.new_figure(FIGURE4_SIZE, nrows=1, ncols=2, sharex=True, sharey=True)
        for col, scheme in enumerate(("coupled", "decoupled")):
            run = pair[scheme]
            sp.draw_task_combined(axes[0, col], run)
            axes[0, col].set_title(f"{scheme} ({run['name']}): task space error")
            axes[0, col].set_xlabel("iteration")
            axes[0, col].tick_params(labelleft=True)
        fig.suptitle(f"6DOF visual servoing, {pair['scene']} scene, {pair['controller']} "
                     "controller: conventional (left) vs weighted (right)")
        sp.save_figure(fig, path)


def read_figure2(path):
    """Reads figure2.csv into {series: {z_offset_mm: (dx, current_u, desired_u)}}, sorted by dx.

    Raises sp.RunError if the header lacks a column, a row is malformed, or there is no data.
    """
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            rows = [(reader.line_num, row) for row in reader if any(c.strip() for c in row)]
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise sp.RunError(f"{path}: cannot be read as CSV: {err}") from err
    if not rows:
        raise sp.RunError(f"{path}: empty file")
    header = [c.strip() for c in rows[0][1]]
    missing = [c for c in FIGURE2_COLUMNS if c not in header]
    if missing:
        raise sp.RunError(f"{path}: the header lacks the column(s) {', '.join(missing)}")
    index = {name: header.index(name) for name in FIGURE2_COLUMNS}
    points = {}
    for line, row in rows[1:]:
        if len(row) != len(header):
            raise sp.RunError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        series = row[index["series"]].strip()
        if series not in FIGURE2_SERIES:
            raise sp.RunError(f"{path}:{line}: series {series!r} is not one of "
                              f"{', '.join(FIGURE2_SERIES)}")
        try:
            values = [float(row[index[c]]) for c in FIGURE2_COLUMNS[1:]]
        except ValueError:
            raise sp.RunError(f"{path}:{line}: a value is not a number") from None
        points.setdefault(series, {}).setdefault(values[0], []).append(values[1:])
    if not points:
        raise sp.RunError(f"{path}: no data rows")
    data = {}
    for series, by_z in points.items():
        data[series] = {}
        for z, rows_z in sorted(by_z.items()):
            array = np.array(sorted(rows_z))
            data[series][z] = (array[:, 0], array[:, 1], array[:, 2])
    return data


def figure2(data, path):
    """Centroid u-component vs lateral error: one colour per z offset; conventional plain, weighted
    with markers; current view solid, desired view dashed. Curves that coincide for all z offsets
    (the constant lines) stay visible because earlier offsets are drawn wider underneath."""
    z_offsets = sorted({z for by_z in data.values() for z in by_z})
    colours = {z: f"C{i % 10}" for i, z in enumerate(z_offsets)}
    widths = {z: 1.3 + 0.9 * (len(z_offsets) - 1 - i) for i, z in enumerate(z_offsets)}
    looks = {"conventional": {}, "weighted": {"marker": "o", "markersize": 3}}
    with sp.style():
        fig, axes = sp.new_figure(FIGURE2_SIZE)
        ax = axes[0, 0]
        ax.axhline(0.0, color="0.5", linewidth=0.8)
        ax.axvline(0.0, color="0.5", linewidth=0.8)
        for series in FIGURE2_SERIES:
            for z, (dx, current, desired) in data.get(series, {}).items():
                for values, linestyle in ((current, "-"), (desired, "--")):
                    ax.plot(dx, values, color=colours[z], linestyle=linestyle,
                            linewidth=widths[z], **looks[series])
        handles = [Line2D([], [], color=colours[z], linewidth=2.0,
                          label=f"$\\Delta z$ = {z:g} mm") for z in z_offsets]
        handles += [Line2D([], [], color="0.2", linestyle=ls, linewidth=1.4,
                           label=f"{series}, {view}", **looks[series])
                    for series in FIGURE2_SERIES if series in data
                    for view, ls in (("current", "-"), ("desired", "--"))]
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        ax.set_xlabel(r"lateral error $\Delta x$ [mm]")
        ax.set_ylabel("centroid u-component [px]")
        ax.set_title("Conventional and weighted centroid, current and reference view (Figure 2)")
        sp.save_figure(fig, path)


# --- report -------------------------------------------------------------------------------------

def fmt(value, digits=2):
    """A number for the tables: fixed decimals, 'n/a' for None or NaN, yes/no for booleans."""
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float) and not math.isfinite(value):
        return "n/a"
    return f"{value:.{digits}f}"


def fmt_crossing(first, settled):
    """'12' when the first and settled 5 % crossings agree, else '12 (settled 15)'."""
    if first == settled:
        return fmt(first)
    return f"{fmt(first)} (settled {fmt(settled)})"


def json_ready(value):
    """value with NaN/inf floats replaced by None (JSON has no NaN), recursively."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    return value


def comparison_4dof(pair, metrics):
    """The 4DOF comparison rows: (quantity, paper coupled, run coupled, paper decoupled, run
    decoupled) as strings."""
    c, d = metrics[pair["coupled"]["name"]], metrics[pair["decoupled"]["name"]]
    paper_c, paper_d = PAPER_4DOF["coupled"], PAPER_4DOF["decoupled"]

    def row(label, key, cell):
        return (label, paper_c[key], cell(c), paper_d[key], cell(d))

    return [
        row("iterations to converge", "iterations",
            lambda m: f"{m['iterations']}" + ("" if m["converged"] else " (not converged)")),
        row("f_x image error below 5 % of initial (iteration)", "ex_below_5pct",
            lambda m: fmt_crossing(m["ex_below_5pct_first"], m["ex_below_5pct_settled"])),
        row("task x error below 5 % of initial (iteration)", "tx_below_5pct",
            lambda m: fmt_crossing(m["tx_below_5pct_first"], m["tx_below_5pct_settled"])),
        row("largest |y| (mm)", "max_abs_ty_mm", lambda m: fmt(m["max_abs_ty_mm"])),
        row("final |t| (mm)", "final_t_mm", lambda m: fmt(m["final_t_mm"])),
        row("final |θu| (deg)", "final_thetau_deg", lambda m: fmt(m["final_thetau_deg"])),
    ]


def comparison_6dof(pair, metrics):
    """The 6DOF comparison rows, same layout as comparison_4dof."""
    c, d = metrics[pair["coupled"]["name"]], metrics[pair["decoupled"]["name"]]

    def excursion(m, axis):
        e = m["translation_excursions"][axis]
        return (f"start {fmt(e['initial_mm'], 1)}, peak |.| {fmt(e['peak_abs_mm'], 1)}, "
                f"growth {fmt(e['growth_mm'], 1)}, overshoot {fmt(e['overshoot_mm'], 1)}")

    rows = [("iterations to converge", "not given",
             f"{c['iterations']}" + ("" if c["converged"] else " (not converged)"), "not given",
             f"{d['iterations']}" + ("" if d["converged"] else " (not converged)"))]
    for axis in "xyz":
        rows.append((f"{axis} error (mm)", PAPER_6DOF["coupled"][axis], excursion(c, axis),
                     PAPER_6DOF["decoupled"][axis], excursion(d, axis)))
    rows.append(("final |t| (mm) / |θu| (deg)", "not given",
                 f"{fmt(c['final_t_mm'])} / {fmt(c['final_thetau_deg'])}", "not given",
                 f"{fmt(d['final_t_mm'])} / {fmt(d['final_thetau_deg'])}"))
    return rows


def markdown_table(header, rows):
    """A GitHub markdown table (cells with '|' escaped)."""
    def line(cells):
        return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"

    return "\n".join([line(header), line(["---"] * len(header))] + [line(r) for r in rows])


RUN_TABLE_HEADER = ("run", "scene", "dof", "scheme", "controller", "converged",
                    "iterations to converge (run length if not)",
                    "stop reason", "max |ty| (mm)", "final |t| (mm)", "final |θu| (deg)",
                    "path ratio", "mean matches", "render ms", "extract ms", "match ms",
                    "verify ms", "features ms", "control ms")


def run_table_rows(runs, metrics):
    """One row per run for the first table, ordered by dof, scene, scheme, controller, name."""
    def key(run):
        config = run["config"]
        return (str(config.get("dof")), str(config.get("scene")), str(config.get("scheme")),
                str(config.get("controller")), run["name"])

    rows = []
    for run in sorted(runs, key=key):
        m, config = metrics[run["name"]], run["config"]
        rows.append([run["name"], config.get("scene"), config.get("dof"), config.get("scheme"),
                     config.get("controller"), fmt(m["converged"]), m["iterations"],
                     m["stop_reason"], fmt(m["max_abs_ty_mm"]), fmt(m["final_t_mm"]),
                     fmt(m["final_thetau_deg"]), fmt(m["path_length_ratio"], 3),
                     fmt(m["mean_matches"], 1)]
                    + [fmt(m["median_times_ms"][stage], 1) for stage in sp.STAGES])
    return rows


def write_results_md(path, runs, metrics, pairs, figures):
    """Writes results.md: the run table, the comparisons with the paper, the figures written."""
    lines = ["# siftvs results", "",
             "Generated by `scripts/paper_figures.py` from the run directories listed below "
             "(see docs/figures.md).", "", "## Runs", "",
             markdown_table(RUN_TABLE_HEADER, run_table_rows(runs, metrics)), "",
             "max |ty|: largest |ty| over log.csv; final |t|, |θu|: norms of summary.json's "
             "final_task_error; path ratio, mean matches and median stage times: summary.json.",
             "", "## Comparison with the paper", ""]
    header = ("quantity", "paper, coupled", "this run, coupled", "paper, decoupled",
              "this run, decoupled")
    for dof, rows_of, note in ((4, comparison_4dof, "Katana, start dx 20 mm, dz 40 mm, "
                                                     "dgamma 25 deg (paper, section 5, Figure 3)"),
                               (6, comparison_6dof, "free camera in simulation (paper, section 5,"
                                                    " Figure 4)")):
        pair = pairs.get(dof)
        lines += [f"### {dof}DOF", ""]
        if pair is None:
            lines += [f"No coupled/decoupled pair of {dof}DOF runs found; comparison skipped.", ""]
            continue
        lines += [f"Paper: {note}. Runs: coupled `{pair['coupled']['name']}`, decoupled "
                  f"`{pair['decoupled']['name']}` ({pair['scene']} scene, {pair['controller']} "
                  "controller).", "", markdown_table(header, rows_of(pair, metrics)), ""]
    lines += ["Crossings: the first iteration at which |error| is below 5 % of its value in the "
              "first log row; '(settled N)' when it rises above again and stays below only from "
              "iteration N. growth: max |error| minus |initial|; overshoot: largest excursion past "
              "zero to the other side.", "", "## Figures", ""]
    lines += [f"- `{name}`: {status}" for name, status in figures.items()]
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def write_results_json(path, metrics, pairs, figures):
    """Writes results.json: per-run metrics, the selected pairs with the paper's numbers, figures."""
    comparison = {}
    for dof, paper in ((4, PAPER_4DOF), (6, PAPER_6DOF)):
        pair = pairs.get(dof)
        entry = {"paper": paper}
        if pair is not None:
            entry.update({"scene": pair["scene"], "controller": pair["controller"],
                          "coupled": pair["coupled"]["name"],
                          "decoupled": pair["decoupled"]["name"]})
        comparison[f"{dof}dof"] = entry
    document = {"runs": [metrics[name] for name in sorted(metrics)], "comparison": comparison,
                "figures": figures}
    with open(path, "w", encoding="utf-8") as f:
        json.dump(json_ready(document), f, indent=2, sort_keys=True, allow_nan=False)
        f.write("\n")


# --- main ---------------------------------------------------------------------------------------

def parse_args(argv):
    """The command line."""
    parser = argparse.ArgumentParser(
        description="Draw the paper's Figures 2-4 from siftvs_servo runs and write results.md "
                    "and results.json.")
    parser.add_argument("--results", required=True, metavar="RESULTS_DIR",
                        help="directory searched recursively for run directories (log.csv + "
                             "summary.json), and holding figure2.csv if Figure 2 is wanted")
    parser.add_argument("--out", required=True, metavar="OUT_DIR",
                        help="where the figures and the report are written (created if needed)")
    parser.add_argument("--controller", choices=("auto",) + CONTROLLERS, default="auto",
                        help="controller of the runs in Figures 3 and 4 (default: auto, "
                             "one-to-one where available, else full)")
    return parser.parse_args(argv)


def main(argv=None):
    """Draws what the results allow; returns the exit status."""
    args = parse_args(argv)
    if not os.path.isdir(args.results):
        print(f"paper_figures: error: {args.results}: not a directory", file=sys.stderr)
        return 1
    runs = discover_runs(args.results)
    if not runs:
        print(f"paper_figures: error: no run directories (log.csv + summary.json) found in "
              f"{args.results}", file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    metrics = {run["name"]: sp.run_metrics(run) for run in runs}
    pairs = {4: select_pair(runs, 4, ("katana", "free"), args.controller),
             6: select_pair(runs, 6, ("free", "katana"), args.controller)}
    figures = {}
    for name, dof, draw in (("figure3_4dof.png", 4, figure3), ("figure4_6dof.png", 6, figure4)):
        if pairs[dof] is None:
            figures[name] = (f"skipped: no coupled and decoupled {dof}DOF runs with the same "
                             f"scene and controller ({args.controller})")
            warn(f"{name} {figures[name]}")
            continue
        draw(pairs[dof], os.path.join(args.out, name))
        figures[name] = (f"written from {pairs[dof]['coupled']['name']} (coupled) and "
                         f"{pairs[dof]['decoupled']['name']} (decoupled)")
    figure2_csv = os.path.join(args.results, "figure2.csv")
    if not os.path.isfile(figure2_csv):
        figures["figure2.png"] = "skipped: no figure2.csv in the results directory"
        warn(f"figure2.png {figures['figure2.png']}")
    else:
        try:
            figure2(read_figure2(figure2_csv), os.path.join(args.out, "figure2.png"))
            figures["figure2.png"] = "written from figure2.csv"
        except sp.RunError as err:
            figures["figure2.png"] = f"skipped: {err}"
            warn(f"figure2.png skipped: {err}")
    write_results_md(os.path.join(args.out, "results.md"), runs, metrics, pairs, figures)
    write_results_json(os.path.join(args.out, "results.json"), metrics, pairs, figures)
    for name, status in figures.items():
        print(f"{name}: {status}")
    print(f"results.md, results.json: {len(runs)} run(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
