#!/usr/bin/env python3
"""Draws the FMUs' icons: FlexPlate (a bent plate clamped to a hub) and FlexSpacecraft (a hub
with two bent wings), 128 x 128 RGBA PNGs, into OUTDIR.

    packaging/icons.py OUTDIR      writes OUTDIR/FlexPlate.png and OUTDIR/FlexSpacecraft.png

packaging/build_fmu.sh puts them at the FMU's root as model.png (FMI 2, what fmpy's GUI shows)
and at terminalsAndIcons/icon.png (FMI 3). Only the standard library: polygons are filled by
a scan-line rule on a 4x finer grid and averaged down (anti-aliasing), so the same script
gives the same bytes everywhere.
"""

import math
import os
import struct
import sys
import zlib

SIZE = 128
FINE = 4  # sub-samples per pixel along each axis

HUB = (92, 98, 110)
HUB_LIGHT = (150, 156, 168)
PANEL = (70, 130, 200)
PANEL_EDGE = (25, 60, 120)
GOLD = (214, 170, 60)


class Canvas:
    def __init__(self):
        n = SIZE * FINE
        self.n = n
        self.rgb = [[None] * n for _ in range(n)]

    def polygon(self, points, colour):
        """Fills a polygon (pixel coordinates, y down) by the even-odd rule."""
        pts = [(x * FINE, y * FINE) for x, y in points]
        ys = [p[1] for p in pts]
        for row in range(max(0, int(min(ys))), min(self.n, int(max(ys)) + 1)):
            yc = row + 0.5
            xs = []
            for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
                if (y0 <= yc < y1) or (y1 <= yc < y0):
                    xs.append(x0 + (yc - y0) * (x1 - x0) / (y1 - y0))
            xs.sort()
            for a, b in zip(xs[0::2], xs[1::2]):
                for col in range(max(0, int(math.ceil(a - 0.5))), min(self.n, int(b - 0.5) + 1)):
                    self.rgb[row][col] = colour

    def line(self, p, q, width, colour):
        (x0, y0), (x1, y1) = p, q
        d = math.hypot(x1 - x0, y1 - y0) or 1.0
        nx, ny = -(y1 - y0) / d * width / 2, (x1 - x0) / d * width / 2
        self.polygon([(x0 + nx, y0 + ny), (x1 + nx, y1 + ny), (x1 - nx, y1 - ny),
                      (x0 - nx, y0 - ny)], colour)

    def ellipse(self, cx, cy, rx, ry, colour, n=48):
        self.polygon([(cx + rx * math.cos(2 * math.pi * k / n),
                       cy + ry * math.sin(2 * math.pi * k / n)) for k in range(n)], colour)

    def png(self):
        raw = bytearray()
        for py in range(SIZE):
            raw.append(0)  # filter type: none
            for px in range(SIZE):
                r = g = b = a = 0
                for sy in range(FINE):
                    for sx in range(FINE):
                        c = self.rgb[py * FINE + sy][px * FINE + sx]
                        if c is not None:
                            r, g, b, a = r + c[0], g + c[1], b + c[2], a + 1
                if a:
                    raw += bytes((r // a, g // a, b // a, 255 * a // FINE ** 2))
                else:
                    raw += b"\0\0\0\0"

        def chunk(kind, data):
            body = kind + data
            return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

        header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 6, 0, 0, 0)  # 8-bit RGBA
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
                + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def project(x, y, z, origin, scale):
    """Oblique view: x to the right, y (the clamped edge) receding up-right, z up."""
    ox, oy = origin
    return (ox + scale * (x + 0.5 * y), oy - scale * (z + 0.55 * y))


def plate(c, origin, scale, direction, tip, nx=8, ny=4, length=1.0, width=0.5):
    """A plate along +x (direction 1) or -x (-1) from origin, bent to `tip` at its free edge,
    drawn with its mesh lines."""
    def at(s, t):  # s in [0, 1] along the length, t in [-1, 1] across
        return project(direction * s * length, t * width / 2, tip * s * s, origin, scale)

    xs = [i / 16 for i in range(17)]
    outline = [at(s, -1) for s in xs] + [at(s, 1) for s in reversed(xs)]
    c.polygon(outline, PANEL)
    for i in range(nx + 1):
        c.line(at(i / nx, -1), at(i / nx, 1), 0.8 if 0 < i < nx else 1.6, PANEL_EDGE)
    for j in range(ny + 1):
        t = -1 + 2 * j / ny
        pts = [at(s, t) for s in xs]
        for p, q in zip(pts, pts[1:]):
            c.line(p, q, 0.8 if 0 < j < ny else 1.6, PANEL_EDGE)


def hub(c, cx, cy, r):
    """A cylinder seen from above the side: body and lighter top face."""
    c.polygon([(cx - r, cy), (cx + r, cy), (cx + r, cy + 0.9 * r), (cx - r, cy + 0.9 * r)], HUB)
    c.ellipse(cx, cy + 0.9 * r, r, 0.45 * r, HUB)
    c.ellipse(cx, cy, r, 0.45 * r, HUB_LIGHT)


def flexplate():
    c = Canvas()
    plate(c, (30, 74), 76, 1, 0.2)
    hub(c, 24, 58, 18)
    return c.png()


def flexspacecraft():
    c = Canvas()
    plate(c, (50, 72), 36, -1, 0.22, width=0.8)
    plate(c, (80, 64), 36, 1, 0.22, width=0.8)
    # The bus: a box with a gold face.
    c.polygon([(50, 48), (78, 48), (78, 80), (50, 80)], HUB)
    c.polygon([(50, 48), (60, 40), (88, 40), (78, 48)], HUB_LIGHT)
    c.polygon([(78, 48), (88, 40), (88, 72), (78, 80)], GOLD)
    return c.png()


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[3].strip(), file=sys.stderr)
        return 2
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, draw in [("FlexPlate", flexplate), ("FlexSpacecraft", flexspacecraft)]:
        with open(os.path.join(out, f"{name}.png"), "wb") as f:
            f.write(draw())
    return 0


if __name__ == "__main__":
    sys.exit(main())
