// SPDX-License-Identifier: MIT
// Drawing of the progress bar.
#include "lucent/render/progress.h"

#include <cstdio>

namespace lucent {

void ProgressBar::tick() {
    int done = ++m_done;
    if (!m_enabled) return;
    std::unique_lock lock(m_mutex, std::try_to_lock);
    if (!lock.owns_lock()) return;
    auto now = Clock::now();
    if (done < m_total && now - m_last < std::chrono::milliseconds(100)) return;
    m_last = now;
    draw(done, now);
}

void ProgressBar::finish() {
    if (!m_enabled) return;
    std::lock_guard lock(m_mutex);
    draw(m_total, Clock::now());
    std::fputc('\n', stderr);
}

void ProgressBar::draw(int done, Clock::time_point now) {
    double elapsed = std::chrono::duration<double>(now - m_start).count();
    double fraction = double(done) / m_total;
    double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    constexpr int kWidth = 40;
    char bar[kWidth + 1];
    int filled = static_cast<int>(fraction * kWidth);
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\rrendering [%s] %3d%%  %.1fs  ETA %.1fs ", bar,
                 static_cast<int>(fraction * 100), elapsed, eta);
    std::fflush(stderr);
}

}  // namespace lucent
