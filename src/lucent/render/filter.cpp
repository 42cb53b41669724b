// SPDX-License-Identifier: MIT
// Box, tent, Gaussian and Mitchell-Netravali profiles.
#include "lucent/render/filter.h"

#include <algorithm>
#include <cmath>

namespace lucent {
namespace {

// Mitchell and Netravali (SIGGRAPH 1988) with B = C = 1/3, the pair they recommend; the
// cubic is defined on |x| < 2 and stretched to the filter's radius.
float mitchell_1d(float x) {
    constexpr float b = 1.0f / 3, c = 1.0f / 3;
    x = std::fabs(x);
    if (x < 1)
        return ((12 - 9 * b - 6 * c) * x * x * x + (-18 + 12 * b + 6 * c) * x * x + (6 - 2 * b)) /
               6;
    if (x < 2)
        return ((-b - 6 * c) * x * x * x + (6 * b + 30 * c) * x * x + (-12 * b - 48 * c) * x +
                (8 * b + 24 * c)) /
               6;
    return 0;
}

}  // namespace

bool parse_filter_kind(const std::string& name, FilterKind* kind) {
    if (name == "box") *kind = FilterKind::Box;
    else if (name == "tent") *kind = FilterKind::Tent;
    else if (name == "gaussian") *kind = FilterKind::Gaussian;
    else if (name == "mitchell") *kind = FilterKind::Mitchell;
    else return false;
    return true;
}

const char* filter_name(FilterKind kind) {
    switch (kind) {
        case FilterKind::Box: return "box";
        case FilterKind::Tent: return "tent";
        case FilterKind::Gaussian: return "gaussian";
        case FilterKind::Mitchell: return "mitchell";
    }
    return "?";
}

float default_filter_radius(FilterKind kind) {
    switch (kind) {
        case FilterKind::Box: return 0.5f;  // the pixel's own square
        case FilterKind::Tent: return 1.0f;
        case FilterKind::Gaussian: return 1.5f;  // three standard deviations of 0.5 pixel
        case FilterKind::Mitchell: return 2.0f;
    }
    return 0.5f;
}

Filter make_filter(FilterKind kind, float radius) {
    return Filter{kind, radius > 0 ? radius : default_filter_radius(kind)};
}

float Filter::evaluate_1d(float x) const {
    float ax = std::fabs(x);
    // Support (-radius, radius]: with radius 0.5 a sample on a pixel border counts for exactly
    // one pixel, the one whose centre is half a pixel before it.
    if (ax > radius || x == -radius) return 0;
    switch (kind) {
        case FilterKind::Box: return 1;
        case FilterKind::Tent: return 1 - ax / radius;
        case FilterKind::Gaussian: {
            // Shifted to reach zero at the radius instead of jumping there.
            float sigma = radius / 3;
            auto g = [&](float v) { return std::exp(-v * v / (2 * sigma * sigma)); };
            return std::max(0.0f, g(ax) - g(radius));
        }
        case FilterKind::Mitchell: return mitchell_1d(2 * x / radius);
    }
    return 0;
}

FilterTable::FilterTable(const Filter& filter)
    : m_radius(filter.radius),
      m_scale(kEntries / filter.radius),
      m_box(filter.kind == FilterKind::Box),
      m_values(kEntries + 1) {
    for (int i = 0; i <= kEntries; ++i) m_values[i] = filter.evaluate_1d(i / m_scale);
    m_values[kEntries] = filter.kind == FilterKind::Box ? 1 : 0;
}

}  // namespace lucent
