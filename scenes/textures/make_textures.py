#!/usr/bin/env python3
"""Generates the demo scene's textures (deterministic; no downloaded assets).

Run from anywhere:  python3 scenes/textures/make_textures.py
Writes floor.png and crate.png next to this script. Uses only the Python standard library.
"""
import math
import os
import struct
import zlib


def write_png(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b, a) bytes, y = 0 is the top row."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter type: none
        for x in range(width):
            rows.extend(pixel(x, y))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)  # 8-bit RGBA
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
           chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def clamp_byte(v):
    return max(0, min(255, int(round(v))))


def floor_pixel(x, y, size=128):
    """Two-by-two checker tiles with grout lines and a soft bevel, so it reads well when repeated."""
    tile = size // 2
    tx, ty = x // tile, y // tile
    u, v = (x % tile) / (tile - 1), (y % tile) / (tile - 1)
    light = (tx + ty) % 2 == 0
    base = (222, 214, 196) if light else (70, 82, 104)
    # Bevel: brighter towards the top-left edge of each tile, darker towards the bottom-right.
    shade = 1.0 + 0.10 * (0.5 - u) + 0.10 * (0.5 - v)
    # A faint diagonal grain so flat areas do not look synthetic.
    grain = 1.0 + 0.025 * math.sin((x * 0.9 + y * 0.35)) * math.sin(y * 0.21)
    grout = min(x % tile, y % tile, tile - 1 - x % tile, tile - 1 - y % tile) < 2
    if grout:
        return bytes((40, 40, 46, 255))
    return bytes(clamp_byte(c * shade * grain) for c in base) + b"\xff"


def crate_pixel(x, y, size=64):
    """A wooden crate face: planks, a frame and one diagonal brace."""
    frame = min(x, y, size - 1 - x, size - 1 - y) < 6
    brace = abs(x - (size - 1 - y)) < 5
    plank_line = (y % 16) == 0
    wood = (176, 120, 62)
    grain = 0.85 + 0.15 * math.sin(x * 0.6 + 3.0 * math.sin(y * 0.3))
    if frame or brace:
        wood, grain = (140, 92, 44), grain * 1.05
    elif plank_line:
        grain *= 0.55
    return bytes(clamp_byte(c * grain) for c in wood) + b"\xff"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    write_png(os.path.join(here, "floor.png"), 128, 128, floor_pixel)
    write_png(os.path.join(here, "crate.png"), 64, 64, crate_pixel)
    print("wrote", os.path.join(here, "floor.png"), "and", os.path.join(here, "crate.png"))


if __name__ == "__main__":
    main()
