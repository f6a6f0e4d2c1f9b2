#!/usr/bin/env python3
"""Writes the PNG images the OBJ tests read (run it here: python3 make_textures.py).

mtl/checker.png: 2x2 RGBA, top row red and green, bottom row blue and half-transparent
white, so a test knows every texel and which row is the top.
"""
import struct
import zlib


def png(width, height, rows):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + bytes(row) for row in rows)  # filter type 0 (none) per row
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)  # 8-bit RGBA
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


CHECKER = [
    [255, 0, 0, 255, 0, 255, 0, 255],
    [0, 0, 255, 255, 255, 255, 255, 128],
]

with open("mtl/checker.png", "wb") as f:
    f.write(png(2, 2, CHECKER))
