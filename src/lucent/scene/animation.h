// SPDX-License-Identifier: MIT
// Keyframes: values given at some frames and interpolated in between, channel by channel, as an
// animator's curves are. A camera's position and a shape's transform steps are such tracks.
#pragma once

#include <cstddef>
#include <vector>

namespace lucent {

/// How a track passes from key to key: straight lines, or a cubic through the keys with the
/// slope of its neighbours (a Catmull-Rom spline, for uneven key spacing too), so that the motion
/// has no kink at a key.
enum class Interpolation { Linear, Smooth };

/// Keys of a few numbers each (a point, an angle, a transform step's arguments), in frame order.
class KeyTrack {
public:
    /// Adds a key; frames must increase from key to key and every key has the same count of
    /// values (the reader checks both and reports where).
    void add(double frame, std::vector<float> values);
    bool empty() const { return m_keys.empty(); }
    size_t size() const { return m_keys.size(); }
    double first_frame() const { return m_keys.front().frame; }
    double last_frame() const { return m_keys.back().frame; }

    /// The values at `frame`: the first key's before it, the last key's after it.
    std::vector<float> at(double frame, Interpolation how) const;

private:
    struct Key {
        double frame;
        std::vector<float> values;
    };
    std::vector<Key> m_keys;
};

}  // namespace lucent
