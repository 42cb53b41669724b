// SPDX-License-Identifier: MIT
// What every benchmark times with: a steady clock and the median of runs (the machines are
// noisy, so no benchmark reports a mean).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace lucent::bench {

using Clock = std::chrono::steady_clock;

/// Seconds since t0.
inline double seconds(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The median; of an even count, the mean of the middle two.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace lucent::bench
