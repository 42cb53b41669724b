// SPDX-License-Identifier: MIT
// Latitude-longitude environment maps: bilinear lookups and importance sampling by a
// piecewise-constant density over the texels (pbrt-v4's ImageInfiniteLight, in equal-angle rows).
#include "lucent/scene/environment.h"

#include <algorithm>
#include <cmath>

#include "lucent/core/math.h"
#include "lucent/core/sampling.h"

namespace lucent {

Point2f latlong_coordinates(const Vector3f& d) {
    float theta = std::acos(std::clamp(d.y, -1.0f, 1.0f));
    float u = 0.5f + std::atan2(d.x, -d.z) * (0.5f / kPi);
    u -= std::floor(u);
    return {std::min(u, 0x1.fffffep-1f), std::min(theta / kPi, 0x1.fffffep-1f)};
}

Vector3f latlong_direction(Point2f uv) {
    float theta = kPi * uv.y, alpha = 2 * kPi * (uv.x - 0.5f);
    float sin_theta = std::sin(theta);
    return {sin_theta * std::sin(alpha), std::cos(theta), -sin_theta * std::cos(alpha)};
}

Environment::Environment(const Film& map, float rotation_degrees, float intensity)
    : m_width(map.width()), m_height(map.height()) {
    m_cos = std::cos(radians(rotation_degrees));
    m_sin = std::sin(radians(rotation_degrees));
    m_texels.reserve(map.pixels().size());
    for (const Color& c : map.pixels()) m_texels.push_back(c * intensity);
    // Each texel's weight is the brightest luminance of its 3 x 3 neighbourhood, so that every
    // direction where the bilinear lookup is not black can be sampled; rows shrink by sin theta.
    std::vector<float> lum(m_texels.size()), weight(m_texels.size());
    for (size_t i = 0; i < m_texels.size(); ++i) lum[i] = std::max(0.0f, luminance(m_texels[i]));
    for (int y = 0; y < m_height; ++y) {
        float sin_theta = std::sin(kPi * (y + 0.5f) / m_height);
        for (int x = 0; x < m_width; ++x) {
            float most = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int yy = std::clamp(y + dy, 0, m_height - 1);
                    int xx = (x + dx + m_width) % m_width;
                    most = std::max(most, lum[size_t(yy) * m_width + xx]);
                }
            weight[size_t(y) * m_width + x] = most * sin_theta;
        }
    }
    m_distribution = Distribution2D(weight.data(), m_width, m_height);
}

bool Environment::is_black() const {
    if (!has_map()) return m_constant.is_black();
    return std::all_of(m_texels.begin(), m_texels.end(),
                       [](const Color& c) { return c.is_black(); });
}

// World to map: the inverse of the map's turn about +Y.
Vector3f Environment::to_map(const Vector3f& d) const {
    return {m_cos * d.x - m_sin * d.z, d.y, m_sin * d.x + m_cos * d.z};
}

Vector3f Environment::from_map(const Vector3f& d) const {
    return {m_cos * d.x + m_sin * d.z, d.y, -m_sin * d.x + m_cos * d.z};
}

Color Environment::radiance(const Vector3f& d) const {
    if (!has_map()) return m_constant;
    Point2f uv = latlong_coordinates(to_map(d));
    // Texel centres sit at (i + 1/2) / size: wrap around in u, clamp at the poles in v.
    float fx = uv.x * m_width - 0.5f, fy = uv.y * m_height - 0.5f;
    int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    float tx = fx - x0, ty = fy - y0;
    int x1 = (x0 + 1) % m_width;
    x0 = (x0 + m_width) % m_width;
    int ya = std::clamp(y0, 0, m_height - 1), yb = std::clamp(y0 + 1, 0, m_height - 1);
    return (texel(x0, ya) * (1 - tx) + texel(x1, ya) * tx) * (1 - ty) +
           (texel(x0, yb) * (1 - tx) + texel(x1, yb) * tx) * ty;
}

bool Environment::sample(Point2f u, Vector3f* wi, Color* L, float* pdf) const {
    if (!has_map()) {
        *wi = sample_uniform_sphere(u);
        *L = m_constant;
        *pdf = uniform_sphere_pdf();
        return true;
    }
    float map_pdf = 0;
    Point2f uv = m_distribution.sample(u, &map_pdf);
    float sin_theta = std::sin(kPi * uv.y);
    if (!(map_pdf > 0) || !(sin_theta > 0)) return false;
    // The map's unit square covers 2 pi in phi and pi in theta: dω = 2 pi^2 sin theta du dv.
    *pdf = map_pdf / (2 * kPi * kPi * sin_theta);
    *wi = from_map(latlong_direction(uv));
    *L = radiance(*wi);
    return true;
}

float Environment::pdf(const Vector3f& wi) const {
    if (!has_map()) return uniform_sphere_pdf();
    Vector3f d = to_map(wi);
    // From x and z, not 1 - y^2, which cancels near the poles.
    float sin_theta = std::sqrt(d.x * d.x + d.z * d.z);
    if (!(sin_theta > 0)) return 0;
    return m_distribution.pdf(latlong_coordinates(d)) / (2 * kPi * kPi * sin_theta);
}

float Environment::luminance_integral() const {
    if (!has_map()) return 4 * kPi * luminance(m_constant);
    double sum = 0;
    for (int y = 0; y < m_height; ++y) {
        double row = 0;
        for (int x = 0; x < m_width; ++x) row += luminance(texel(x, y));
        // A row's solid angle: 2 pi (cos theta0 - cos theta1).
        double t0 = kPi * y / m_height, t1 = kPi * (y + 1) / m_height;
        sum += row / m_width * 2 * kPi * (std::cos(t0) - std::cos(t1));
    }
    return float(sum);
}

}  // namespace lucent
