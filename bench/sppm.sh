#!/usr/bin/env bash
# Stochastic progressive photon mapping on the caustic scene (scenes/gallery/caustic.yaml):
# photons per second, then the RMSE against a long SPPM reference (cached in $BENCH_OUT) of an
# SPPM render and a path-traced render given the same time. The path tracer cannot find the
# caustic of a point light through glass, so its error stays however long it runs.
#
#   bench/sppm.sh [BUILD]        (BUILD: Lucent's build folder, default build)
#
# Environment: WIDTH (320), THREADS (2), BUDGET_S (20: seconds of rendering for each
#   integrator), PHOTONS (200000 a iteration), REF_ITERATIONS (1024), BENCH_OUT (BUILD/bench).
#
# Times are "render_s" of --stats (the render alone). Each integrator's sample count for the
# budget is scaled from a short timed run of the same settings.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-build}
lucent=$build/lucent
scene=$root/scenes/gallery/caustic.yaml
width=${WIDTH:-320} threads=${THREADS:-2} budget=${BUDGET_S:-20} photons=${PHOTONS:-200000}
ref_iterations=${REF_ITERATIONS:-1024}
out=${BENCH_OUT:-$build/bench}
work=$out/sppm
mkdir -p "$work"
common=(--width "$width" --threads "$threads" -q)
render_s() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["render_s"])' "$1"; }
rmse() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["rmse"])' "$1"; }

# Photons per second: few pixels and iterations, many photons, so that photons are the work.
"$lucent" render "$scene" -o "$work/rate.exr" --width 64 --threads "$threads" -q --spp 4 \
    --photons 1000000 --stats "$work/rate.json"
rate=$(python3 -c "print(4e6 / $(render_s "$work/rate.json"))")
printf 'sppm photons      %.3g photons/s (4 iterations of 1e6, %s threads, 64 px wide)\n' \
    "$rate" "$threads"

# The reference: a long SPPM render of another seed, kept for later runs.
ref=$work/reference-$width-$ref_iterations-$photons.exr
if [ ! -f "$ref" ]; then
    echo "sppm reference   $ref_iterations iterations of $photons photons (once; cached)"
    "$lucent" render "$scene" -o "$ref" "${common[@]}" --seed 1 --spp "$ref_iterations" \
        --photons "$photons"
fi

# Equal time: scale each integrator's count from a short run to the budget.
"$lucent" render "$scene" -o "$work/probe-sppm.exr" "${common[@]}" --spp 4 --photons "$photons" \
    --stats "$work/probe-sppm.json"
"$lucent" render "$scene" -o "$work/probe-path.exr" "${common[@]}" --integrator path --spp 8 \
    --stats "$work/probe-path.json"
iterations=$(python3 -c "print(max(1, round(4 * $budget / $(render_s "$work/probe-sppm.json"))))")
spp=$(python3 -c "print(max(1, round(8 * $budget / $(render_s "$work/probe-path.json"))))")
"$lucent" render "$scene" -o "$work/sppm.exr" "${common[@]}" --spp "$iterations" \
    --photons "$photons" --stats "$work/sppm.json"
"$lucent" render "$scene" -o "$work/path.exr" "${common[@]}" --integrator path --spp "$spp" \
    --stats "$work/path.json"
"$lucent" compare "$work/sppm.exr" "$ref" --json "$work/sppm-compare.json" >/dev/null
"$lucent" compare "$work/path.exr" "$ref" --json "$work/path-compare.json" >/dev/null
printf 'sppm equal time   %s iterations in %.1f s: RMSE %.5f against the reference\n' \
    "$iterations" "$(render_s "$work/sppm.json")" "$(rmse "$work/sppm-compare.json")"
printf 'path equal time   %s spp in %.1f s: RMSE %.5f against the reference\n' \
    "$spp" "$(render_s "$work/path.json")" "$(rmse "$work/path-compare.json")"
