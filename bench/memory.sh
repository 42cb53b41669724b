#!/usr/bin/env bash
# Peak memory per triangle and NFF reading speed: SPD's mountain at size 8 (131072 triangles,
# written by bench/mount_nff.py, flat and as smooth patches) and the Stanford bunny (OBJ); then
# the reading speed of NFF spheres (SPD's balls and shells).
# Peak RSS (/usr/bin/time -v) of `lucent info` and of a 64x64 render, less that of a 16-triangle
# scene (the process's base), per triangle; load rate = primitives / the report's load time.
# Medians of RUNS runs (default 5). Usage: bench/memory.sh [BUILD] [SIZE]
set -euo pipefail
build=${1:-build}
size=${2:-8}
runs=${RUNS:-5}
here=$(cd "$(dirname "$0")" && pwd)
shared=$here/../../shared
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
# Peak RSS in KiB of one run of lucent with the given arguments.
peak() {
    /usr/bin/time -v "$build/lucent" "$@" >/dev/null 2>"$tmp/time.txt"
    awk '/Maximum resident set size/ {print $NF}' "$tmp/time.txt"
}
median_peak() { for ((i = 0; i < runs; i++)); do peak "$@"; done | median; }
render_args() { echo render "$1" --width 64 --height 64 -o "$tmp/out.png" --stats "$tmp/stats.json"; }
# Primitives read per second (millions), median of RUNS renders: primitives / the report's load time.
load_rate() {
    local i prims load rates=()
    for ((i = 0; i < runs; i++)); do
        "$build/lucent" $(render_args "$1") 2>"$tmp/report.txt"
        prims=$(grep -o '"primitives": [0-9]*' "$tmp/stats.json" | cut -d' ' -f2)
        load=$(grep -o 'load [0-9.]* s' "$tmp/report.txt" | head -1 | cut -d' ' -f2)
        rates+=("$(awk "BEGIN { print $prims / $load / 1e6 }")")
    done
    printf '%s\n' "${rates[@]}" | median
}

python3 "$here/mount_nff.py" "$size" >"$tmp/mount.nff"
python3 "$here/mount_nff.py" "$size" --patches >"$tmp/mount-patches.nff"
base=$here/../scenes/spd/tetra-s2.nff
base_info=$(median_peak info "$base")
base_render=$(median_peak $(render_args "$base"))

printf '%-22s %10s %12s %12s %14s\n' scene triangles info_B/tri render_B/tri load_Mprim/s
for scene in "$tmp/mount.nff" "$tmp/mount-patches.nff" "$shared/scenes/meshes/stanford-bunny.obj"; do
    [ -f "$scene" ] || continue
    info=$(median_peak info "$scene")
    render=$(median_peak $(render_args "$scene"))
    tris=$("$build/lucent" info "$scene" | awk '/^shapes/ {print $(NF-1)}')
    printf '%-22s %10d %12.0f %12.0f %14.2f\n' "$(basename "$scene")" "$tris" \
        "$(awk "BEGIN { print ($info - $base_info) * 1024 / $tris }")" \
        "$(awk "BEGIN { print ($render - $base_render) * 1024 / $tris }")" \
        "$(load_rate "$scene")"
done
echo "base: info ${base_info} KiB, render ${base_render} KiB (tetra-s2.nff)"

# NFF spheres (SPD's balls and shells): the reading rate, as above.
echo
printf '%-22s %10s %14s\n' scene primitives load_Mprim/s
for scene in "$shared/scenes/spd/balls-s4.nff" "$shared/scenes/spd/extra/shells-s5.nff"; do
    [ -f "$scene" ] || continue
    rate=$(load_rate "$scene")
    prims=$(grep -o '"primitives": [0-9]*' "$tmp/stats.json" | cut -d' ' -f2)
    printf '%-22s %10d %14.2f\n' "$(basename "$scene")" "$prims" "$rate"
done
