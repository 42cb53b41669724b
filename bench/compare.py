#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Before and after in the same run: this checkout's build against another revision's.

    bench/compare.py BASE [--build build] [--rounds 3] [--runs 3] [--bench-inputs A,B]
                          [--timed-size 1024] [--require-same-images]

BASE is any git revision (main, HEAD~1, a commit). Its tree is exported (git archive) into
BUILD/bench/compare/SHA and built there once, Release and without tests, like `make`; later
calls reuse it. Then, round after round, the two builds run in turn, so that both see the same
machine (these machines drift by a fifth within minutes):

* lucent-bench on each input (default: the Stanford bunny, SPD's balls-s4, 840 rings of
  cylinders and spheres, 3,000 polygons): Lucent's rays a second, camera, shadow, diffuse and
  second-bounce rays, on one thread and on all, and the same over Embree's on the same rays in
  the same process (`vs_embree_*`): Embree's code does not change between the builds, so that
  ratio takes out the machine's drift, and is the steadier figure where the rays a second of
  both builds move together from round to round;
* whole renders of the SPD scenes that ship in scenes/spd at --timed-size (render_s, wall_s),
  and the path tracer on the Cornell box (256 x 256, 16 samples a pixel);
* the image hash of a set of small renders (SPD, Whitted, the path tracer, the gallery, a mesh).

It prints, for every figure, the medians of both builds and after / before (above 1 is faster
for rays a second, below 1 is faster for seconds), with the range of that ratio over the rounds,
and for every image whether the hash is the same. A difference is real only where the range
stays clear of 1 and is narrower than that of figures the change cannot touch: on this
project's machine, medians of seven rounds once differed by 9% for a change that did nothing. --require-same-images exits with 1 when one differs: a change that is only speed must
keep the images bit for bit (docs/performance.md).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPD = os.path.join(ROOT, "scenes", "spd")

# The small renders whose hashes must not change: (name, scene, extra flags).
HASH_RENDERS = [
    ("tetra-s2", "scenes/spd/tetra-s2.nff", ["--width", "256", "--height", "256"]),
    ("balls-s4", "scenes/spd/balls-s4.nff", ["--width", "256", "--height", "256"]),
    ("mount-s2", "scenes/spd/mount-s2.nff", ["--width", "256", "--height", "256"]),
    ("teapot-s2", "scenes/spd/teapot-s2.nff", ["--width", "256", "--height", "256"]),
    ("whitted", "scenes/whitted.yaml", ["--width", "320"]),
    ("cornell-path", "scenes/cornell/cornell-path.yaml", ["--width", "128", "--spp", "16"]),
    ("distribution", "scenes/gallery/distribution.yaml", ["--width", "160", "--spp", "8"]),
    ("environment", "scenes/gallery/environment.yaml", ["--width", "160", "--spp", "4"]),
    ("textures", "scenes/gallery/textures.yaml", ["--width", "160", "--spp", "4"]),
    ("bunnies", "scenes/gallery/bunnies.yaml", ["--width", "160", "--spp", "2"]),
    ("caustic", "scenes/gallery/caustic.yaml", ["--width", "160", "--spp", "4"]),
    ("bunny-obj", "scenes/meshes/stanford-bunny.obj", ["--width", "160"]),
]
TIMED_SCENES = ["balls-s4", "teapot-s2", "mount-s2", "tetra-s2"]
# The path tracer on the Cornell box (bench/pathtracer.sh has it against Cycles and Embree).
TIMED_PATHS = ("cornell-path", "scenes/cornell/cornell-path.yaml",
               ["--width", "256", "--height", "256", "--spp", "16"])


def run(cmd, stdout=subprocess.PIPE):
    """Runs cmd; on failure, says what failed and its message, and stops."""
    r = subprocess.run(cmd, text=True, stdout=stdout, stderr=subprocess.PIPE)
    if r.returncode != 0:
        tail = "\n".join((r.stdout or "").splitlines()[-20:])  # ninja reports on stdout
        sys.exit(f"compare: error: {' '.join(cmd)} failed:\n{tail}\n{r.stderr}")
    return r


def build_base(rev, build):
    """Exports and builds BASE once; returns its build folder."""
    r = subprocess.run(["git", "-C", ROOT, "rev-parse", "--verify", "-q", rev + "^{commit}"],
                       text=True, capture_output=True)
    if r.returncode != 0:
        sys.exit(f"compare: error: '{rev}' is not a revision of {ROOT}")
    sha = r.stdout.strip()
    tree = os.path.join(os.path.abspath(build), "bench", "compare", sha[:12])
    out = os.path.join(tree, "build")
    if not os.path.exists(os.path.join(tree, "CMakeLists.txt")):
        os.makedirs(tree, exist_ok=True)
        archive = subprocess.Popen(["git", "-C", ROOT, "archive", sha], stdout=subprocess.PIPE)
        untar = subprocess.run(["tar", "-x", "-C", tree], stdin=archive.stdout)
        if archive.wait() != 0 or untar.returncode != 0:
            sys.exit(f"compare: error: cannot export {sha} into {tree}")
    print(f"base {rev} = {sha[:12]}, built in {out}", flush=True)
    run(["cmake", "-S", tree, "-B", out, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
         "-DLUCENT_BUILD_TESTS=OFF"])
    run(["cmake", "--build", out, "--target", "lucent", "lucent-bench"])
    return out


