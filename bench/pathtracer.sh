#!/usr/bin/env bash
# Path tracing against peers on McGuire's Cornell box (scenes/cornell): Blender Cycles (CPU),
# Embree 3's tutorial path tracer (Debian's embree-tools) and `lucent render --integrator path`,
# at the same size, spp, threads and longest path, each run RUNS times, runs alternated. Then every
# engine renders again with the spp that fits a common time budget (Cycles' median time at SPP),
# and its image is compared with a high-spp Cycles reference (cached in $BENCH_OUT).
#
#   bench/pathtracer.sh [--install] [BUILD]        (BUILD: Lucent's build folder, default build)
#
# Environment: SPP (64), THREADS (2), DEPTH (8), RUNS (3), REF_SPP (4096), SIZE (512),
#   BUDGET_S (the equal-time budget, default Cycles' median render time at SPP), BENCH_OUT
#   (BUILD/bench), INSTALL=1 (same as --install: apt-get install blender embree-tools),
#   EMBREE_PATHTRACER (default: pathtracer, the name Debian gives Embree's tutorial).
#
# DEPTH is Lucent's --max-depth: the segments of the longest path, the eye ray being 1 and the
# segment that reaches the light (by next-event estimation or by a BSDF sample) the last; DEPTH 1
# is emission seen directly, DEPTH 2 direct lighting. Embree's --max-path-length counts the
# vertices that take a light sample ("1=primary+shadow": direct lighting): DEPTH - 1. Cycles'
# max_bounces counts the bounces after the first hit (0: direct lighting): DEPTH - 2. Checked at
# 128x128, 64 spp: Lucent DEPTH 2 and 3 against Cycles max_bounces 0 and 1 agree in mean radiance
# to 0.1%, and Lucent DEPTH 1 is black but for the light.
#
# Times exclude start-up: Cycles prints CYCLES_RENDER_S (the render call alone); Embree is timed
# by its own `--benchmark 0 1 --legacy` (one frame of SPP samples a pixel, BENCHMARK_RENDER_AVG
# frames/s, and its ray count as BENCHMARK_RENDER_MRAYPS_AVG, shadow rays included); Lucent by
# "render_s" of --stats. samples/s = SIZE * SIZE * spp / median render time.
#
# Embree 3.13's tutorials cannot render this scene: their scene converter drops quad and triangle
# lights ("not implemented yet") and the path tracer has no emissive surfaces. Embree renders a
# stand-in (bench/pathtracer_img.py embree-scene): same geometry, Kd, camera and depth, the light
# quad a black blocker under the ceiling and an isotropic point light of the same power under it.
# Its times are the same work per path (one shadow ray and one bounce ray a vertex), but its image
# is not the reference's: its RMSE is not reported.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
shared=$(cd "$root/.." && pwd)/shared
install=${INSTALL:-0}
build=build
for a in "$@"; do
    case $a in
        --install) install=1 ;;
        -h | --help) sed -n '2,33p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) build=$a ;;
    esac
