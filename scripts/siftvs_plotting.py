#!/usr/bin/env python3
"""Shared helpers of the siftvs figure scripts: reading and validating servo runs, metrics, style.

A run directory is what `siftvs_servo --out DIR` writes (the formats are in docs/figures.md):

  DIR/log.csv       a header row, then one row per iteration with the columns LOG_COLUMNS
  DIR/summary.json  the outcome (converged, stop_reason, iterations, ...) and the configuration

`load_run(DIR)` reads and checks both and returns a plain dict; `run_metrics(run)` derives the
numbers the report tables show; the `draw_*` functions draw one panel each on a matplotlib Axes.
Figures are built with `new_figure` (an Agg canvas, no pyplot and so no global figure state) inside
`style()`, and written with `save_figure`, so the output does not depend on the environment.

Only numpy, matplotlib (Debian's python3-matplotlib) and the standard library are used. The module
is not meant to be run; `plot_run.py` and `paper_figures.py` import it.
"""
import csv
import json
import math
import os

import matplotlib
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator
import numpy as np

# --- formats ------------------------------------------------------------------------------------

FEATURE_COLUMNS = ("e1", "e2", "e3", "e4", "e5", "e6")
TWIST_COLUMNS = ("vx", "vy", "vz", "wx", "wy", "wz")
TRANSLATION_COLUMNS = ("tx_mm", "ty_mm", "tz_mm")
ROTATION_COLUMNS = ("rx_deg", "ry_deg", "rz_deg")
STAGES = ("render", "extract", "match", "verify", "features", "control")
TIME_COLUMNS = tuple(f"t_{stage}_ms" for stage in STAGES)

#: The columns of log.csv, in the order siftvs_servo writes them.
LOG_COLUMNS = (("iteration", "time_s", "keypoints", "matches", "inliers", "tracked", "feature_error_norm")
               + FEATURE_COLUMNS + TWIST_COLUMNS + TRANSLATION_COLUMNS + ROTATION_COLUMNS
               + TIME_COLUMNS)

#: Columns whose cells may be empty (a scheme with fewer than six feature rows leaves the rest empty).
EMPTY_ALLOWED = frozenset(FEATURE_COLUMNS)

#: The initial displacement of the paper's 4DOF experiment: tx ty tz (mm) rx ry rz (deg).
PAPER_4DOF_INITIAL = (20.0, 0.0, 40.0, 0.0, 0.0, 25.0)

#: Fraction of the initial value below which an error counts as compensated (see crossing_iteration).
CROSSING_FRACTION = 0.05

# --- style --------------------------------------------------------------------------------------

DPI = 110

#: One colour per axis: x, y, z translations and the rotations about them share it.
AXIS_COLOURS = {"x": "#1f77b4", "y": "#ff7f0e", "z": "#2ca02c"}

#: Fixed rc parameters, so figures look the same whatever the user's matplotlibrc says.
STYLE = {
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.5,
    "legend.framealpha": 0.85,
    "savefig.dpi": DPI,
    "figure.dpi": DPI,
}

_TRANSLATION_LABELS = {"tx_mm": "$x$ [mm]", "ty_mm": "$y$ [mm]", "tz_mm": "$z$ [mm]"}
_ROTATION_LABELS = {"rx_deg": r"$\alpha$ [deg]", "ry_deg": r"$\beta$ [deg]",
                    "rz_deg": r"$\gamma$ [deg]"}
_GREEK = {"alpha": r"\alpha", "beta": r"\beta", "gamma": r"\gamma"}


class RunError(Exception):
    """A run directory or results file that cannot be used; the message names the file and why."""


# --- reading ------------------------------------------------------------------------------------

