#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes a motion-blur benchmark scene to stdout: 1,936 small spheres moving up by random
amounts while the shutter is open, on a huge ground sphere (the layout of Shirley's "Ray Tracing
in One Weekend" cover). For the moving spheres' tree:
    python3 bench/bouncing_balls.py > /tmp/bounce.yaml
    build/lucent-bench /tmp/bounce.yaml --runs 3
    build/lucent render /tmp/bounce.yaml -o /tmp/bounce.png --stats /tmp/bounce.json
"""
import random

random.seed(3)
print("""camera:
  from: [13, 2, 3]
  at: [0, 0, 0]
  fov: 20
  resolution: [512, 288]
  shutter: [0, 1]
background: [0.7, 0.8, 1.0]
ambient: 0.3
render:
  spp: 16
lights:
  - type: point
    position: [10, 20, 10]
    color: 1
materials:
  - name: ground
    color: [0.5, 0.5, 0.5]
    diffuse: 0.7
  - name: ball
    color: [0.7, 0.3, 0.2]
    diffuse: 0.8
    specular: 0.2
shapes:
  - type: sphere
    center: [0, -1000, 0]
    radius: 1000
    material: ground""")
for a in range(-22, 22):
    for b in range(-22, 22):
        x = a + 0.9 * random.random()
        z = b + 0.9 * random.random()
        print(f"""  - type: sphere
    center: [{x:.3f}, 0.2, {z:.3f}]
    radius: 0.2
    material: ball
    transform_end: {{translate: [0, {0.5 * random.random():.3f}, 0]}}""")
