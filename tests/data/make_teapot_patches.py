#!/usr/bin/env python3
"""Writes teapot-patches.obj: Newell's Utah teapot as a patch-by-patch OBJ, each patch with
its own `v` lines, so that every seam lists its positions twice (as the classic teapot.obj
files from the patches do). The patch data are read from src/core/Teapot.cpp (the
public-domain set); the evaluation is this script's own, in float32 arithmetic (every
operation rounded to float through struct), with
the weights paired symmetrically so that both patches of a seam print the same numbers.

    python3 tests/data/make_teapot_patches.py > tests/data/teapot-patches.obj
"""
import pathlib
import re
import struct

N = 4  # quads per patch side: 32 * 25 = 800 v lines


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def add(a, b):
    return [f32(x + y) for x, y in zip(a, b)]


def scale(s, a):
    return [f32(s * x) for x in a]

src = (pathlib.Path(__file__).resolve().parents[2] / "src/core/Teapot.cpp").read_text()
patch_text = src[src.index("PATCHES[][16]"):src.index("POINTS[][3]")]
point_text = src[src.index("POINTS[][3]"):src.index("static_assert")]
patches = [[int(x) for x in m.split(",")] for m in re.findall(r"\{([\d,\s]+)\}", patch_text)]
points = [[f32(float(x.rstrip("f"))) for x in m.split(",")]
          for m in re.findall(r"\{(-?[\d.]+f?,\s*-?[\d.]+f?,\s*-?[\d.]+f?)\}", point_text)]
assert len(patches) == 32 and len(points) == 306


def weights(k):
    u = f32(k / N)
    w = f32((N - k) / N)
    return [f32(f32(w * w) * w), f32(f32(3 * f32(w * w)) * u), f32(f32(3 * f32(u * u)) * w),
            f32(f32(u * u) * u)]


def combine(q, b):
    if q[0] == q[1] == q[2] == q[3]:
        return q[0]
    return add(add(scale(b[0], q[0]), scale(b[3], q[3])), add(scale(b[1], q[1]), scale(b[2], q[2])))


print("# Utah teapot, 32 patches of %dx%d quads, Z up, each patch its own v lines" % (N, N))
base = 1
for patch in patches:
    cp = [[points[patch[r * 4 + c] - 1] for c in range(4)]
          for r in range(4)]
    for i in range(N + 1):
        for j in range(N + 1):
            rows = [combine(cp[r], weights(j)) for r in range(4)]
            p = combine(rows, weights(i))
            print("v %.9g %.9g %.9g" % (p[0], p[1], p[2]))
    side = N + 1
    for i in range(N):
        for j in range(N):
            a = base + i * side + j
            b, c, d = a + 1, a + side + 1, a + side
            # dv x du points out of the teapot (Teapot.cpp); in Z-up data the same order.
            print("f %d %d %d %d" % (a, b, c, d))
    base += side * side
