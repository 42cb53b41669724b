#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes a YAML scene of N polygons (squares, pentagons, hexagons and five-pointed stars) at
# random places and in random planes in a cube, for timing the polygon leaves where planes
# differ (bench/polygon_grid.py has them all in one plane): lucent-bench scatter.yaml.
import math
import random
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 3000
rng = random.Random(1)


def unit(v):
    length = math.sqrt(sum(x * x for x in v))
    return [x / length for x in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


print("camera: {from: [0, 0, 30], at: [0, 0, 0], fov: 40, resolution: [400, 400]}")
print("background: [0.1, 0.1, 0.1]")
print("materials: [{name: m, color: [0.9, 0.7, 0.2]}]")
print("lights: [{position: [10, 20, 40]}]")
print("shapes:")
for i in range(n):
    centre = [rng.uniform(-8, 8) for _ in range(3)]
    normal = unit([rng.gauss(0, 1) for _ in range(3)])
    u = unit(cross(normal, [1, 0, 0] if abs(normal[0]) < 0.9 else [0, 1, 0]))
    v = cross(normal, u)
    corners = rng.choice([4, 5, 6, 10])
    points = []
    for k in range(corners):
        a = 2 * math.pi * k / corners
        r = 0.35 if corners == 10 and k % 2 == 1 else 0.8
        p = [centre[m] + r * (math.cos(a) * u[m] + math.sin(a) * v[m]) for m in range(3)]
        points.append("[%.4f, %.4f, %.4f]" % tuple(p))
    print("  - {type: polygon, material: m, points: [%s]}" % ", ".join(points))