def bench_inputs(work, names):
    """The lucent-bench inputs: files as given, or the default set (generated where needed)."""
    if names:
        return [(os.path.basename(n), n) for n in names]
    rings = os.path.join(work, "rings.nff")
    with open(rings, "w") as f:
        run([sys.executable, os.path.join(ROOT, "bench", "rings_nff.py"), "5"], stdout=f)
    polygons = os.path.join(work, "polygon-scatter.yaml")
    with open(polygons, "w") as f:
        run([sys.executable, os.path.join(ROOT, "bench", "polygon_scatter.py"), "3000"], stdout=f)
    return [("bunny", os.path.join(ROOT, "scenes", "meshes", "stanford-bunny.obj")),
            ("balls-s4", os.path.join(SPD, "balls-s4.nff")),
            ("rings", rings),
            ("polygons", polygons)]


def lucent_bench(build, path, runs, work):
    out = os.path.join(work, "bench.json")
    run([os.path.join(build, "lucent-bench"), path, "--runs", str(runs), "--json", out])
    with open(out) as f:
        j = json.load(f)
    kinds = ("camera", "shadow", "diffuse", "bounce2")
    figures = {f"mrays_{k}{t}": j[f"mrays_{k}{t}"] for k in kinds for t in ("_1t", "")
               if f"mrays_{k}{t}" in j}
    # Lucent / Embree, measured in the same run (lucent-bench's "_ratio"), where Embree ran.
    figures.update({f"vs_embree_{k}{t}": j[f"mrays_{k}{t}_ratio"] for k in kinds
                    for t in ("_1t", "") if f"mrays_{k}{t}_ratio" in j})
    return figures


def render_stats(build, scene, flags, work):
    out = os.path.join(work, "stats.json")
    run([os.path.join(build, "lucent"), "render", os.path.join(ROOT, scene), "-q", "-o",
         os.path.join(work, "image.png"), "--stats", out] + flags)
    with open(out) as f:
        return json.load(f)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("base", help="the revision to compare with (main, HEAD~1, a commit)")
    p.add_argument("--build", default="build", help="this checkout's build folder")
    p.add_argument("--rounds", type=int, default=3, help="alternated rounds (medians over them)")
    p.add_argument("--runs", type=int, default=3, help="lucent-bench --runs in each round")
    p.add_argument("--bench-inputs", default="", help="comma-separated meshes or scenes")
    p.add_argument("--timed-size", type=int, default=1024, help="size of the timed renders")
    p.add_argument("--require-same-images", action="store_true",
                   help="exit with 1 if an image hash differs")
    a = p.parse_args()
    new = os.path.abspath(a.build)
    for tool in ("lucent", "lucent-bench"):
        if not os.access(os.path.join(new, tool), os.X_OK):
            sys.exit(f"compare: error: {new}/{tool} not found (make compare builds it)")
    base = build_base(a.base, a.build)
    with tempfile.TemporaryDirectory(prefix="lucent-compare-") as work:
        return compare({"before": base, "after": new}, work, a)


def compare(builds, work, a):
    inputs = bench_inputs(work, [n for n in a.bench_inputs.split(",") if n])

    rays = {}   # (input, figure) -> {"before": [...], "after": [...]}
    times = {}  # (scene, key) -> same
    hashes = {}  # name -> {"before": hash, "after": hash}
    for r in range(a.rounds):
        print(f"round {r + 1} of {a.rounds}", flush=True)
        # Each round, the other build first.
        for label, build in sorted(builds.items(), reverse=r % 2 == 1):
            for name, path in inputs:
                for fig, v in lucent_bench(build, path, a.runs, work).items():
                    rays.setdefault((name, fig), {}).setdefault(label, []).append(v)
            for scene in TIMED_SCENES:
                size = str(a.timed_size)
                s = render_stats(build, os.path.join("scenes", "spd", scene + ".nff"),
                                 ["--width", size, "--height", size], work)
                for key in ("render_s", "wall_s"):
                    times.setdefault((scene, key), {}).setdefault(label, []).append(s[key])
            name, scene, flags = TIMED_PATHS
            s = render_stats(build, scene, flags, work)
            times.setdefault((name, "render_s"), {}).setdefault(label, []).append(s["render_s"])
            if r == 0:
                for name, scene, flags in HASH_RENDERS:
                    h = render_stats(build, scene, flags, work)["image_hash"]
                    hashes.setdefault(name, {})[label] = h

    # Each round's after / before as well: where their range holds 1, or is as wide as that of
    # a figure the change cannot touch, the difference of the medians is the machine's noise.
    def rows(table, unit):
        for (what, fig), v in table.items():
            if "before" not in v or "after" not in v:
                continue  # a figure one of the builds does not report
            b, n = statistics.median(v["before"]), statistics.median(v["after"])
            rounds = [x / y for x, y in zip(v["after"], v["before"]) if y > 0]
            spread = f"{min(rounds):.3f}-{max(rounds):.3f}" if rounds else "-"
            print(f"{what:18s} {fig:24s} {b:10.4g} {n:10.4g} {n / b:8.3f} {spread:>12s}  {unit}")

    print(f"\n{'':18s} {'figure':24s} {'before':>10s} {'after':>10s} {'after/b':>8s} "
          f"{'rounds':>12s}")
    rows({k: v for k, v in rays.items() if k[1].startswith("mrays_")},
         "Mrays/s (higher is faster)")
    rows({k: v for k, v in rays.items() if k[1].startswith("vs_embree_")},
         "Lucent / Embree (higher is faster)")
    rows(times, "s (lower is faster)")
    print()
    differ = [n for n, h in hashes.items() if h["before"] != h["after"]]
    for name, h in hashes.items():
        same = "same" if h["before"] == h["after"] else f"DIFFERENT (before {h['before']})"
        print(f"image {name:16s} {h['after']}  {same}")
    print(f"\n{len(hashes) - len(differ)} of {len(hashes)} images the same, bit for bit")
    return 1 if differ and a.require_same_images else 0


if __name__ == "__main__":
    sys.exit(main())
