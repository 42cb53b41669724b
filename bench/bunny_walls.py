#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The Stanford bunny with 24 large triangles across its box (a room's walls and stairs around
its furniture): the case spatial splits are for. Writes an OBJ for lucent-bench:

    python3 bench/bunny_walls.py scenes/meshes/stanford-bunny.obj /tmp/bunny-walls.obj
    build/lucent-bench /tmp/bunny-walls.obj --splits object
    build/lucent-bench /tmp/bunny-walls.obj --splits spatial
"""
import random
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: bunny_walls.py BUNNY.obj OUT.obj")
    lines = open(sys.argv[1]).read().splitlines()
    points = [tuple(map(float, l.split()[1:4])) for l in lines if l.startswith("v ")]
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    rng = random.Random(3)  # fixed: the same mesh every time
    out = list(lines)
    first = len(points) + 1
    for _ in range(24):
        for _ in range(3):
            out.append("v %f %f %f" % tuple(lo[i] + (hi[i] - lo[i]) * rng.random()
                                           for i in range(3)))
        out.append("f %d %d %d" % (first, first + 1, first + 2))
        first += 3
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
