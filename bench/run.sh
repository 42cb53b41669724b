#!/usr/bin/env bash
# `make bench`: Lucent's BVH against Embree on the Stanford bunny, on about a million
# triangles (15 copies of the bunny), reading them as OBJ, then whole renders against POV-Ray 3.7 when it is installed,
# then the cost per sample of distribution ray tracing, photon mapping (bench/sppm.sh), and last
# path tracing against Blender Cycles and Embree's path tracer when either is installed
# (bench/pathtracer.sh).
set -euo pipefail
build=${1:-build}
shared=$(cd "$(dirname "$0")/../.." && pwd)/shared
out=${BENCH_OUT:-$build/bench}
mkdir -p "$out"
bunny=$shared/scenes/meshes/stanford-bunny.obj
if [ ! -f "$bunny" ]; then
    echo "bench: $bunny not found (../shared must sit beside the checkout)" >&2
    exit 1
fi
"$build/lucent-bench" "$bunny" --json "$out/bunny.json"
echo
# The same against Embree's robust mode (RTC_SCENE_FLAG_ROBUST), nearer Lucent's watertight test.
"$build/lucent-bench" "$bunny" --embree-robust --json "$out/bunny-robust.json"
echo
"$build/lucent-bench" "$bunny" --copies 15 --json "$out/bunny-x15.json"
echo
# Reading OBJ: the bunny and a million triangles (15 copies), against tinyobjloader's LoadObj.
"$build/lucent-obj-bench" "$bunny" --json "$out/obj-bunny.json"
"$build/lucent-obj-bench" "$bunny" --copies 15 --json "$out/obj-bunny-x15.json"
echo
# Many cylinders and spheres (840 pentagonal rings, bench/rings_nff.py): the SIMD cone leaves.
python3 "$(dirname "$0")/rings_nff.py" 5 >"$out/rings.nff"
"$build/lucent-bench" "$out/rings.nff" --size 512 --json "$out/rings.json"
echo
# 1,936 moving spheres (bench/bouncing_balls.py): the moving spheres' SIMD leaves.
python3 "$(dirname "$0")/bouncing_balls.py" >"$out/bounce.yaml"
"$build/lucent-bench" "$out/bounce.yaml" --json "$out/bounce.json"
echo
"$(dirname "$0")/scenes.sh" "$build"
echo
# Polygons in the SIMD leaves (Polygon4): 3,000 in random planes (bench/polygon_scatter.py) and
# 10,000 stars in one plane (bench/polygon_grid.py).
python3 "$(dirname "$0")/polygon_scatter.py" 3000 >"$out/polygon-scatter.yaml"
"$build/lucent-bench" "$out/polygon-scatter.yaml" --json "$out/polygon-scatter.json"
echo
python3 "$(dirname "$0")/polygon_grid.py" 100 >"$out/polygon-grid-100.yaml"
"$build/lucent-bench" "$out/polygon-grid-100.yaml" --json "$out/polygon-grid-100.json"
echo
# The polygon inside tests: crossings against the lecture's angle sum (docs/tutorial.md).
"$build/lucent-polygon-bench" --json "$out/polygon-tests.json"
# ... and over a whole render of 400 stars filling the view, one thread.
"$(dirname "$0")/polygon_grid.py" 20 >"$out/polygon-grid.yaml"
for test in crossings angle_sum; do
    "$build/lucent" render "$out/polygon-grid.yaml" -o "$out/polygon-grid-$test.png" --spp 4 \
        --threads 1 --polygon-test "$test" --stats "$out/polygon-grid-$test.json" -q
    echo "polygon grid, $test: $(grep -o '"render_s": [0-9.e-]*' "$out/polygon-grid-$test.json")"
done
echo
# Distribution ray tracing: time per sample and the sampler's share, on the Whitted scene and on
# an SPD scene whose point lights become spheres.
"$build/lucent-sampling-bench" "$(dirname "$0")/../scenes/whitted.yaml" --width 640 --spp 16 \
    --runs 3 --json "$out/sampling-whitted.json"
echo
"$build/lucent-sampling-bench" "$shared/scenes/spd/balls-s2.nff" --spp 16 --light-radius 0.15 \
    --runs 3 --json "$out/sampling-balls.json"
# The path tracer's cost per sample and its sampler's share, on the Cornell box.
echo
"$build/lucent-sampling-bench" "$(dirname "$0")/../scenes/cornell/cornell-path.yaml" --width 256 \
    --spp 16 --runs 3 --json "$out/sampling-cornell-path.json"
# Photon mapping on the caustic scene: photons per second, and its error against the path
# tracer's at equal time (bench/sppm.sh).
echo
BENCH_OUT=$out "$(dirname "$0")/sppm.sh" "$build"
# Path tracing on the Cornell box against Blender Cycles and Embree's tutorial path tracer, only
# when one of them is installed (bench/pathtracer.sh --install installs both).
if command -v blender >/dev/null || command -v "${EMBREE_PATHTRACER:-pathtracer}" >/dev/null; then
    echo
    BENCH_OUT=$out "$(dirname "$0")/pathtracer.sh" "$build"
fi