done
size=${SIZE:-512} spp=${SPP:-64} threads=${THREADS:-2} depth=${DEPTH:-8} runs=${RUNS:-3}
ref_spp=${REF_SPP:-4096} ref_seed=1
out=${BENCH_OUT:-$build/bench}
work=$out/pathtracer
mkdir -p "$work"
obj=$root/scenes/cornell/CornellBox-Original.obj
mtl=$root/scenes/cornell/CornellBox-Original.mtl
yaml=$root/scenes/cornell/cornell-path.yaml
cornell_py=$shared/peers/cycles/cornell.py
exr2pfm_py=$shared/peers/cycles/exr2pfm.py
tool=$here/pathtracer_img.py
embree=${EMBREE_PATHTRACER:-pathtracer}
lucent=$build/lucent
pixels=$((size * size))
bounces=$((depth - 2)) path_length=$((depth - 1))
say() { echo "pathtracer: $*" >&2; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
calc() { awk "BEGIN { print $1 }"; }

if [ "$install" = 1 ]; then
    sudo=; [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get install -y --no-install-recommends blender embree-tools ||
        { $sudo apt-get update && $sudo apt-get install -y --no-install-recommends blender embree-tools; }
fi
[ "$depth" -ge 2 ] || { say "DEPTH must be at least 2 (direct lighting)"; exit 2; }
for f in "$obj" "$mtl" "$yaml" "$tool"; do [ -f "$f" ] || { say "$f not found"; exit 1; }; done

# Which engines run.
have_cycles=0 have_embree=0 have_lucent=0
if command -v blender >/dev/null && [ -f "$cornell_py" ]; then
    have_cycles=1
elif ! command -v blender >/dev/null; then
    say "Blender not installed: skipping Cycles (apt-get install -y --no-install-recommends blender, or run with --install)"
else
    say "$cornell_py not found (../shared must sit beside the checkout): skipping Cycles"
fi
if command -v "$embree" >/dev/null && grep -q -- '--max-path-length' <<<"$("$embree" --help 2>&1)"; then
    have_embree=1
else
    say "Embree's path tracer ($embree) not installed: skipping Embree (apt-get install -y --no-install-recommends embree-tools, or run with --install)"
fi
if [ -x "$lucent" ] && grep -q -- '--integrator' <<<"$("$lucent" render --help 2>&1)" &&
    "$lucent" render "$yaml" --integrator path --spp 1 --max-depth 2 --width 16 --height 16 \
        --threads 1 -q -o "$work/probe.pfm" >"$work/probe.log" 2>&1; then
    have_lucent=1
else
    say "$lucent render --integrator path is not accepted (yet): skipping Lucent"
fi

# The engines. Each prints "SECONDS [MRAYS_PER_S]" for one render.
cycles_render() {  # SPP OUT.exr [SEED]
    local pre=
    if [ -n "${3:-}" ]; then  # cornell.py fixes seed 0; a persistent handler changes it at render time
        pre="import bpy
from bpy.app.handlers import persistent
@persistent
def _bench_seed(scene, *args):
    scene.cycles.seed = $3
bpy.app.handlers.render_pre.append(_bench_seed)"
    fi
    blender -b --factory-startup ${pre:+--python-expr "$pre"} -P "$cornell_py" -- "$obj" "$2" "$size" "$1" \
        "$threads" "$bounces" >"$work/cycles.log" 2>&1 || { cat "$work/cycles.log" >&2; return 1; }
    awk '/^CYCLES_RENDER_S/ {print $2; found=1} END {exit !found}' "$work/cycles.log"
}
exr_to_pfm() { blender -b --factory-startup -P "$exr2pfm_py" -- "$1" "$2" >/dev/null 2>&1; }
embree_args() { echo -i "$work/embree/cornell-embree.xml" --size "$size" "$size" --spp "$1" \
    --max-path-length "$path_length" --vp 0 1 3.5 --vi 0 1 0 --vu 0 1 0 --fov 40 --threads "$threads"; }
embree_time() {  # SPP
    # shellcheck disable=SC2046
    "$embree" $(embree_args "$1") --benchmark 0 1 --legacy >"$work/embree.log" 2>&1 || { cat "$work/embree.log" >&2; return 1; }
    awk '/^BENCHMARK_RENDER_AVG / {fps=$2} /^BENCHMARK_RENDER_MRAYPS_AVG / {mr=$2}
         END {if (!fps) exit 1; print 1/fps, mr}' "$work/embree.log"
}
embree_image() {  # SPP OUT.pfm (linear; the tutorial clamps to [0, 1] in 8 bits before writing)
    # shellcheck disable=SC2046
    "$embree" $(embree_args "$1") -o "$2" >"$work/embree-image.log" 2>&1
}
lucent_render() {  # SPP OUT.pfm
    "$lucent" render "$yaml" --integrator path --spp "$1" --max-depth "$depth" --threads "$threads" \
        --width "$size" --height "$size" -q -o "$2" --stats "$work/lucent-stats.json" >/dev/null
    awk -F': ' '/"render_s"/ {gsub(",", "", $2); t=$2} /"mrays_per_s"/ {gsub(",", "", $2); m=$2}
                END {print t, m}' "$work/lucent-stats.json"
}
[ $have_embree = 1 ] && python3 "$tool" embree-scene "$obj" "$mtl" "$work/embree"

say "${size}x${size}, $spp spp, $threads threads, depth $depth (Cycles max_bounces $bounces, Embree --max-path-length $path_length), $runs runs"
ct=() et=() em=() lt=() lm=()
for ((i = 0; i < runs; i++)); do
    if [ $have_cycles = 1 ]; then ct+=("$(cycles_render "$spp" "$work/cycles-$spp.exr")"); fi
    if [ $have_embree = 1 ]; then r=$(embree_time "$spp"); et+=("${r% *}"); em+=("${r#* }"); fi
    if [ $have_lucent = 1 ]; then r=$(lucent_render "$spp" "$work/lucent-$spp.pfm"); lt+=("${r% *}"); lm+=("${r#* }"); fi
    say "run $((i + 1)): cycles ${ct[i]:--} s, embree ${et[i]:--} s, lucent ${lt[i]:--} s"
done
med() { printf '%s\n' "$@" | median; }
[ $have_cycles = 1 ] && c_med=$(med "${ct[@]}")
[ $have_embree = 1 ] && e_med=$(med "${et[@]}") && e_mr=$(med "${em[@]}")
[ $have_lucent = 1 ] && l_med=$(med "${lt[@]}") && l_mr=$(med "${lm[@]}")

# The reference and the equal-time images.
budget=${BUDGET_S:-${c_med:-}}
ref=
if [ $have_cycles = 1 ]; then
    key=$( (cat "$obj" "$mtl" "$cornell_py"; echo "$size $depth $ref_spp $ref_seed") | sha256sum | cut -c1-12)
    ref=$work/ref-cycles-${size}px-${ref_spp}spp-depth${depth}-$key.pfm
    if [ ! -f "$ref" ]; then
        say "rendering the Cycles reference at $ref_spp spp (seed $ref_seed), about $(calc "$c_med * $ref_spp / $spp / 60") min; cached in $ref"
        t=$(cycles_render "$ref_spp" "${ref%.pfm}.exr" "$ref_seed")
        exr_to_pfm "${ref%.pfm}.exr" "$ref"
        say "reference: $t s"
    fi
    exr_to_pfm "$work/cycles-$spp.exr" "$work/cycles-$spp.pfm"
fi
equal_spp() { awk -v s="$1" -v b="$budget" -v p="$pixels" 'BEGIN {n = int(s * b / p + 0.5); print (n < 1 ? 1 : n)}'; }
compare() {  # TEST.pfm -> "rmse rmse_excl_light mean_ratio"
    local rmse rmse_py rmse_m ratio excluded
    read -r rmse_py rmse_m ratio excluded <<<"$(python3 "$tool" stats "$1" "$ref")"
    rmse=$rmse_py
    if [ -x "$lucent" ]; then  # the RMSE as `lucent compare` measures it, when the build has one
        rmse=$("$lucent" compare "$1" "$ref" --json "$work/compare.json" >/dev/null 2>&1 &&
            awk -F': ' '/"rmse"/ {gsub(",", "", $2); print $2}' "$work/compare.json") || rmse=$rmse_py
    fi
    say "$(basename "$1"): rmse $rmse (lucent compare) / $rmse_py (python); excluding the $excluded light pixels: rmse $rmse_m, mean ratio $ratio"
    echo "$rmse $rmse_m $ratio"
}
tsv=$work/results.tsv
printf 'engine\tspp\tmedian_render_s\tsamples_per_s\tmrays_per_s\tequal_time_spp\tequal_time_render_s\trmse\trmse_excl_light\tmean_ratio\n' >"$tsv"
if [ $have_cycles = 1 ]; then
    sps=$(calc "$pixels * $spp / $c_med")
    n=$spp t=$c_med cmp=("n/a" "n/a" "n/a")
    if [ -n "$budget" ] && [ -z "${BUDGET_S:-}" ]; then
        read -r -a cmp <<<"$(compare "$work/cycles-$spp.pfm")"
    elif [ -n "$budget" ]; then
        n=$(equal_spp "$sps"); t=$(cycles_render "$n" "$work/cycles-eq.exr"); exr_to_pfm "$work/cycles-eq.exr" "$work/cycles-eq.pfm"
        read -r -a cmp <<<"$(compare "$work/cycles-eq.pfm")"
    fi
    printf 'Blender Cycles %s (CPU)\t%s\t%s\t%s\tn/a\t%s\t%s\t%s\t%s\t%s\n' "$(blender --version 2>/dev/null | awk 'NR==1 {print $2}')" \
        "$spp" "$c_med" "$sps" "$n" "$t" "${cmp[@]}" >>"$tsv"
    python3 "$tool" png "$work/cycles-$spp.pfm" "$work/cycles-$spp.png"
fi
if [ $have_embree = 1 ]; then
    sps=$(calc "$pixels * $spp / $e_med")
    embree_image "$spp" "$work/embree-$spp.pfm" && python3 "$tool" png "$work/embree-$spp.pfm" "$work/embree-$spp.png"
    printf 'Embree %s pathtracer (point-light stand-in)\t%s\t%s\t%s\t%s\tn/a\tn/a\tn/a\tn/a\tn/a\n' \
        "$(dpkg-query -W -f '${Version}' embree-tools 2>/dev/null | cut -d+ -f1)" "$spp" "$e_med" "$sps" "$e_mr" >>"$tsv"
fi
if [ $have_lucent = 1 ]; then
    sps=$(calc "$pixels * $spp / $l_med")
    n=n/a t=n/a cmp=("n/a" "n/a" "n/a")
    if [ -n "$budget" ]; then
        n=$(equal_spp "$sps")
        r=$(lucent_render "$n" "$work/lucent-eq.pfm"); t=${r% *}
        [ -n "$ref" ] && read -r -a cmp <<<"$(compare "$work/lucent-eq.pfm")"
    fi
    python3 "$tool" png "$work/lucent-$spp.pfm" "$work/lucent-$spp.png"
    printf 'Lucent %s (--integrator path)\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' \
        "$("$lucent" --version 2>/dev/null | awk '{print $2}')" "$spp" "$l_med" "$sps" "$l_mr" "$n" "$t" "${cmp[@]}" >>"$tsv"
fi

echo
# The settings go to the report as NAME=VALUE words; it writes the JSON (numbers, or null where
# empty) with the notes on method.
python3 "$tool" report "$tsv" "$out/pathtracer.json" size="$size" spp="$spp" threads="$threads" \
    runs="$runs" depth="$depth" cycles_max_bounces="$bounces" \
    embree_max_path_length="$path_length" lucent_max_depth="$depth" \
    equal_time_budget_s="${budget:-}" reference="${ref:-}" reference_spp="$ref_spp" \
    reference_seed="$ref_seed"
echo
echo "budget ${budget:-n/a} s; reference ${ref:-none}; images and logs in $work; JSON in $out/pathtracer.json"
