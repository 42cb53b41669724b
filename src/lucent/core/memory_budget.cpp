// SPDX-License-Identifier: MIT
// The memory limit: a process-wide setting, as the memory it guards is the process's.
#include "lucent/core/memory_budget.h"

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace lucent {
namespace {

std::atomic<uint64_t> g_limit{0};  // 0: the default (MemAvailable), read when asked

}  // namespace

uint64_t parse_byte_size(const std::string& text) {
    size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        throw std::invalid_argument("'" + text + "' is not a size (e.g. 512M, 4G)");
    }
    std::string unit = text.substr(used);
    for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (unit.size() > 1 && (unit.substr(1) == "B" || unit.substr(1) == "IB"))
        unit = unit.substr(0, 1);
    int power = -1;
    if (unit.empty() || unit == "B") power = 0;
    if (unit == "K") power = 1;
    if (unit == "M") power = 2;
    if (unit == "G") power = 3;
    if (unit == "T") power = 4;
    double bytes = value * std::pow(1024.0, power);
    if (power < 0 || !std::isfinite(value) || !(bytes >= 1) || bytes > 9e18)
        throw std::invalid_argument("'" + text + "' is not a size (e.g. 512M, 4G)");
    return static_cast<uint64_t>(bytes);
}

std::string format_bytes(uint64_t bytes) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    double v = double(bytes);
    int u = 0;
    while (v >= 1024 && u < 6) {
        v /= 1024;
        ++u;
    }
    if (u == 0) return fmt::format("{} bytes", bytes);
    return v < 10 ? fmt::format("{:.1f} {}", v, units[u]) : fmt::format("{:.0f} {}", v, units[u]);
}

uint64_t available_memory() {
    std::ifstream in("/proc/meminfo");
    std::string line;
    unsigned long long kib = 0;
    while (std::getline(in, line))
        if (std::sscanf(line.c_str(), "MemAvailable: %llu kB", &kib) == 1) return kib * 1024;
    return 0;
}

void set_memory_limit(uint64_t bytes) { g_limit = bytes; }

uint64_t memory_limit() {
    uint64_t limit = g_limit;
    if (limit > 0) return limit;
    uint64_t available = available_memory();
    return available > 0 ? available : std::numeric_limits<uint64_t>::max();
}

void check_memory(const SourceLoc& loc, const std::string& what, uint64_t bytes) {
    uint64_t limit = memory_limit();
    if (bytes <= limit) return;
    std::string bound = g_limit > 0
                            ? "--max-memory " + format_bytes(limit)
                            : "the " + format_bytes(limit) + " of memory available (see --max-memory)";
    throw Error(loc, fmt::format("{} needs {}, more than {}", what, format_bytes(bytes), bound));
}

}  // namespace lucent
