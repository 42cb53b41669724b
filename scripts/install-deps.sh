#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages Lucent needs to build and test, only those that are missing.
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config
    libgtest-dev libyaml-cpp-dev libcli11-dev libfmt-dev libstb-dev
    libtinyobjloader-dev libembree-dev libtbb-dev zlib1g-dev libassimp-dev
    libopenexr-dev libopenmpi-dev openmpi-bin libxxhash-dev nlohmann-json3-dev
    pybind11-dev python3-dev python3-numpy python3-pytest
    libcpp-httplib-dev chromium python3-websocket
    dpkg-dev  # dpkg-shlibdeps: the .deb's Depends (make package)
)
# `install-deps.sh --fuzz` (make fuzz) adds clang and its libFuzzer runtime; the normal build
# and tests never need them.
if [ "${1:-}" = "--fuzz" ]; then
    packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
    sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
if ! "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; then
    "${sudo_cmd[@]}" apt-get update
    "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi
