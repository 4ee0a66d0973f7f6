#!/usr/bin/env python3
"""Writes the fuzz targets' seed inputs into DIR/<target>/: valid inputs for the parsers (a start
file, tiny PNG, JPEG and PPM images) and a few byte strings for the targets that decode bytes themselves.
Generated rather than committed, so the repository holds no binary files."""
import os
import struct
import sys
import zlib


def png(width, height, channels):
    """A valid PNG of width x height, grey (1 channel) or RGB (3), with a gradient."""
    colour_type = {1: 0, 3: 2}[channels]
    rows = b"".join(
        b"\x00" + bytes(((x * 37 + y * 11 + c * 90) & 0xFF) for x in range(width) for c in range(channels))
        for y in range(height))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


def ppm(width, height):
    """A binary PPM (P6) of width x height."""
    pixels = bytes((x * 20 + y * 7) & 0xFF for y in range(height) for x in range(width) for _ in range(3))
    return b"P6\n%d %d\n255\n" % (width, height) + pixels


def jpeg():
    """A valid 8x8 grey baseline JPEG, all DCT coefficients zero: one-code Huffman tables (DC
    category 0, AC end of block) and two code bits in the scan."""
    def segment(marker, body):
        return b"\xff" + bytes([marker]) + struct.pack(">H", len(body) + 2) + body

    one_code = bytes([1] + [0] * 15) + b"\x00"
    return (b"\xff\xd8" + segment(0xE0, b"JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00") +
            segment(0xDB, b"\x00" + bytes([1] * 64)) + segment(0xC0, b"\x08\x00\x08\x00\x08\x01\x01\x11\x00") +
            segment(0xC4, b"\x00" + one_code) + segment(0xC4, b"\x10" + one_code) +
            segment(0xDA, b"\x01\x01\x00\x00\x3f\x00") + b"\x3f\xff\xd9")


SEEDS = {
    "fuzz_starts_file": {
        "header.csv": b"dx dy dz rx ry rz\n10 -5 20 3 -2 90\n# comment\n\n0,0,0,0,0,0\n",
        "blanks.csv": b"  1.5   2 3 4 5 6  \n-60 60 -60 20 -20 180\n",
        "bad.csv": b"1 2 3 4 5\nnan 1 2 3 4 5\n1e400 0 0 0 0 0\n",
    },
    "fuzz_texture": {
        "grey.png": png(5, 4, 1),
        "rgb.png": png(7, 3, 3),
        "tiny.ppm": ppm(4, 4),
        "truncated.png": png(6, 6, 3)[:40],
        "grey.jpg": jpeg(),
    },
    "fuzz_memory_json": {
        "one_view.json": b'{"format": "siftvs-visual-memory", "version": 1, '
                         b'"camera": {"px": 100.0, "py": 100.0, "u0": 47.5, "v0": 35.5}, "image_size": [96, 72], '
                         b'"goal": 0, "views": [{"image": "view_000.png", "desired_depth_m": 0.6, "wMc": null, '
                         b'"plane": [0.0, 0.0, 1.6666]}], "links": []}',
        "two_views.json": b'{"format": "siftvs-visual-memory", "version": 1, '
                          b'"camera": {"px": 100.0, "py": 100.0, "u0": 47.5, "v0": 35.5}, "image_size": [96, 72], '
                          b'"goal": 1, "views": [{"image": "view_000.png", "desired_depth_m": 0.6, '
                          b'"wMc": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}, {"image": "view_000.png", '
                          b'"desired_depth_m": 0.7}], "links": [{"a": 0, "b": 1, "matches": 40, "inlier_ratio": 0.5}]}',
        "bad_numbers.json": b'{"format": "siftvs-visual-memory", "version": 1.5, "goal": -3, "image_size": [1e12, -1]}',
    },
    "fuzz_moment_servo": {
        "zeros": bytes(64),
        "ramp": bytes(range(256)) * 4,
        "sixdof": b"\x03\x00" + bytes((i * 53 + 7) & 0xFF for i in range(1500)),
    },
    "fuzz_features": {
        "zeros": bytes(64),
        "ramp": bytes(range(256)) * 4,
        "distortion": b"\x02" + bytes((i * 29 + 3) & 0xFF for i in range(1200)),
    },
}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_seeds.py DIR")
    for target, files in SEEDS.items():
        directory = os.path.join(sys.argv[1], target)
        os.makedirs(directory, exist_ok=True)
        for name, data in files.items():
            with open(os.path.join(directory, name), "wb") as f:
                f.write(data)


if __name__ == "__main__":
    main()
