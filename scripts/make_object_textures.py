#!/usr/bin/env python3
"""Generates the textures of the tabletop scenes' objects (models/assets/tabletop/*.png; b_*: the second arrangement).

Each object gets its own texture, drawn from its own seed in one of several styles, so that no object's
face repeats another's (a repeated face matches the wrong object). The styles borrow the printed look of
daily-life objects, not their content:

  package   a bold band of colour, a large emblem and rows of text-like strokes (cereal and tea boxes)
  dots      scattered discs of a few sizes on one tint, with a label band (cans, jars)
  stripes   rotated bands with small shapes between them (a mug, a tin)
  cover     the default target's layered shapes in one hue family, a title of large strokes (a book)
  blotches  soft overlapping ellipses and fine speckle (a stone-like or printed-photo look)

A box or cylinder is textured by a MuJoCo cube texture cut from one image: gridsize "2 3", gridlayout
"RLUDFB", so the image is 3 faces wide and 2 high and every face shows other content. The goal object's
top face is a separate 2d texture (the scene's "target").

Only numpy and the standard library (and make_texture.py beside this file) are used.

  make_object_textures.py OUT_DIR            write every texture of the table below
  make_object_textures.py --check DIR        exit 1 unless DIR holds exactly these pixels
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_texture as mt  # noqa: E402  (the shared primitives and the PNG writer)

FACE = 256  # texels per cube face side

# name, style, seed, hue (0..1), width x height in texels
TEXTURES = (
    ("goal_top", "package", 3101, 0.02, 512, 384),
    ("goal_box", "package", 3102, 0.02, 3 * FACE, 2 * FACE),
    ("tall_box", "package", 3201, 0.58, 3 * FACE, 2 * FACE),
    ("tea_box", "stripes", 3301, 0.33, 3 * FACE, 2 * FACE),
    ("block", "blotches", 3401, 0.10, 3 * FACE, 2 * FACE),
    ("book", "cover", 3501, 0.70, 3 * FACE, 2 * FACE),
    ("can_red", "dots", 3601, 0.97, 3 * FACE, 2 * FACE),
    ("can_green", "stripes", 3701, 0.42, 3 * FACE, 2 * FACE),
    ("mug", "dots", 3801, 0.62, 3 * FACE, 2 * FACE),
    ("jar", "blotches", 3901, 0.15, 3 * FACE, 2 * FACE),
    # the second arrangement (scene_tabletop_b.xml), kept aside while the first was tuned: other seeds and hues
    ("b_goal_top", "cover", 4101, 0.52, 512, 384),
    ("b_goal_box", "cover", 4102, 0.52, 3 * FACE, 2 * FACE),
    ("b_cereal", "package", 4201, 0.12, 3 * FACE, 2 * FACE),
    ("b_can", "stripes", 4301, 0.02, 3 * FACE, 2 * FACE),
    ("b_tin", "dots", 4401, 0.30, 3 * FACE, 2 * FACE),
    ("b_mug", "blotches", 4501, 0.85, 3 * FACE, 2 * FACE),
    ("b_box", "package", 4601, 0.75, 3 * FACE, 2 * FACE),
    ("b_jar", "dots", 4701, 0.45, 3 * FACE, 2 * FACE),
    ("b_block", "stripes", 4801, 0.90, 3 * FACE, 2 * FACE),
    ("b_magazine", "blotches", 4901, 0.60, 3 * FACE, 2 * FACE),
)


def hsv(h, s, v):
    """An RGB colour in [0, 1]^3 from hue, saturation and value in [0, 1]."""
    h = (h % 1.0) * 6.0
    i = int(h) % 6
    f = h - int(h)
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    return np.array(((v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q))[i])


def tinted(rng, hue, spread=0.08):
    """A colour near \\p hue, of a luminance spread over [0.05, 1] so that neighbours contrast."""
    return hsv(hue + rng.uniform(-spread, spread), rng.uniform(0.3, 0.9), rng.uniform(0.05, 1.0))


def text_rows(img, rng, rows, height_range):
    """Rows of text-like strokes, left to right, each row of one dark or bright colour."""
    h, w, _ = img.shape
    for _ in range(rows):
        y = rng.uniform(0, h)
        height = rng.uniform(*height_range)
        x = rng.uniform(-0.2, 0.4) * w
        colour = np.full(3, 0.04) if rng.uniform() < 0.6 else np.full(3, 0.96)
        while x < w:
            glyph = height * rng.uniform(0.35, 0.8)
            bar = height * rng.uniform(0.12, 0.2)
            for _ in range(int(rng.integers(1, 4))):
                gx = x + rng.uniform(0, glyph)
                gy = y + rng.uniform(-0.3, 0.3) * height
                if rng.uniform() < 0.6:
                    mt.draw_box(img, rng, gx, gy, bar / 2, height / 2, 0.0, colour)
                else:
                    mt.draw_box(img, rng, gx, gy, glyph / 2, bar / 2, 0.0, colour)
            x += glyph * 1.3
            if rng.uniform() < 0.12:
                x += height  # a word break


def shapes(img, rng, hue, count, rmin, rmax, spread=0.08):
    """\\p count ellipses and rectangles of radii in [rmin, rmax] px, coloured near \\p hue."""
    h, w, _ = img.shape
    for _ in range(count):
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        r = np.exp(rng.uniform(np.log(rmin), np.log(rmax)))
        aspect = rng.uniform(0.3, 1.0)
        angle = rng.uniform(0, np.pi)
        colour = tinted(rng, hue, spread)
        if rng.uniform() < 0.5:
            mt.draw_ellipse(img, rng, cx, cy, r, r * aspect, angle, colour)
        else:
            mt.draw_box(img, rng, cx, cy, r, r * aspect, angle, colour)


def discs(img, rng, hue, count, rmin, rmax):
    """\\p count round dots, radii in [rmin, rmax] px, alternating dark and bright near \\p hue."""
    h, w, _ = img.shape
    for k in range(count):
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        r = rng.uniform(rmin, rmax)
        colour = hsv(hue, rng.uniform(0.2, 0.9), 0.15 if k % 2 else 0.95)
        mt.draw_ellipse(img, rng, cx, cy, r, r, 0.0, colour)


def package(img, rng, hue):
    """Bands, an emblem, text."""
    h, w, _ = img.shape
    img[:] = hsv(hue, 0.7, 0.8)
    shapes(img, rng, hue, 25, 0.08 * h, 0.3 * h, spread=0.3)
    for _ in range(4):
        y = rng.uniform(0, h)
        mt.draw_box(img, rng, w / 2, y, w, rng.uniform(0.03, 0.08) * h, rng.uniform(-0.15, 0.15), tinted(rng, hue + 0.5))
    shapes(img, rng, hue + 0.5, 220, 3, 14, spread=0.5)
    text_rows(img, rng, 14, (7, 26))


def dots(img, rng, hue):
    """Discs on one tint, a label band, text."""
    h, w, _ = img.shape
    img[:] = hsv(hue, 0.6, 0.55)
    shapes(img, rng, hue, 40, 0.05 * h, 0.18 * h, spread=0.12)
    discs(img, rng, hue, 500, 3, 12)
    mt.draw_box(img, rng, w / 2, h * rng.uniform(0.3, 0.7), w, 0.1 * h, 0.0, np.full(3, 0.92))
    text_rows(img, rng, 10, (8, 20))


def stripes(img, rng, hue):
    """Rotated bands with small shapes and strokes between them."""
    h, w, _ = img.shape
    img[:] = hsv(hue, 0.5, 0.5)
    angle = rng.uniform(-0.6, 0.6)
    for k in range(int(rng.integers(14, 22))):
        x = rng.uniform(-0.2, 1.2) * w
        mt.draw_box(img, rng, x, h / 2, rng.uniform(4, 26), 2 * h, angle, tinted(rng, hue, 0.2))
    shapes(img, rng, hue + 0.25, 400, 3, 16, spread=0.4)
    text_rows(img, rng, 8, (6, 18))


def cover(img, rng, hue):
    """The default texture's octaves in one hue family, a title."""
    h, w, _ = img.shape
    img[:] = 0.5
    n = max(h, w)
    for count, rmin, rmax in ((12, 60, 160), (60, 20, 60), (240, 7, 20), (600, 3, 7)):
        shapes(img, rng, hue, int(count * w * h / (n * n) * 2), rmin * n / 768, rmax * n / 768, spread=0.15)
    text_rows(img, rng, 3, (22, 40))
    text_rows(img, rng, 8, (6, 12))


