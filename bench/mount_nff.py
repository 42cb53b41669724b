#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes a fractal mountain of 2 * 4^SIZE triangles and four glass spheres as NFF, laid out as
# SPD's `mount -s SIZE` (the same view, light, materials and command order), for measuring the
# reader and the memory of large NFF scenes at any size. The heights are Lucent's own midpoint
# displacement: SPD's own (bench/spd_mount.py) are defined only up to size 7.
# With --patches the triangles are smooth patches (pp) with normals from the height field.
import math
import sys


def gauss(x, y, level):
    """A normal deviate that depends only on the grid point, so shared edges agree."""
    h = (x * 73856093) ^ (y * 19349663) ^ (level * 83492791)
    h = (h * 2654435761) & 0xFFFFFFFF
    u1 = ((h & 0xFFFF) + 1) / 65537.0
    u2 = (h >> 16) / 65536.0
    return math.sqrt(-2 * math.log(u1)) * math.cos(2 * math.pi * u2)


def main():
    args = [a for a in sys.argv[1:] if a != "--patches"]
    patches = "--patches" in sys.argv[1:]
    size = int(args[0]) if args else 8
    n = 1 << size
    ratio = 2.0 / math.exp(math.log(2.0) / (2.2 - 1.0))
    roughness = math.sqrt(ratio * ratio - 1.0)
    z = {(0, 0): 0.0, (n, 0): 0.0, (n, n): 0.0, (0, n): 0.0}
    w = n
    while w > 1:
        h = w // 2
        rise = h * 2.0 / n * roughness
        for y in range(0, n, w):
            for x in range(0, n, w):
                ll, lr, ur, ul = z[x, y], z[x + w, y], z[x + w, y + w], z[x, y + w]
                for (px, py), (a, b) in (((x + h, y), (ll, lr)), ((x + w, y + h), (lr, ur)),
                                         ((x + h, y + w), (ur, ul)), ((x, y + h), (ul, ll))):
                    if (px, py) not in z:
                        z[px, py] = (a + b) / 2 + rise * gauss(px, py, w)
                z[x + h, y + h] = (ll + lr + ur + ul) / 4 + 1.4142136 * rise * gauss(x + h, y + h, w)
        w = h
    out = sys.stdout
    out.write("b 0.078 0.361 0.753\nv\nfrom -1.6 1.6 1.7\nat 0 0 0\nup 0 0 1\nangle 45\n"
              "hither 0.01\nresolution 512 512\nl -100 -100 100\n"
              "f 1 1 1 0.1 0.1 101.148 0.9 1.5\n"
              "s -0.8 0.8 1.20821 0.17\ns -0.661196 0.661196 0.930598 0.17\n"
              "s -0.749194 0.98961 0.930598 0.17\ns -0.98961 0.749194 0.930598 0.17\n"
              "f 0.5 0.45 0.35 1 0 100000 0 0\n")
    coord = lambda i: -1.0 + 2.0 * i / n

    def normal(px, py):
        dzdx = (z[min(px + 1, n), py] - z[max(px - 1, 0), py]) * n / 4
        dzdy = (z[px, min(py + 1, n)] - z[px, max(py - 1, 0)]) * n / 4
        return "%g %g 1" % (-dzdx, -dzdy)
    lines = []
    for y in range(n):
        for x in range(n):
            c = [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]
            for tri in ((0, 1, 2), (2, 3, 0)):
                lines.append("pp 3" if patches else "p 3")
                for k in tri:
                    px, py = c[k]
                    point = "%g %g %g" % (coord(px), coord(py), z[px, py])
                    lines.append(point + " " + normal(px, py) if patches else point)
    out.write("\n".join(lines))
    out.write("\n")


if __name__ == "__main__":
    main()
