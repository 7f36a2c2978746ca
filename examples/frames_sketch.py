#!/usr/bin/env python3
"""Sketch of the frames of a mounted plate (docs/DERIVATION.md, "Mounting"): the hub frame a1, a2, a3 at O,
the plate frame b1, b2, b3 at O_p = O + r with C = Rz(yaw) Ry(pitch) Rx(roll) (columns of C are
b1, b2, b3 in hub components), and the plate, clamped along b2 at x = R, length along b1.
Writes docs/frames.png (or --out FILE)."""

from __future__ import annotations

import argparse
import math
import os

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def rotation(yaw, pitch, roll):
    cz, sz, cy, sy, cx, sx = (math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch),
                              math.cos(roll), math.sin(roll))
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    return rz @ ry @ rx


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "frames.png"))
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r = np.array([0.3, 0.5, 0.15])
    yaw, pitch, roll = math.radians(60), math.radians(-20), math.radians(25)
    c = rotation(yaw, pitch, roll)
    hub_radius, length, width = 0.2, 1.0, 0.5

    fig = plt.figure(figsize=(6.4, 5.2))
    ax = fig.add_subplot(projection="3d")
    origin = np.zeros(3)
    for k, col in enumerate(("tab:red", "tab:green", "tab:blue")):
        e = np.eye(3)[k] * 0.6
        ax.quiver(*origin, *e, color=col, arrow_length_ratio=0.12)
        ax.text(*(1.12 * e), f"a{k + 1}", color=col)
        b = c[:, k] * 0.45
        ax.quiver(*r, *b, color=col, linestyle="--", arrow_length_ratio=0.15)
        ax.text(*(r + 1.15 * b), f"b{k + 1}", color=col)
    ax.text(*origin, "  O")
    ax.text(*r, "  O_p")
    ax.plot(*zip(origin, r), "k:", lw=1)
    ax.text(*(r / 2), " r = mount_position", fontsize=8)
    # The plate: x in [R, R+L], y in [-W/2, W/2] in the b frame; the clamped edge thick.
    corners_b = np.array([[hub_radius, -width / 2, 0], [hub_radius + length, -width / 2, 0],
                          [hub_radius + length, width / 2, 0], [hub_radius, width / 2, 0],
                          [hub_radius, -width / 2, 0]])
    corners = r + corners_b @ c.T
    ax.plot(*corners.T, color="0.3")
    ax.plot_trisurf(*corners[:4].T, triangles=[[0, 1, 2], [0, 2, 3]], color="0.8", alpha=0.6)
    ax.plot(*corners[[3, 0]].T, color="k", lw=4)
    tip = r + c @ np.array([hub_radius + length, 0, 0])
    ax.scatter(*tip, color="k", s=12)
    ax.text(*tip, "  tip_position", fontsize=8)
    ax.set_title("hub frame a (O), plate frame b (O_p): v_a = C v_b,\n"
                 "C = Rz(mount_yaw) Ry(mount_pitch) Rx(mount_roll)", fontsize=9)
    ax.set_xlim(-0.2, 1.2)
    ax.set_ylim(-0.2, 1.5)
    ax.set_zlim(-0.6, 0.8)
    ax.set_box_aspect((1.4, 1.7, 1.4))
    ax.view_init(elev=24, azim=-58)
    ax.set_axis_off()
    fig.tight_layout()
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    fig.savefig(args.out, dpi=100, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
