#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes an SPD scene larger than the POV-Ray files that ship (scenes/spd/pov/, written by SPD's
# own POV-Ray output) as POV-Ray would get it from SPD: the camera, lights and textures come
# from a shipped file of the same database, the spheres and triangles from the NFF, in SPD's
# syntax. Given the NFF of the shipped file itself it reproduces that file byte for byte
# (tests/python/test_bench_scripts.py checks tetra-s2 and mount-s2), so a larger size differs
# from what SPD would write only in its geometry.
#   nff_to_pov.py SCENE.nff TEMPLATE.pov > SCENE.pov
import re
import sys


def template_parts(text):
    """The text before the first texture, and each texture's block, blank line included."""
    first = text.index("#declare ")
    blocks = re.findall(r"#declare txt\d+ = texture \{.*?\} // texture txt\d+\n\n", text[first:],
                        re.S)
    return text[:first], blocks


def vec(words):
    return "<" + ", ".join(words) + ">"


def convert(nff_text, template_text):
    preamble, textures = template_parts(template_text)
    lines = iter(nff_text.splitlines())
    out = [preamble]
    view_from = None
    materials = 0
    for line in lines:
        w = line.split()
        if not w:
            continue
        if w[0] == "from":
            view_from = w[1:]
        elif w[0] == "f":
            if materials == len(textures):
                raise SystemExit("nff_to_pov.py: the scene has more materials than the template")
            out.append(textures[materials])
            materials += 1
        elif w[0] == "s":
            sphere = (vec(w[1:4]), w[4], materials)
            out.append("sphere { %s, %s  texture { txt%03d } }\n\n" % sphere)
        elif w[0] == "p":
            if w[1] != "3":
                raise SystemExit("nff_to_pov.py: only triangles (p 3) are written, not p " + w[1])
            corners = [next(lines).split() for _ in range(3)]
            out.append("object {\n    triangle {\n")
            out.append(",\n".join("        " + vec(c) for c in corners) + "\n")
            out.append("    } // tri\n    texture { txt%03d }\n} // object\n\n" % materials)
        elif w[0] not in ("b", "v", "at", "up", "angle", "hither", "resolution", "l"):
            raise SystemExit("nff_to_pov.py: cannot write NFF command " + w[0])
    if view_from is None or "location " + vec(view_from) not in preamble:
        raise SystemExit("nff_to_pov.py: the template's camera is not at the scene's 'from'")
    return "".join(out)


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: nff_to_pov.py SCENE.nff TEMPLATE.pov > SCENE.pov")
    with open(sys.argv[1]) as f:
        nff = f.read()
    with open(sys.argv[2]) as f:
        template = f.read()
    sys.stdout.write(convert(nff, template))


if __name__ == "__main__":
    main()