def read_log(path):
    """Reads and validates a log.csv.

    Returns a dict column name -> float numpy array (NaN for the empty e1..e6 cells). Raises
    RunError when the file is missing or empty, lacks one of LOG_COLUMNS, has a row with the wrong
    number of fields, a non-numeric or (outside e1..e6) empty cell, or iterations that are not
    strictly increasing integers. Extra columns are allowed and ignored.
    """
    if not os.path.isfile(path):
        raise RunError(f"{path}: no such file")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            rows = [(reader.line_num, row) for row in reader if any(c.strip() for c in row)]
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise RunError(f"{path}: cannot be read as CSV: {err}") from err
    if not rows:
        raise RunError(f"{path}: empty file (expected the header row "
                       f"'{','.join(LOG_COLUMNS[:3])},...' and one row per iteration)")
    header = [c.strip() for c in rows[0][1]]
    missing = [c for c in LOG_COLUMNS if c not in header]
    if missing:
        raise RunError(f"{path}: the header lacks the column(s) {', '.join(missing)} "
                       f"(header read: {','.join(header)[:200]})")
    duplicated = sorted({c for c in header if header.count(c) > 1 and c in LOG_COLUMNS})
    if duplicated:
        raise RunError(f"{path}: column(s) {', '.join(duplicated)} appear more than once")
    data = rows[1:]
    if not data:
        raise RunError(f"{path}: a header but no iteration rows")
    index = {name: header.index(name) for name in LOG_COLUMNS}
    columns = {name: np.empty(len(data)) for name in LOG_COLUMNS}
    for k, (line, row) in enumerate(data):
        if len(row) != len(header):
            raise RunError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        for name, i in index.items():
            cell = row[i].strip()
            if not cell:
                if name not in EMPTY_ALLOWED:
                    raise RunError(f"{path}:{line}: empty cell in column {name}")
                value = math.nan
            else:
                try:
                    value = float(cell)
                except ValueError:
                    raise RunError(f"{path}:{line}: column {name}: {cell!r} is not a number") \
                        from None
            columns[name][k] = value
    iterations = columns["iteration"]
    if not np.all(np.isfinite(iterations)) or np.any(iterations != np.round(iterations)):
        raise RunError(f"{path}: the iteration column must hold integers")
    if np.any(np.diff(iterations) <= 0):
        bad = int(np.argmax(np.diff(iterations) <= 0)) + 1
        raise RunError(f"{path}:{data[bad][0]}: iteration {iterations[bad]:.0f} does not follow "
                       f"{iterations[bad - 1]:.0f} (iterations must increase)")
    return columns


def read_summary(path):
    """Reads a summary.json; returns the dict, or None if the file does not exist.

    Raises RunError if it is not valid JSON, not an object, or 'config' is present but not an object.
    """
    if not os.path.isfile(path):
        return None
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise RunError(f"{path}: not valid JSON: {err}") from err
    if not isinstance(summary, dict):
        raise RunError(f"{path}: expected a JSON object, got {type(summary).__name__}")
    if not isinstance(summary.get("config", {}), dict):
        raise RunError(f"{path}: 'config' must be an object")
    return summary


def load_run(run_dir, name=None):
    """Loads one run directory.

    Returns a dict with keys
      dir, name        the directory and a display name (default: its base name);
      log              column -> numpy array (read_log);
      summary          the summary.json dict ({} when the file is absent);
      has_summary      whether summary.json exists;
      config           summary['config'] with every documented key present (None if unknown);
      feature_names    list of str, summary['feature_names'] or [].
    Raises RunError (see read_log, read_summary).
    """
    log = read_log(os.path.join(run_dir, "log.csv"))
    summary = read_summary(os.path.join(run_dir, "summary.json"))
    has_summary = summary is not None
    summary = summary or {}
    config = {key: None for key in ("scene", "dof", "scheme", "controller", "initial", "gain",
                                     "width", "height")}
    config.update(summary.get("config", {}))
    if isinstance(config["dof"], str) and config["dof"].strip().isdigit():
        config["dof"] = int(config["dof"])  # tolerate "4" for 4
    names = summary.get("feature_names") or []
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise RunError(f"{os.path.join(run_dir, 'summary.json')}: 'feature_names' must be a list "
                       "of strings")
    return {
        "dir": run_dir,
        "name": name or os.path.basename(os.path.normpath(run_dir)),
        "log": log,
        "summary": summary,
        "has_summary": has_summary,
        "config": config,
        "feature_names": names,
    }


def parse_initial(value):
    """Parses a config 'initial' into a tuple of six floats (tx ty tz mm, rx ry rz deg), or None.

    summary.json writes a list [tx, ty, tz, rx, ry, rz]; runs logged before that wrote the string
    "tx ty tz rx ry rz", which is read too.
    """
    items = value if isinstance(value, (list, tuple)) else str(value).split()
    try:
        values = tuple(float(v) for v in items)
    except (TypeError, ValueError):
        return None
    return values if len(values) == 6 else None


# --- derived quantities -------------------------------------------------------------------------

