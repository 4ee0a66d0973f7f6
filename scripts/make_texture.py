#!/usr/bin/env python3
"""Generates the default SIFT target texture of the siftvs simulator (models/assets/target_texture.png).

The image is drawn from a fixed seed, so it is the same on every run and every machine: filled
ellipses, rectangles, rotated bars, dots and short "text-like" stroke clusters, layered from large to
small over five octaves, in colours of widely spread luminance. This gives blob and corner responses
at every scale SIFT looks at, with no repetition (a repeated pattern makes matches ambiguous).

Only numpy and the standard library are used; the PNG is written by hand (8-bit RGB, filter 0) so no
imaging library is needed.

  make_texture.py [--size N] [--seed S] OUT.png     write the texture
  make_texture.py --check FILE.png                  exit 1 unless FILE holds exactly these pixels
"""
import argparse
import struct
import sys
import zlib

import numpy as np

DEFAULT_SIZE = 1024
DEFAULT_SEED = 20240611


def random_colour(rng):
    """A colour whose luminance is spread over [0, 1], so neighbouring shapes contrast."""
    lum = rng.uniform(0.0, 1.0)
    tint = rng.uniform(-0.25, 0.25, size=3)
    return np.clip(lum + tint, 0.0, 1.0)


def draw_ellipse(img, rng, cx, cy, rx, ry, angle, colour):
    """Fills a rotated ellipse, touching only its bounding box."""
    n = img.shape[0]
    r = max(rx, ry)
    x0, x1 = int(max(cx - r - 1, 0)), int(min(cx + r + 2, n))
    y0, y1 = int(max(cy - r - 1, 0)), int(min(cy + r + 2, n))
    if x0 >= x1 or y0 >= y1:
        return
    yy, xx = np.mgrid[y0:y1, x0:x1]
    dx, dy = xx + 0.5 - cx, yy + 0.5 - cy
    c, s = np.cos(angle), np.sin(angle)
    u, v = (c * dx + s * dy) / rx, (-s * dx + c * dy) / ry
    mask = u * u + v * v <= 1.0
    img[y0:y1, x0:x1][mask] = colour


def draw_box(img, rng, cx, cy, hx, hy, angle, colour):
    """Fills a rotated rectangle (half-sizes hx, hy), touching only its bounding box."""
    n = img.shape[0]
    r = np.hypot(hx, hy)
    x0, x1 = int(max(cx - r - 1, 0)), int(min(cx + r + 2, n))
    y0, y1 = int(max(cy - r - 1, 0)), int(min(cy + r + 2, n))
    if x0 >= x1 or y0 >= y1:
        return
    yy, xx = np.mgrid[y0:y1, x0:x1]
    dx, dy = xx + 0.5 - cx, yy + 0.5 - cy
    c, s = np.cos(angle), np.sin(angle)
    u, v = c * dx + s * dy, -s * dx + c * dy
    mask = (np.abs(u) <= hx) & (np.abs(v) <= hy)
    img[y0:y1, x0:x1][mask] = colour


def draw_shapes(img, rng, count, rmin, rmax):
    """One octave: `count` random ellipses and rectangles with radii in [rmin, rmax] pixels."""
    n = img.shape[0]
    for _ in range(count):
        cx, cy = rng.uniform(0, n, size=2)
        r = np.exp(rng.uniform(np.log(rmin), np.log(rmax)))
        aspect = rng.uniform(0.3, 1.0)
        angle = rng.uniform(0, np.pi)
        colour = random_colour(rng)
        if rng.uniform() < 0.5:
            draw_ellipse(img, rng, cx, cy, r, r * aspect, angle, colour)
        else:
            draw_box(img, rng, cx, cy, r, r * aspect, angle, colour)


def draw_strokes(img, rng, clusters):
    """Text-like clusters: rows of short bars and hooks of one dark or bright colour."""
    n = img.shape[0]
    for _ in range(clusters):
        cx, cy = rng.uniform(0, n, size=2)
        height = rng.uniform(6, 22)
        width = height * rng.uniform(0.12, 0.22)
        angle = rng.uniform(-0.4, 0.4) + (np.pi / 2 if rng.uniform() < 0.3 else 0.0)
        colour = np.full(3, 0.05) if rng.uniform() < 0.6 else np.full(3, 0.95)
        c, s = np.cos(angle), np.sin(angle)
        x = 0.0
        for _ in range(int(rng.integers(3, 9))):
            glyph_w = height * rng.uniform(0.35, 0.8)
            for _ in range(int(rng.integers(1, 4))):
                gx = x + rng.uniform(0, glyph_w)
                gy = rng.uniform(-0.3, 0.3) * height
                vertical = rng.uniform() < 0.6
                hx, hy = (width / 2, height / 2) if vertical else (glyph_w / 2, width / 2)
                px, py = cx + c * gx - s * gy, cy + s * gx + c * gy
                draw_box(img, rng, px, py, hx, hy, angle, colour)
            x += glyph_w * 1.3


def make_texture(size=DEFAULT_SIZE, seed=DEFAULT_SEED):
    """The texture as an (size, size, 3) uint8 array; a pure function of size and seed."""
    rng = np.random.default_rng(seed)
    img = np.empty((size, size, 3), dtype=np.float64)
    img[:] = 0.5
    scale = size / 1024.0
    # Octaves from large to small: later, smaller shapes break up the large ones' interiors so
    # that no flat area is bigger than a few tens of texels.
    for count, rmin, rmax in ((70, 110, 300), (180, 36, 110), (450, 12, 36),
                              (900, 5, 12), (1200, 2.5, 5)):
        draw_shapes(img, rng, count, rmin * scale, rmax * scale)
    draw_strokes(img, rng, int(220 * scale * scale))
    return np.round(img * 255.0).astype(np.uint8)


def png_bytes(rgb):
    """Encodes an (h, w, 3) uint8 array as an 8-bit RGB PNG (filter 0 on every row)."""
    h, w, _ = rgb.shape
    raw = np.zeros((h, 1 + 3 * w), dtype=np.uint8)
    raw[:, 1:] = rgb.reshape(h, 3 * w)

    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(raw.tobytes(), 9)) + chunk(b"IEND", b""))


def read_png_rgb(path):
    """Decodes an 8-bit RGB, non-interlaced PNG written with filter 0 (what png_bytes writes)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        length, tag = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if tag == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype != 2 or interlace != 0:
                raise ValueError("only 8-bit RGB non-interlaced PNGs are supported")
        elif tag == b"IDAT":
            idat += body
        pos += 12 + length
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(h, 1 + 3 * w)
    if np.any(raw[:, 0] != 0):
        raise ValueError("rows use PNG filters other than 0")
    return raw[:, 1:].reshape(h, w, 3)


def main(argv):
    """Command line: write the texture, or check a file against it."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("file", help="PNG to write, or to check with --check")
    parser.add_argument("--size", type=int, default=DEFAULT_SIZE, help="side in pixels")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED, help="random seed")
    parser.add_argument("--check", action="store_true", help="compare FILE with a fresh texture")
    args = parser.parse_args(argv)
    expected = make_texture(args.size, args.seed)
    if args.check:
        try:
            actual = read_png_rgb(args.file)
        except (OSError, ValueError) as err:
            print(f"{args.file}: {err}", file=sys.stderr)
            return 1
        if actual.shape != expected.shape or not np.array_equal(actual, expected):
            print(f"{args.file} differs from make_texture.py's output; regenerate it", file=sys.stderr)
            return 1
        return 0
    with open(args.file, "wb") as f:
        f.write(png_bytes(expected))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
