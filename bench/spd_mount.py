#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes SPD's mount database at a size factor as NFF: Carpenter's fractal mountain of
# 2 * 4^SIZE triangles and a pyramid of four glass spheres, with the view, light and materials of
# SPD's `mount -s SIZE` (SPD's default size is 6). The heights are SPD's: each midpoint's seed is
# the 1987 hash of its grid point (the one of the IEEE CG&A article, which repeats itself, kept
# by SPD for comparisons), turned into a normal deviate by SPD's portable generator (Numerical
# Recipes' GASDEV polar method on a small linear congruential generator). Triangles come in
# SPD's order and coordinates as C's %g prints them, so that sizes 1 and 2 give SPD's own files
# byte for byte (size 2 ships as scenes/spd/mount-s2.nff; tests/python/test_bench_scripts.py).
# SPD's hash shifts by 7 - SIZE bits, so the sizes it defines are 1 to 7.
import math
import sys

HEADER = """b 0.078 0.361 0.753
v
from -1.6 1.6 1.7
at 0 0 0
up 0 0 1
angle 45
hither 0.01
resolution 512 512
l -100 -100 100
f 1 1 1 0.1 0.1 101.148 0.9 1.5
s -0.8 0.8 1.20821 0.17
s -0.661196 0.661196 0.930598 0.17
s -0.749194 0.98961 0.930598 0.17
s -0.98961 0.749194 0.930598 0.17
f 0.5 0.45 0.35 1 0 100000 0 0
"""

MOUNTAIN_NO = 21  # SPD's choice of mountain: an offset added to every seed
FRACTAL_DIMENSION = 2.2


def seed(x, y, size):
    """SPD's original hash of a grid point into 16 bits (its shifts depend on the size)."""
    return ((x << (23 - size)) + (y << (15 - size)) + (x << (7 - size))) & 0xFFFF


def gauss(iseed):
    """A normal deviate from a seed: pairs of a linear congruential generator (modulus 134456)
    mapped to [-1, 1]^2 until one falls inside the unit disc, then the polar method."""
    m, a, c = 134456, 8121, 28411
    ix2 = iseed
    while True:
        ix1 = (c + ix2 * a) % m
        ix2 = (c + ix1 * a) % m
        v1 = ix1 * 2.0 * (1.0 / m) - 1.0
        v2 = ix2 * 2.0 * (1.0 / m) - 1.0
        r = v1 * v1 + v2 * v2
        if r < 1.0:
            return v1 * math.sqrt(-2.0 * math.log(r) / r)


def grow(size, roughness, n, width, x, y, ll, lr, ur, ul, out):
    """The square of `width` grid steps at (x, y) with its corners' heights, quadrants in SPD's
    order (lower left, lower right, upper right, upper left), down to two triangles a step."""
    if width == 1:
        lx, rx = -1.0 + x * 2.0 / n, -1.0 + (x + 1) * 2.0 / n
        ly, uy = -1.0 + y * 2.0 / n, -1.0 + (y + 1) * 2.0 / n
        corners = ((lx, ly, ll), (rx, ly, lr), (rx, uy, ur), (lx, uy, ul))
        for tri in ((0, 1, 2), (2, 3, 0)):
            out.append("p 3\n")
            for k in tri:
                out.append("%g %g %g\n" % corners[k])
        return
    h = width >> 1
    rise = h * 2.0 / n * roughness

    def deviate(px, py):
        return gauss(MOUNTAIN_NO + seed(px, py, size))

    # The products in SPD's order, so that every height rounds as SPD's does.
    lower = (ll + lr) / 2.0 + rise * deviate(x + h, y)
    right = (lr + ur) / 2.0 + rise * deviate(x + width, y + h)
    upper = (ur + ul) / 2.0 + rise * deviate(x + h, y + width)
    left = (ul + ll) / 2.0 + rise * deviate(x, y + h)
    middle = (ll + lr + ur + ul) / 4.0 + 1.4142136 * rise * deviate(x + h, y + h)
    grow(size, roughness, n, h, x, y, ll, lower, middle, left, out)
    grow(size, roughness, n, h, x + h, y, lower, lr, right, middle, out)
    grow(size, roughness, n, h, x + h, y + h, middle, right, ur, upper, out)
    grow(size, roughness, n, h, x, y + h, left, middle, upper, ul, out)


def main():
    size = int(sys.argv[1]) if len(sys.argv) > 1 else 6
    if not 1 <= size <= 7:
        sys.exit("spd_mount.py: SPD's mount is defined for size factors 1 to 7")
    n = 1 << size
    ratio = 2.0 / math.exp(math.log(2.0) / (FRACTAL_DIMENSION - 1.0))
    roughness = math.sqrt(ratio * ratio - 1.0)
    out = [HEADER]
    grow(size, roughness, n, n, 0, 0, 0.0, 0.0, 0.0, 0.0, out)
    sys.stdout.write("".join(out))


if __name__ == "__main__":
    main()
