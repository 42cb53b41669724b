// SPDX-License-Identifier: MIT
#include "lucent/scene/animation.h"

#include <algorithm>
#include <cassert>

namespace lucent {

void KeyTrack::add(double frame, std::vector<float> values) {
    assert(m_keys.empty() || (frame > m_keys.back().frame &&
                              values.size() == m_keys.back().values.size()));
    m_keys.push_back({frame, std::move(values)});
}

std::vector<float> KeyTrack::at(double frame, Interpolation how) const {
    if (m_keys.empty()) return {};
    if (frame <= m_keys.front().frame) return m_keys.front().values;
    if (frame >= m_keys.back().frame) return m_keys.back().values;
    // The segment [k, k + 1] that holds the frame.
    size_t k = std::upper_bound(m_keys.begin(), m_keys.end(), frame,
                                [](double f, const Key& key) { return f < key.frame; }) -
               m_keys.begin() - 1;
    const Key &a = m_keys[k], &b = m_keys[k + 1];
    const double h = b.frame - a.frame, t = (frame - a.frame) / h;
    std::vector<float> out(a.values.size());
    if (how == Interpolation::Linear) {
        for (size_t i = 0; i < out.size(); ++i)
            out[i] = float(a.values[i] + t * (double(b.values[i]) - a.values[i]));
        return out;
    }
    // Cubic Hermite with finite-difference slopes (central inside, one-sided at the ends), in
    // values per frame; it reproduces straight-line keys exactly.
    auto slope = [&](size_t j, size_t i) {
        size_t lo = j > 0 ? j - 1 : j, hi = j + 1 < m_keys.size() ? j + 1 : j;
        return (double(m_keys[hi].values[i]) - m_keys[lo].values[i]) /
               (m_keys[hi].frame - m_keys[lo].frame);
    };
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
                 h11 = t3 - t2;
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = float(h00 * a.values[i] + h10 * h * slope(k, i) + h01 * b.values[i] +
                       h11 * h * slope(k + 1, i));
    return out;
}

}  // namespace lucent
