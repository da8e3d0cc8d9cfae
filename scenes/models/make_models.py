#!/usr/bin/env python3
"""Writes the models the example scenes read: knot.ply, a (3, 2) torus knot swept as a tube
(binary little-endian PLY with per-vertex normals). Deterministic: run it again and the
bytes are the same."""
import math
import struct
from pathlib import Path

RINGS, SIDES, TUBE = 240, 16, 0.32


def knot(t):
    p, q = 3, 2
    r = 1.0 + 0.45 * math.cos(q * t)
    return (r * math.cos(p * t), 0.45 * math.sin(q * t) * 1.6, r * math.sin(p * t))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


def main():
    pos, nrm, faces = [], [], []
    for i in range(RINGS):
        t = 2 * math.pi * i / RINGS
        c = knot(t)
        tangent = unit(sub(knot(t + 1e-4), knot(t - 1e-4)))
        side = unit(cross(tangent, (0.0, 1.0, 0.0)))
        up = cross(side, tangent)
        for j in range(SIDES):
            a = 2 * math.pi * j / SIDES
            n = tuple(math.cos(a) * s + math.sin(a) * u for s, u in zip(side, up))
            pos.append(tuple(ci + TUBE * ni for ci, ni in zip(c, n)))
            nrm.append(n)
    for i in range(RINGS):
        for j in range(SIDES):
            a = i * SIDES + j
            b = i * SIDES + (j + 1) % SIDES
            c = ((i + 1) % RINGS) * SIDES + j
            d = ((i + 1) % RINGS) * SIDES + (j + 1) % SIDES
            faces.append((a, c, d, b))
    head = (
        "ply\nformat binary_little_endian 1.0\ncomment a (3, 2) torus knot tube\n"
        f"element vertex {len(pos)}\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n"
    )
    out = bytearray(head.encode())
    for p, n in zip(pos, nrm):
        out += struct.pack("<6f", *p, *n)
    for f in faces:
        out += struct.pack("<B4i", 4, *f)
    Path(__file__).with_name("knot.ply").write_bytes(bytes(out))


if __name__ == "__main__":
    main()
