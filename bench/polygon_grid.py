#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes a YAML scene of N x N stars (10 vertices each) filling the view, for timing the two
# polygon tests over whole renders: lucent render grid.yaml --polygon-test crossings|angle_sum.
import math
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 20
print("camera: {from: [0, 0, %g], at: [0, 0, 0], fov: 50, resolution: [400, 400]}" % (1.2 * n))
print("background: [0.1, 0.1, 0.1]")
print("materials: [{name: m, color: [0.9, 0.7, 0.2]}]")
print("lights: [{position: [0, 0, %g]}]" % (2 * n))
print("shapes:")
for i in range(n):
    for j in range(n):
        cx, cy = i - (n - 1) / 2, j - (n - 1) / 2
        points = []
        for k in range(10):
            a = math.pi / 2 + k * math.pi / 5
            r = 0.5 if k % 2 == 0 else 0.2
            points.append("[%.4f, %.4f, 0]" % (cx + r * math.cos(a), cy + r * math.sin(a)))
        print("  - {type: polygon, material: m, points: [%s]}" % ", ".join(points))
