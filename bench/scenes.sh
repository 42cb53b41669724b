#!/usr/bin/env bash
# Whole renders: Lucent against POV-Ray 3.7 on the same SPD scenes at 1024x1024 on 2 threads
# (wall time, runs alternated, median of 3), and Lucent's BVH against a scan of all primitives.
set -euo pipefail
build=${1:-build}
shared=$(cd "$(dirname "$0")/../.." && pwd)/shared
runs=${RUNS:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
calc() { awk "BEGIN { print $1 }"; }
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); calc "$t1 - $t0"; }

printf '%-12s %10s %10s %8s\n' scene lucent_s povray_s speedup
here=$(cd "$(dirname "$0")" && pwd)
spd=$here/../scenes/spd  # these four and their POV-Ray twins ship
# SPD's default sizes: balls-s4 ships; tetra-s6 (4,096 triangles) and mount-s6 (8,192) are
# written as SPD writes them (spd_tetra.py, spd_mount.py). Their POV-Ray files take the camera,
# lights and textures from the shipped size 2 (nff_to_pov.py).
python3 "$here/spd_tetra.py" 6 >"$tmp/tetra-s6.nff"
python3 "$here/spd_mount.py" 6 >"$tmp/mount-s6.nff"
for s in tetra mount; do
    python3 "$here/nff_to_pov.py" "$tmp/$s-s6.nff" "$spd/pov/$s-s2.pov" >"$tmp/$s-s6.pov"
done
for scene in balls-s4 teapot-s2 mount-s2 tetra-s2 mount-s6 tetra-s6; do
    nff=$spd/$scene.nff pov=$spd/pov/$scene.pov
    [ -f "$tmp/$scene.nff" ] && nff=$tmp/$scene.nff pov=$tmp/$scene.pov
    [ -f "$nff" ] || continue
    l=() p=()
    for ((i = 0; i < runs; i++)); do
        l+=("$(wall "$build/lucent" render "$nff" --width 1024 --height 1024 --threads 2 -q -o "$tmp/l.png")")
        if command -v povray >/dev/null && [ -f "$pov" ]; then
            p+=("$(wall povray +I"$pov" +W1024 +H1024 -A +WT2 -D -V +FN +O"$tmp/p.png")")
        fi
    done
    lm=$(printf '%s\n' "${l[@]}" | median)
    if [ ${#p[@]} -gt 0 ]; then
        pm=$(printf '%s\n' "${p[@]}" | median)
        printf '%-12s %10.3f %10.3f %8.1f\n' "$scene" "$lm" "$pm" "$(calc "$pm / $lm")"
    else
        printf '%-12s %10.3f %10s %8s\n' "$scene" "$lm" - -
    fi
done

echo
printf '%-14s %10s %10s %8s\n' scene bvh_s linear_s speedup
for scene in balls-s4 teapot-s2 mount-s2 tetra-s2 extra/sombrero-s1 extra/shells-s5 extra/sample; do
    nff=$shared/scenes/spd/$scene.nff
    [ -f "$nff" ] || continue
    b=() s=()
    for ((i = 0; i < runs; i++)); do
        b+=("$("$build/lucent" render "$nff" -q -o "$tmp/b.png" --stats "$tmp/b.json" && grep -o '"render_s": [0-9.e-]*' "$tmp/b.json" | cut -d' ' -f2)")
    done
    # The scan of all primitives is slow on the large scenes: one run at a quarter of the pixels.
    "$build/lucent" render "$nff" -q --accel linear --width 256 -o "$tmp/s.png" --stats "$tmp/s.json"
    sm=$(grep -o '"render_s": [0-9.e-]*' "$tmp/s.json" | cut -d' ' -f2)
    sm=$(calc "$sm * 4")
    bm=$(printf '%s\n' "${b[@]}" | median)
    printf '%-14s %10.3f %10.3f %8.1f\n' "$scene" "$bm" "$sm" "$(calc "$sm / $bm")"
done