def feature_series(run):
    """The feature error series to plot: a list of (column, label) pairs.

    The columns e1..e6 that hold at least one value, labelled with summary['feature_names'] where
    given; the 'points' scheme (or a log with every e-cell empty) gives [('feature_error_norm', ..)].
    """
    log = run["log"]
    if run["config"].get("scheme") != "points":
        names = run["feature_names"]
        present = [c for c in FEATURE_COLUMNS if np.any(np.isfinite(log[c]))]
        if present:
            return [(c, names[FEATURE_COLUMNS.index(c)]
                     if FEATURE_COLUMNS.index(c) < len(names) else c) for c in present]
    return [("feature_error_norm", "feature_error_norm")]


def feature_column(run, axis):
    """The log column of the feature for the translation along axis ('x' or 'y'), or None.

    It is found by name in summary['feature_names'] ('f_x', 'fx', 'x', ...); without names, the
    first two columns are taken to be f_x and f_y, as in every scheme of the paper. None for 'points'.
    """
    if run["config"].get("scheme") == "points":
        return None
    names = [n.lower().replace("_", "").replace(" ", "") for n in run["feature_names"]]
    for candidate in (f"f{axis}", axis, f"{axis}g", f"f{axis}g"):
        if candidate in names and names.index(candidate) < len(FEATURE_COLUMNS):
            column = FEATURE_COLUMNS[names.index(candidate)]
            return column if np.any(np.isfinite(run["log"][column])) else None
    if names:
        return None
    column = FEATURE_COLUMNS["xy".index(axis)]
    return column if np.any(np.isfinite(run["log"][column])) else None


def crossing_iteration(iterations, values, fraction=CROSSING_FRACTION, settled=False):
    """The first iteration at which |value| is strictly below fraction * |initial value|.

    iterations and values are equal-length sequences, the initial value being values[0]. With
    settled=True, the first iteration from which |value| stays below the threshold until the end of
    the log. Returns an int, or None when the initial value is zero or not finite, or the error
    never gets (or stays) below the threshold. NaN values count as not below.
    """
    values = np.abs(np.asarray(values, dtype=float))
    if values.size == 0 or not np.isfinite(values[0]) or values[0] == 0.0:
        return None
    with np.errstate(invalid="ignore"):
        below = values < fraction * values[0]
    if settled:
        above = np.nonzero(~below)[0]
        k = 0 if above.size == 0 else int(above[-1]) + 1
        return int(iterations[k]) if k < len(values) else None
    hits = np.nonzero(below)[0]
    return int(iterations[hits[0]]) if hits.size else None


def convergence_iteration(run):
    """The iteration at which the run converged (its last logged iteration), or None."""
    if run["summary"].get("converged") is True:
        return int(run["log"]["iteration"][-1])
    return None


def _norm3(value):
    """Euclidean norm of a 3-list from the summary, or None if it is not three numbers."""
    try:
        vector = [float(v) for v in value]
    except (TypeError, ValueError):
        return None
    return math.sqrt(sum(v * v for v in vector)) if len(vector) == 3 else None


def _float_or_none(value):
    """float(value), or None for a missing or non-numeric value."""
    try:
        result = float(value)
    except (TypeError, ValueError):
        return None
    return result if math.isfinite(result) else None


def translation_excursions(run):
    """Per translation axis: initial, peak |t|, growth and overshoot (mm), from the log.

    growth = max|t| - |t0| (how far the error first grows beyond its start; 0 if it never does);
    overshoot = the largest excursion past zero to the side opposite t0 (None when t0 = 0).
    """
    result = {}
    for axis, column in zip("xyz", TRANSLATION_COLUMNS):
        t = run["log"][column]
        t0 = float(t[0])
        peak = float(np.max(np.abs(t)))
        overshoot = None
        if t0 != 0.0:
            overshoot = max(0.0, float(np.max(-math.copysign(1.0, t0) * t)))
        result[axis] = {"initial_mm": t0, "peak_abs_mm": peak, "growth_mm": peak - abs(t0),
                        "overshoot_mm": overshoot}
    return result


