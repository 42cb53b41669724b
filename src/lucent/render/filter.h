// SPDX-License-Identifier: MIT
// Pixel reconstruction filters: how much a sample at an offset from a pixel's centre counts.
#pragma once

#include <string>
#include <vector>

namespace lucent {

enum class FilterKind { Box, Tent, Gaussian, Mitchell };

/// "box", "tent", "gaussian", "mitchell" -> kind; false for an unknown name.
bool parse_filter_kind(const std::string& name, FilterKind* kind);
const char* filter_name(FilterKind kind);

/// The radius each filter has unless told otherwise, in pixels.
float default_filter_radius(FilterKind kind);

/// A separable filter f(dx) f(dy) of finite support |dx|, |dy| < radius (pixels). The pixel's
/// value is sum f(x_i - c) L_i / sum f(x_i - c) over the samples near its centre c.
struct Filter {
    FilterKind kind = FilterKind::Box;
    float radius = 0.5f;

    /// The weight of a sample at (dx, dy) pixels from a pixel's centre; zero outside the support.
    float evaluate(float dx, float dy) const { return evaluate_1d(dx) * evaluate_1d(dy); }
    /// The one-dimensional profile.
    float evaluate_1d(float x) const;
};

/// The filter of that kind; radius <= 0 takes the kind's default.
Filter make_filter(FilterKind kind, float radius = 0);

/// The filter's profile tabulated for splatting: the exponentials of the Gaussian and the cubics
/// of Mitchell cost more than the rest of a sample's splat. Linear interpolation between 256
/// entries is within 5e-5 of the exact profile; the box stays exact.
class FilterTable {
public:
    explicit FilterTable(const Filter& filter);
    float radius() const { return m_radius; }
    /// evaluate_1d of the filter, from the table.
    float evaluate_1d(float x) const {
        float ax = x < 0 ? -x : x;
        if (ax > m_radius || x == -m_radius) return 0;
        if (m_box) return 1;
        float f = ax * m_scale;
        int i = static_cast<int>(f);
        if (i >= kEntries) return m_values[kEntries];
        float t = f - i;
        return m_values[i] + t * (m_values[i + 1] - m_values[i]);
    }

private:
    static constexpr int kEntries = 256;
    float m_radius, m_scale;
    bool m_box;
    std::vector<float> m_values;  // kEntries + 1 samples of the profile over [0, radius]
};

}  // namespace lucent
