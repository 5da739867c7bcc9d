"""Small PNG images drawn with numpy alone, so that a build needs no image library (the FMUs' model.png icons).

    canvas = Canvas(128)                                   # white, RGBA
    canvas.stroke(points, radius, (200, 60, 60, 255))     # a polyline of round-capped segments
    canvas.disc(centre, radius, (60, 120, 170, 255))
    canvas.png()                                          # the PNG bytes; encode(rgba) for any RGBA array

Pixel coordinates: x to the right, y down, pixel (i, j) covering [j, j + 1) x [i, i + 1).  Deterministic: the same
drawing gives the same bytes.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np


def encode(rgba: np.ndarray) -> bytes:
    """An RGBA uint8 image (h, w, 4) as PNG bytes (8 bits per channel, no filter, zlib level 9)."""
    h, w, _ = rgba.shape
    raw = b"".join(b"\x00" + rgba[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
        + chunk(b"IDAT", zlib.compress(raw, 9))
        + chunk(b"IEND", b"")
    )


class Canvas:
    """A square RGBA image of size x size pixels to draw on, filled with background."""

    def __init__(self, size: int, background=(255, 255, 255, 255)):
        self.size = size
        self.y, self.x = np.mgrid[0:size, 0:size] + 0.5  # pixel centres
        self.image = np.zeros((size, size, 4), np.uint8)
        self.image[...] = background

    def stroke(self, points: np.ndarray, radius: float, colour) -> None:
        """Every pixel within radius of the polyline through points (m, 2) in colour (a point twice: a dot)."""
        x, y = self.x, self.y
        for a, b in zip(points[:-1], points[1:]):
            d = b - a
            s = np.clip(((x - a[0]) * d[0] + (y - a[1]) * d[1]) / max(d @ d, 1e-12), 0.0, 1.0)
            near = (x - a[0] - s * d[0]) ** 2 + (y - a[1] - s * d[1]) ** 2 <= radius**2
            self.image[near] = colour

    def disc(self, centre, radius: float, colour) -> None:
        """Every pixel within radius of centre (x, y) in colour."""
        self.image[(self.x - centre[0]) ** 2 + (self.y - centre[1]) ** 2 <= radius**2] = colour

    def png(self) -> bytes:
        return encode(self.image)