def _is_count(value):
    """True for a non-negative int that is not a bool."""
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def run_metrics(run):
    """The numbers the report shows for one run, as a JSON-ready dict.

    From summary.json: converged, stop_reason, iterations (iterations_to_converge of a converged
    run, else the iterations run), path_length_ratio, mean_matches,
    median_times_ms, final |t| and |theta u| (from final_task_error; the last log row if absent).
    From log.csv: max |ty|, the 5 % crossings of the f_x feature error and of tx (first and settled,
    see crossing_iteration), and the translation excursions.
    """
    log, summary = run["log"], run["summary"]
    iterations = log["iteration"]
    final = summary.get("final_task_error") or {}
    final_t = _norm3(final.get("t_mm"))
    if final_t is None:
        final_t = float(np.linalg.norm([log[c][-1] for c in TRANSLATION_COLUMNS]))
    final_r = _norm3(final.get("thetau_deg"))
    if final_r is None:
        final_r = float(np.linalg.norm([log[c][-1] for c in ROTATION_COLUMNS]))
    medians = summary.get("median_times_ms")
    if not isinstance(medians, dict):
        medians = {}
    median_times = {}
    for stage, column in zip(STAGES, TIME_COLUMNS):
        value = _float_or_none(medians.get(stage))
        median_times[stage] = value if value is not None else float(np.median(log[column]))
    mean_matches = _float_or_none(summary.get("mean_matches"))
    if mean_matches is None:
        mean_matches = float(np.mean(log["matches"]))
    # iterations to converge (to 0.5 mm / 0.5 deg, from the ground truth) when the run converged,
    # else the iterations it ran
    iteration_count = summary.get("iterations_to_converge")
    if summary.get("converged") is not True or not _is_count(iteration_count):
        iteration_count = summary.get("iterations")
    if not _is_count(iteration_count):
        iteration_count = len(iterations)
    ex_column = feature_column(run, "x")
    ex = log[ex_column] if ex_column else None
    return {
        "name": run["name"],
        "config": dict(run["config"]),
        "converged": summary.get("converged") is True,
        "stop_reason": str(summary.get("stop_reason", "unknown")),
        "iterations": iteration_count,
        "max_abs_ty_mm": float(np.max(np.abs(log["ty_mm"]))),
        "final_t_mm": final_t,
        "final_thetau_deg": final_r,
        "path_length_ratio": _float_or_none(summary.get("path_length_ratio")),
        "mean_matches": mean_matches,
        "median_times_ms": median_times,
        "ex_column": ex_column,
        "ex_below_5pct_first": None if ex is None else crossing_iteration(iterations, ex),
        "ex_below_5pct_settled": None if ex is None else crossing_iteration(iterations, ex,
                                                                            settled=True),
        "tx_below_5pct_first": crossing_iteration(iterations, log["tx_mm"]),
        "tx_below_5pct_settled": crossing_iteration(iterations, log["tx_mm"], settled=True),
        "translation_excursions": translation_excursions(run),
    }


def describe_config(config):
    """'katana, 4DOF, decoupled, one-to-one' from a run config (unknown fields shown as '?')."""
    dof = config.get("dof")
    return ", ".join([str(config.get("scene") or "?"), f"{dof}DOF" if dof else "?DOF",
                      str(config.get("scheme") or "?"), str(config.get("controller") or "?")])


def run_title(run):
    """A figure title: the configuration, then the outcome and the stop reason."""
    summary = run["summary"]
    if not run["has_summary"]:
        outcome = "no summary.json"
    else:
        outcome = "converged" if summary.get("converged") is True else "not converged"
        reason = str(summary.get("stop_reason", "unknown"))
        if reason != outcome:
            outcome += f", stop reason: {reason}"
    return f"{run['name']}: {describe_config(run['config'])}; {outcome}"


# --- drawing ------------------------------------------------------------------------------------

def style():
    """A context manager applying STYLE; build and save every figure inside it."""
    return matplotlib.rc_context(STYLE)


def new_figure(size, nrows=1, ncols=1, sharex=False, sharey=False):
    """A Figure on an Agg canvas with a grid of Axes (always a 2-D array) and constrained layout."""
    fig = Figure(figsize=size, dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, sharex=sharex, sharey=sharey, squeeze=False)
    return fig, axes


def save_figure(fig, path):
    """Writes fig as PNG without the (version-dependent) Software metadata."""
    fig.savefig(path, dpi=DPI, format="png", metadata={"Software": None})


