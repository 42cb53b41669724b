// SPDX-License-Identifier: MIT
// The memory the big structures (film, meshes, BVH) may take: estimated before they are
// allocated, so that a scene too big for the machine is an error rather than a kill by the kernel.
#pragma once

#include <cstdint>
#include <string>

#include "lucent/core/error.h"

namespace lucent {

/// Bytes from a size such as "512M", "4G", "1.5T" or "100000" (K, M, G, T are powers of 1024;
/// an optional trailing "B" or "iB" is allowed). Throws std::invalid_argument otherwise.
uint64_t parse_byte_size(const std::string& text);

/// A size for people: "512 MiB", "4.0 GiB", "223 GiB".
std::string format_bytes(uint64_t bytes);

/// MemAvailable from /proc/meminfo, in bytes; 0 where it cannot be read.
uint64_t available_memory();

/// Sets the limit (--max-memory); 0 restores the default, the memory available now.
void set_memory_limit(uint64_t bytes);

/// The limit in bytes: --max-memory, else MemAvailable (no limit if that is unknown).
uint64_t memory_limit();

/// Throws Error at loc, "WHAT needs SIZE, more than --max-memory LIMIT", when the estimate
/// exceeds the limit.
void check_memory(const SourceLoc& loc, const std::string& what, uint64_t bytes);

}  // namespace lucent
