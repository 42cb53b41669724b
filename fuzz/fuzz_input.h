// SPDX-License-Identifier: MIT
// What the fuzz targets share: the input as a file (the mesh readers take paths), and the one
// exception type a reader may throw for bad input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lucent/core/error.h"

namespace lucent::fuzz {

/// Writes the input to a file of this process with the given extension; returns its path.
inline std::string input_file(const uint8_t* data, size_t size, const char* extension) {
    static const std::string path =
        "/tmp/lucent-fuzz-" + std::to_string(::getpid()) + "." + extension;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    return path;
}

/// Runs a reader on the input: lucent::Error is the expected answer to bad input; any other
/// exception escapes, and libFuzzer reports it as a crash.
template <typename F>
int run_reader(F&& read) {
    try {
        read();
    } catch (const Error&) {
    }
    return 0;
}

}  // namespace lucent::fuzz
