// SPDX-License-Identifier: MIT
// A progress bar with an estimate of the time left, drawn on stderr while tiles finish.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>

namespace lucent {

/// Counts finished work items; when enabled, redraws at most ten times a second.
class ProgressBar {
public:
    ProgressBar(int total, bool enabled) : m_total(total), m_enabled(enabled) {}

    /// One more item is done (thread-safe; never blocks on the drawing).
    void tick();
    /// Draws the full bar and ends its line.
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    void draw(int done, Clock::time_point now);

    int m_total;
    bool m_enabled;
    std::atomic<int> m_done{0};
    std::mutex m_mutex;
    Clock::time_point m_start = Clock::now();
    Clock::time_point m_last = m_start;
};

}  // namespace lucent
