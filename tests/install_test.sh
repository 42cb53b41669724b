#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `install_test.sh BUILD_DIR` (ctest's Install.RendersTheDemoFromATemporaryRoot): `make install`'s
# files in a temporary root (DESTDIR). `install_test.sh BUILD_DIR DEB` (run by `make package`):
# the .deb's Depends against the libraries lucent links, and its files unpacked by dpkg -x. From
# either, the installed lucent renders the installed demo scene, and the man page and the bash
# completion are where Debian puts them. (The .deb takes cpack some 20 s: not in the unit tests.)
set -euo pipefail
build=$(cd "$1" && pwd)
root=$(mktemp -d "${TMPDIR:-/tmp}/lucent-install-test.XXXXXX")
trap 'rm -rf "$root"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

check_tree() {
    local prefix=$1
    [ -x "$prefix/bin/lucent" ] || fail "no $prefix/bin/lucent"
    [ -f "$prefix/share/lucent/scenes/whitted.yaml" ] || fail "no scenes in $prefix/share/lucent"
    [ -f "$prefix/share/lucent/scenes/tutorial/01-camera.yaml" ] || fail "no tutorial scenes"
    [ -f "$prefix/share/doc/lucent/tutorial.md" ] || fail "no docs in $prefix/share/doc/lucent"
    [ -f "$prefix/share/man/man1/lucent.1" ] || fail "no man page"
    grep -q '^\.TH LUCENT 1' "$prefix/share/man/man1/lucent.1" || fail "the man page has no .TH"
    local completion=$prefix/share/bash-completion/completions/lucent
    [ -f "$completion" ] || fail "no bash completion"
    # The completion offers the subcommands, and a subcommand's flags and flag values.
    local words
    words=$(bash -c "source '$completion'; COMP_WORDS=(lucent ren); COMP_CWORD=1; _lucent; echo \${COMPREPLY[*]}")
    [ "$words" = render ] || fail "completion of 'lucent ren' gave '$words'"
    words=$(bash -c "source '$completion'; COMP_WORDS=(lucent render s.yaml --polygon-test a); COMP_CWORD=4; _lucent; echo \${COMPREPLY[*]}")
    [ "$words" = angle_sum ] || fail "completion of --polygon-test gave '$words'"
    # Renders the demo scene from the installed copy, away from the source and build trees.
    (cd "$root" && "$prefix/bin/lucent" render "$prefix/share/lucent/scenes/whitted.yaml" \
        -o "$root/demo.png" --width 64 -q) || fail "the installed lucent did not render the demo"
    [ -s "$root/demo.png" ] || fail "no image"
    rm "$root/demo.png"
    # The viewer is a module the program loads from ../lib/lucent/: it must be installed there.
    if [ -f "$build/lib/lucent/lucent-serve.so" ]; then
        [ -f "$prefix/lib/lucent/lucent-serve.so" ] || fail "no viewer module in $prefix/lib/lucent"
        local served
        served=$(cd "$root" && timeout 3 "$prefix/bin/lucent" serve \
            "$prefix/share/lucent/scenes/whitted.yaml" --port 0 2>&1 || true)
        case "$served" in
            *"serving "*) ;;
            *) fail "the installed lucent serve did not start: $served" ;;
        esac
    fi
    "$prefix/bin/lucent" --version | grep -Eq '^lucent [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]{12}|unknown),' ||
        fail "--version: $("$prefix/bin/lucent" --version)"
}

if [ $# -lt 2 ]; then
    DESTDIR="$root/destdir" cmake --install "$build" --prefix /opt/lucent >/dev/null
    check_tree "$root/destdir/opt/lucent"
    echo "install_test: ok"
    exit 0
fi

# The .deb of `make package` (which runs this with it): its Depends, then its files unpacked.
deb=$2
depends=$(dpkg-deb -f "$deb" Depends)
# Every library the program links, found by dpkg -S, is a Depends.
for lib in $(objdump -p "$build/lucent" | awk '/NEEDED/ { print $2 }'); do
    # ldd names the dynamic loader by its path ("/lib64/ld-linux-x86-64.so.2 (0x...)").
    path=$(ldd "$build/lucent" |
           awk -v lib="$lib" '$1 == lib { print $3 } $1 ~ "/" lib "$" { print $1 }')
    package=$(dpkg -S "$path" 2>/dev/null || dpkg -S "$(readlink -f "$path")" 2>/dev/null)
    package=$(echo "$package" | head -1 | cut -d: -f1)
    [ -n "$package" ] || fail "no Debian package holds $lib"
    case ", $depends" in *", $package "* | *", $package,"*) ;; *) fail "Depends lacks $package ($lib): $depends" ;; esac
done
# The libraries opened when first used (core/shared_library.h), which no NEEDED names: assimp
# (PLY, STL, glTF) and OpenEXR (EXR images) are Depends, Embree (--accel embree) a Recommends.
for package in libassimp5 libopenexr-3-1-30; do
    case ", $depends," in
        *", $package,"* | *", $package "*) ;;
        *) fail "Depends lacks $package: $depends" ;;
    esac
done
recommends=$(dpkg-deb -f "$deb" Recommends)
if grep -q "LUCENT_WITH_EMBREE:BOOL=ON" "$build/CMakeCache.txt"; then
    case "$recommends" in
        *libembree3-3*) ;;
        *) fail "Recommends lacks libembree3-3: $recommends" ;;
    esac
fi
dpkg -x "$deb" "$root/unpacked"
check_tree "$root/unpacked/usr"
echo "install_test: $deb ok; Depends: $depends"
