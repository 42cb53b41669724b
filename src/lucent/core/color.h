// SPDX-License-Identifier: MIT
// Linear RGB colour, the unit of radiance and reflectance throughout the renderer.
#pragma once

#include <algorithm>
#include <cmath>

namespace lucent {

/// Linear (not gamma-encoded) RGB triple.
struct Color {
    float r = 0, g = 0, b = 0;
    constexpr Color() = default;
    constexpr Color(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
    constexpr explicit Color(float v) : r(v), g(v), b(v) {}
    bool is_black() const { return r == 0 && g == 0 && b == 0; }
    float max_component() const { return std::max(r, std::max(g, b)); }
};

constexpr Color operator+(const Color& a, const Color& b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }
constexpr Color operator*(const Color& a, const Color& b) { return {a.r * b.r, a.g * b.g, a.b * b.b}; }
constexpr Color operator*(const Color& a, float s) { return {a.r * s, a.g * s, a.b * s}; }
constexpr Color operator*(float s, const Color& a) { return a * s; }
constexpr Color operator/(const Color& a, float s) { return {a.r / s, a.g / s, a.b / s}; }
inline Color& operator+=(Color& a, const Color& b) { return a = a + b; }
inline Color& operator*=(Color& a, const Color& b) { return a = a * b; }
/// Rec. 709 luminance of linear RGB.
constexpr float luminance(const Color& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

constexpr bool operator==(const Color& a, const Color& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
}

}  // namespace lucent
