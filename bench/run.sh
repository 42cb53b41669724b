#!/usr/bin/env bash
# `make bench`: Lucent's BVH against Embree on the Stanford bunny and on about a million
# triangles (15 copies of the bunny), then whole renders against POV-Ray 3.7 when it is installed,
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
"$build/lucent-bench" "$bunny" --copies 15 --json "$out/bunny-x15.json"
echo
"$(dirname "$0")/scenes.sh" "$build"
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