def blotches(img, rng, hue):
    """Soft overlapping ellipses and fine speckle."""
    h, w, _ = img.shape
    img[:] = hsv(hue, 0.3, 0.6)
    for count, rmin, rmax in ((50, 30, 90), (300, 8, 30), (1500, 2, 6)):
        shapes(img, rng, hue, count, rmin, rmax, spread=0.06)
    yy, xx = np.mgrid[0:h, 0:w]
    img *= (0.85 + 0.15 * np.sin(xx / rng.uniform(9, 17) + yy / rng.uniform(11, 23)))[..., None]
    text_rows(img, rng, 3, (10, 24))


STYLES = {"package": package, "dots": dots, "stripes": stripes, "cover": cover, "blotches": blotches}


def make_object_texture(style, seed, hue, width, height):
    """One texture as a (height, width, 3) uint8 array; a pure function of its arguments."""
    # drawn on a square canvas and cropped: make_texture's primitives clip to a square image
    rng = np.random.default_rng(seed)
    side = max(width, height)
    img = np.empty((side, side, 3), dtype=np.float64)
    STYLES[style](img, rng, hue)
    return np.round(np.clip(img[:height, :width], 0.0, 1.0) * 255.0).astype(np.uint8)


def main(argv):
    """Command line: write the textures, or check a directory against them."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", help="directory to write the PNGs to, or to check with --check")
    parser.add_argument("--check", action="store_true", help="compare DIR's PNGs with fresh ones")
    args = parser.parse_args(argv)
    if not args.check:
        os.makedirs(args.dir, exist_ok=True)
    status = 0
    for name, style, seed, hue, width, height in TEXTURES:
        expected = make_object_texture(style, seed, hue, width, height)
        path = os.path.join(args.dir, name + ".png")
        if args.check:
            try:
                actual = mt.read_png_rgb(path)
            except (OSError, ValueError) as err:
                print(f"{path}: {err}", file=sys.stderr)
                status = 1
                continue
            if actual.shape != expected.shape or not np.array_equal(actual, expected):
                print(f"{path} differs from make_object_textures.py's output; regenerate it", file=sys.stderr)
                status = 1
        else:
            with open(path, "wb") as f:
                f.write(mt.png_bytes(expected))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
