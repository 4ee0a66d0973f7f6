#!/usr/bin/env python3
"""The robustness table (docs/robustness.md) from the siftvs_benchmark outputs of run_robustness.sh.

Usage: robustness_table.py --results DIR --out FILE.md
Each subdirectory of DIR holding a results.json is one configuration; its name says which
perturbation at which strength (see run_robustness.sh). Per method: strict success rate with its
Wilson 95 % interval, median iterations to converge, median final translation (mm) and rotation
(deg) over successes. The target runs (target_*, large) follow in a second table, each method
with why its runs stopped and, against the method it is paired with, the starts only one of them
solves. Only the standard library is used.
"""
import argparse
import json
import os
import sys

#: configuration name prefix -> (what, unit of the strength)
PERTURBATIONS = [
    ("none", "none", ""),
    ("image_noise_", "image noise", "grey levels (std)"),
    ("blur_", "blur", "px (std)"),
    ("light_", "light change", "intensity x, azimuth deg"),
    ("intrinsics_", "intrinsics off", "%"),
    ("distortion_", "lens distortion", "k1"),
    ("depth_error_", "Z* off", "%"),
    ("occluder_", "moving occluder", "fraction of the width"),
    ("wrong_matches_", "wrong matches", "fraction"),
    ("hand_eye_", "hand-eye error (Katana 4DOF)", "mm / deg"),
    ("objects_", "non-flat scene", ""),
]
METHODS = ["decoupled:full", "decoupled:one-to-one", "points"]


def from_protocol(name, protocol):
    """The strength of a light change or a hand-eye error as the run's protocol.json recorded it, or None."""
    perturbations = (protocol or {}).get("perturbations", {})
    if name.startswith("light_") and "light_intensity" in perturbations:
        return f"intensity ×{perturbations['light_intensity']:g}, azimuth {perturbations['light_azimuth_deg']:g}°"
    if name.startswith("hand_eye_") and len(perturbations.get("hand_eye", [])) == 6:
        t, r = perturbations["hand_eye"][:3], perturbations["hand_eye"][3:]
        if not any(t) and not any(r):
            return "none (the Katana's own baseline)"
        return ", ".join(f"{v:g}" for v in t) + " mm / " + ", ".join(f"{v:g}" for v in r) + "°"
    return None


def describe(name, protocol=None):
    """(perturbation, strength) of a configuration name (light and hand-eye strengths from its protocol)."""
    for prefix, what, unit in PERTURBATIONS:
        if name.startswith(prefix) and from_protocol(name, protocol) is not None:
            return what, from_protocol(name, protocol)
        if name == prefix or name.startswith(prefix):
            if name == prefix:
                return what, "-"
            flags = {"scale": "--depth scale", "robust": "--robust", "plane": "--depth plane",
                     "spread": "--depth-feature spread", "meanscale": "--depth-feature scale"}
            tokens = name[len(prefix):].split("_")
            values = " ".join(t.replace("free6", "6DOF free camera") for t in tokens if t not in flags)
            options = ", ".join(flags[t] for t in tokens if t in flags)
            strength = f"{values} {unit}".strip() + (f" ({options})" if options else "")
            return what, strength
    return name, ""


def natural(name):
    """Sort key that orders the numbers in a name by magnitude: image_noise_2 before image_noise_10."""
    key = []
    for token in name.split("_"):
        try:
            key.append((0, abs(float(token)), ""))  # strength grows with |k1| for the distortion too
        except ValueError:
            key.append((1, 0.0, token))
    return key


def cell(m):
    """'38/40 = 0.95 [0.83, 0.99], 54 it, 0.09 mm / 0.03°'."""
    if m is None:
        return "–"
    lo, hi = m["strict_ci95"]
    text = f"{m['strict_successes']}/{m['n']} = {m['strict_rate']:.2f} [{lo:.2f}, {hi:.2f}]"
    if m["strict_successes"]:
        text += (f", {m['median_iterations']:.0f} it, {m['median_final_t_mm']:.2f} mm / "
                 f"{m['median_final_r_deg']:.2f}°")
    return text


def stops(m):
    """'settled 148, iteration limit 2': why the runs ended, most frequent first."""
    reasons = sorted(m.get("stop_reasons", {}).items(), key=lambda kv: (-kv[1], kv[0]))
    return ", ".join(f"{reason} {count}" for reason, count in reasons) or "–"


def paired(m, key):
    """The start indices of a paired comparison ('none' if empty), with the method it is paired with."""
    if m.get("paired_with") is None:
        return "–"
    starts = m.get(key, [])
    listed = ", ".join(str(s) for s in starts) if starts else "none"
    return f"{listed} (vs {m['paired_with']})"


def main(argv=None):
    parser = argparse.ArgumentParser(description="The robustness table from run_robustness.sh's outputs")
    parser.add_argument("--results", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    rows, targets = [], []
    for name in sorted(os.listdir(args.results)):
        path = os.path.join(args.results, name, "results.json")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            results = json.load(f)
        methods = results["methods"]
        if name.startswith("target_") or name == "large":
            targets.append((name, methods))
            continue
        what, strength = describe(name, results.get("protocol"))
        order = next(i for i, (p, _, _) in enumerate(PERTURBATIONS + [(name, "", "")]) if name.startswith(p))
        rows.append((order, name, what, strength, methods))
    if not rows and not targets:
        print(f"robustness_table.py: no results.json under {args.results}", file=sys.stderr)
        return 1
    rows.sort(key=lambda r: (r[0], natural(r[1])))
    lines = ["| perturbation | strength | " + " | ".join(METHODS) + " |",
             "|---|---|" + "---|" * len(METHODS)]
    for _, _, what, strength, methods in rows:
        lines.append(f"| {what} | {strength} | " + " | ".join(cell(methods.get(m)) for m in METHODS) + " |")
    if targets:
        lines += ["", "| target run | method | strict success, median iterations, residuals | stops | "
                  "starts only this method solves | starts only the paired method solves |",
                  "|---|---|---|---|---|---|"]
    for name, methods in targets:
        for m, summary in methods.items():
            lines.append(f"| {name} | {m} | {cell(summary)} | {stops(summary)} | "
                         f"{paired(summary, 'solved_only_by_this')} | {paired(summary, 'solved_only_by_reference')} |")
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
