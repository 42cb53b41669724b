#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes SPD's tetra database at a size factor as NFF: Sierpinski's tetrahedron of 4^SIZE
# triangles, with the view, light and material of SPD's `tetra -s SIZE` (SPD's default size is
# 6). Sub-tetrahedra and their faces come in SPD's order, coordinates as C's %g prints them, so
# that sizes 1 and 2 give SPD's own files byte for byte (size 2 ships as scenes/spd/tetra-s2.nff,
# which tests/python/test_bench_scripts.py compares).
import sys

HEADER = """b 0.078 0.361 0.753
v
from 1.02285 -3.17715 -2.17451
at -0.004103 -0.004103 0.216539
up -0.816497 -0.816497 0.816497
angle 45
hither 1
resolution 512 512
l 2 -18 -5
f 1 0.2 0.2 1 0 100000 0 0
"""

# The corners of the unit tetrahedron in the order SPD visits its sub-tetrahedra.
B, C, D, A = (-1, -1, 1), (-1, 1, -1), (1, -1, -1), (1, 1, 1)
FACES = ((B, C, D), (A, D, C), (D, A, B), (C, B, A))


def tetra(center, scale, depth, out):
    if depth > 1:
        for corner in (B, C, D, A):
            sub = tuple(c + k * scale / 2 for c, k in zip(center, corner))
            tetra(sub, scale / 2, depth - 1, out)
        return
    for face in FACES:
        out.append("p 3\n")
        for corner in face:
            out.append(" ".join("%g" % (c + k * scale) for c, k in zip(center, corner)) + "\n")


def main():
    size = int(sys.argv[1]) if len(sys.argv) > 1 else 6
    if size < 1:
        sys.exit("spd_tetra.py: the size factor is 1 or more")
    out = [HEADER]
    tetra((0.0, 0.0, 0.0), 1.0, size, out)
    sys.stdout.write("".join(out))


if __name__ == "__main__":
    main()
