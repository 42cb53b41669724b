#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes a scene of pentagonal rings, each of five spheres joined by five cylinders, in the
# manner of SPD's `rings` (which is not among the shared scenes): rings stacked in a square
# pattern of towers, so that SIZE = 5 gives 840 rings (168 a size step), 4,200 spheres and 4,200 cylinders, the
# many-cylinder scene of the speed benchmark. The layout is Lucent's own.
import math
import sys


def main():
    size = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    side = size + 2                # towers per row
    want = 168 * size                  # rings
    levels = -(-want // (side * side))
    print("v\nfrom 2.1 1.3 1.7\nat 0 0 0\nup 0 0 1\nangle 45\nhither 0.01\nresolution 512 512")
    print("b 0.078 0.361 0.753")
    print("l 1.8 -2.3 4.5")
    print("l 4.5 2.1 -1.6")
    print("f 0.5 0.45 0.35 0.8 0.2 10 0 1")   # floor
    print("p 4 12 12 -0.5 -12 12 -0.5 -12 -12 -0.5 12 -12 -0.5")
    rings = 0
    spacing = 1.6 / side
    for i in range(side):
        for j in range(side):
            for k in range(levels):
                if rings == want:
                    break
                cx = (i - (side - 1) / 2) * spacing
                cy = (j - (side - 1) / 2) * spacing
                cz = -0.45 + k * spacing * 0.35
                r = spacing * 0.3
                twist = 0.6 * k + 0.3 * (i + j)
                pts = [(cx + r * math.cos(twist + 2 * math.pi * n / 5),
                        cy + r * math.sin(twist + 2 * math.pi * n / 5), cz) for n in range(5)]
                print(f"f {0.3 + 0.1 * (k % 5):.2f} 0.6 0.9 0.7 0.3 20 0 1")
                for p in pts:
                    print(f"s {p[0]:.5f} {p[1]:.5f} {p[2]:.5f} {r * 0.18:.5f}")
                for n in range(5):
                    a, b = pts[n], pts[(n + 1) % 5]
                    print(f"c {a[0]:.5f} {a[1]:.5f} {a[2]:.5f} {r * 0.08:.5f} "
                          f"{b[0]:.5f} {b[1]:.5f} {b[2]:.5f} {r * 0.08:.5f}")
                rings += 1
    print(f"# {rings} rings: {5 * rings} spheres, {5 * rings} cylinders", file=sys.stderr)


if __name__ == "__main__":
    main()