def feature_label(name):
    """Mathtext for the paper's feature names ('f_gamma' -> f with the subscript 'gamma'); others unchanged."""
    if name.startswith("f_"):
        sub = name[2:]
        if sub in ("x", "y", "z"):
            return f"$f_{sub}$"
        if sub in _GREEK:
            # spelled out: at legend size mathtext's italic gamma reads like a y
            return f"$f_{{\\mathrm{{{sub}}}}}$"
    return name


def _feature_style(label, position):
    """(colour, linestyle) for a feature: f_x/f_alpha blue, f_y/f_beta orange, f_z/f_gamma green;
    translational features solid, rotational dashed. Unknown names by position, e1..e3 solid."""
    key = label.lower()
    for axis, rotation in (("x", "alpha"), ("y", "beta"), ("z", "gamma")):
        if rotation in key:
            return AXIS_COLOURS[axis], "--"
    for axis in "xyz":
        if key in (f"f_{axis}", f"f{axis}", axis):
            return AXIS_COLOURS[axis], "-"
    return AXIS_COLOURS["xyz"[position % 3]], "-" if position < 3 else "--"


def mark_convergence(ax, run):
    """A dotted vertical line at the convergence iteration (nothing if the run did not converge);
    also makes the iteration axis show integers only."""
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    k = convergence_iteration(run)
    if k is not None:
        ax.axvline(k, color="0.35", linestyle=":", linewidth=1.2, label=f"converged (it. {k})")


def draw_image_error(ax, run, legend=True):
    """The feature error components vs iteration (feature_error_norm for the points scheme)."""
    log = run["log"]
    series = feature_series(run)
    for position, (column, name) in enumerate(series):
        if column == "feature_error_norm":
            ax.plot(log["iteration"], log[column], color="0.15", label="‖s − s*‖")
            ax.set_ylabel("image error norm ‖s − s*‖")
            continue
        colour, linestyle = _feature_style(name, position)
        ax.plot(log["iteration"], log[column], color=colour, linestyle=linestyle,
                label=feature_label(name))
    ax.axhline(0.0, color="0.5", linewidth=0.8)
    mark_convergence(ax, run)
    if not ax.get_ylabel():
        ax.set_ylabel("image error s − s*")
    if legend:
        ax.legend(loc="best", ncol=2)


def draw_task_translation(ax, run, legend=True):
    """tx, ty, tz (mm) vs iteration."""
    log = run["log"]
    for axis, column in zip("xyz", TRANSLATION_COLUMNS):
        ax.plot(log["iteration"], log[column], color=AXIS_COLOURS[axis],
                label=_TRANSLATION_LABELS[column])
    ax.axhline(0.0, color="0.5", linewidth=0.8)
    mark_convergence(ax, run)
    ax.set_ylabel("translation error [mm]")
    if legend:
        ax.legend(loc="best")


def draw_task_rotation(ax, run, legend=True):
    """The theta-u rotation error rx, ry, rz (deg) vs iteration."""
    log = run["log"]
    for axis, column in zip("xyz", ROTATION_COLUMNS):
        ax.plot(log["iteration"], log[column], color=AXIS_COLOURS[axis], linestyle="--",
                label=_ROTATION_LABELS[column])
    ax.axhline(0.0, color="0.5", linewidth=0.8)
    mark_convergence(ax, run)
    ax.set_ylabel("rotation error [deg]")
    if legend:
        ax.legend(loc="best")


def draw_task_combined(ax, run, legend=True):
    """Translation (mm, solid) and rotation (deg, dashed) errors on one axis, like the paper.

    A 4DOF run shows x, y, z and gamma (alpha, beta stay zero); a 6DOF run all six.
    """
    log = run["log"]
    rotations = ROTATION_COLUMNS if run["config"].get("dof") != 4 else ("rz_deg",)
    for axis, column in zip("xyz", TRANSLATION_COLUMNS):
        ax.plot(log["iteration"], log[column], color=AXIS_COLOURS[axis],
                label=_TRANSLATION_LABELS[column])
    for column in rotations:
        axis = "xyz"[ROTATION_COLUMNS.index(column)]
        ax.plot(log["iteration"], log[column], color=AXIS_COLOURS[axis], linestyle="--",
                label=_ROTATION_LABELS[column])
    ax.axhline(0.0, color="0.5", linewidth=0.8)
    mark_convergence(ax, run)
    ax.set_ylabel("task space error [mm, deg]")
    if legend:
        ax.legend(loc="best", ncol=2)
