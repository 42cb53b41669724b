// SPDX-License-Identifier: MIT
// Warping functions: disk, hemisphere, sphere, cone, Phong lobe, triangle and spherical rectangle.
#include "lucent/core/sampling.h"

#include <algorithm>
#include <cmath>

namespace lucent {
namespace {

constexpr double kPiDouble = 3.14159265358979323846;

inline float safe_sqrt(float v) { return std::sqrt(std::max(v, 0.0f)); }
inline double safe_sqrt(double v) { return std::sqrt(std::max(v, 0.0)); }

// A direction from the sine and cosine of its polar angle and its azimuth.
inline Vector3f spherical_direction(float sin_theta, float cos_theta, float phi) {
    return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

// Minimal double-precision 3-vector for the spherical rectangle's setup.
struct Vec3d {
    double x = 0, y = 0, z = 0;
};
inline Vec3d to_double(const Vector3f& v) { return {v.x, v.y, v.z}; }
inline Vec3d sub(const Point3f& a, const Point3f& b) {
    // Exact: the difference of two floats is representable in double.
    return {double(a.x) - b.x, double(a.y) - b.y, double(a.z) - b.z};
}
inline double dot(const Vec3d& a, const Vec3d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Vec3d scale(const Vec3d& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double length(const Vec3d& a) { return std::sqrt(dot(a, a)); }
inline void store(const Vec3d& v, double* out) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

// Interior angle between two edge planes from the cosine of their normals' angle.
inline double interior_angle(double minus_cos) {
    return std::acos(std::clamp(minus_cos, -1.0, 1.0));
}

}  // namespace

Point2f sample_uniform_disk_concentric(Point2f u) {
    float ox = 2.0f * u.x - 1.0f, oy = 2.0f * u.y - 1.0f;
    if (ox == 0.0f && oy == 0.0f) return {0.0f, 0.0f};
    float r, theta;
    if (std::fabs(ox) > std::fabs(oy)) {
        r = ox;
        theta = (kPi / 4.0f) * (oy / ox);
    } else {
        r = oy;
        theta = kPi / 2.0f - (kPi / 4.0f) * (ox / oy);
    }
    return {r * std::cos(theta), r * std::sin(theta)};
}

// sin and cos of a in [-pi/4, pi/4] by their Taylor polynomials (errors below 2e-9, under float's
// rounding): several times cheaper than libm's sincosf, on the path tracer's every bounce.
inline void sin_cos_quarter(float a, float* sin_a, float* cos_a) {
    float a2 = a * a;
    *sin_a = a * (1 - a2 * (1.0f / 6) * (1 - a2 * (1.0f / 20) * (1 - a2 * (1.0f / 42) *
                                                                      (1 - a2 * (1.0f / 72)))));
    *cos_a = 1 - a2 * 0.5f * (1 - a2 * (1.0f / 12) * (1 - a2 * (1.0f / 30) *
                                                           (1 - a2 * (1.0f / 56) *
                                                                    (1 - a2 * (1.0f / 90)))));
}

Vector3f sample_cosine_hemisphere(Point2f u) {
    // Malley's method on Shirley and Chiu's concentric disk, with the angle's sine and cosine
    // from polynomials: the angle never leaves [-pi/4, pi/4] of its octant's axis.
    float ox = 2.0f * u.x - 1.0f, oy = 2.0f * u.y - 1.0f;
    if (ox == 0.0f && oy == 0.0f) return {0.0f, 0.0f, 1.0f};
    // The octant by selects, not a branch: it is a coin toss for every bounce, and mispredicted
    // half the time. Either way the same operations as the two branches had.
    const bool x_major = std::fabs(ox) > std::fabs(oy);
    const float r = x_major ? ox : oy;
    float s, c;
    sin_cos_quarter((kPi / 4.0f) * ((x_major ? oy : ox) / r), &s, &c);
    // Near the y axis theta = pi/2 - b: cos(theta) = sin(b), sin(theta) = cos(b).
    const Point2f d = {r * (x_major ? c : s), r * (x_major ? s : c)};
    return {d.x, d.y, safe_sqrt(1.0f - d.x * d.x - d.y * d.y)};
}

float cosine_hemisphere_pdf(float cos_theta) { return cos_theta > 0.0f ? cos_theta / kPi : 0.0f; }

Vector3f sample_uniform_hemisphere(Point2f u) {
    // sin^2 = 1 - (1 - u)^2 = u (2 - u), without cancellation near the pole.
    float cos_theta = 1.0f - u.x;
    return spherical_direction(safe_sqrt(u.x * (2.0f - u.x)), cos_theta, 2.0f * kPi * u.y);
}

float uniform_hemisphere_pdf() { return 1.0f / (2.0f * kPi); }

Vector3f sample_uniform_sphere(Point2f u) {
    // z = 1 - 2u, so sin^2 = 1 - z^2 = 4 u (1 - u), exact near both poles.
    float cos_theta = 1.0f - 2.0f * u.x;
    float sin_theta = 2.0f * safe_sqrt(u.x * (1.0f - u.x));
    return spherical_direction(sin_theta, cos_theta, 2.0f * kPi * u.y);
}

float uniform_sphere_pdf() { return 1.0f / (4.0f * kPi); }

Vector3f sample_uniform_cone(Point2f u, float cos_theta_max) {
    cos_theta_max = clamp(cos_theta_max, -1.0f, 1.0f);
    // Work with 1 - cos, which keeps its precision for the narrow cones of distant spheres.
    float one_minus_cos = u.x * (1.0f - cos_theta_max);
    float sin_theta = safe_sqrt(one_minus_cos * (2.0f - one_minus_cos));
    return spherical_direction(sin_theta, 1.0f - one_minus_cos, 2.0f * kPi * u.y);
}

float uniform_cone_pdf(float cos_theta_max) {
    return 1.0f / (2.0f * kPi * (1.0f - clamp(cos_theta_max, -1.0f, 1.0f)));
}

Vector3f sample_phong_lobe(Point2f u, float exponent) {
    float n = std::max(exponent, 0.0f);
    // cos = u^(1/(n+1)); via log/expm1 so that 1 - cos stays accurate for large exponents, and
    // u = 0 gives log = -inf, cos = 0, 1 - cos = 1 (the horizon) rather than a NaN.
    float t = std::log(u.x) / (n + 1.0f);
    float cos_theta = std::exp(t);
    float one_minus_cos = -std::expm1(t);
    float sin_theta = safe_sqrt(one_minus_cos * (1.0f + cos_theta));
    return spherical_direction(sin_theta, cos_theta, 2.0f * kPi * u.y);
}

float phong_lobe_pdf(float cos_theta, float exponent) {
    if (cos_theta <= 0.0f) return 0.0f;
    float n = std::max(exponent, 0.0f);
    return (n + 1.0f) / (2.0f * kPi) * std::pow(std::min(cos_theta, 1.0f), n);
}

Point2f sample_uniform_triangle(Point2f u) {
    float b0, b1;
    if (u.x < u.y) {
        b0 = u.x / 2.0f;
        b1 = u.y - b0;
    } else {
        b1 = u.y / 2.0f;
        b0 = u.x - b1;
    }
    return {b0, b1};
}

SphericalRectangle make_spherical_rectangle(const Point3f& ref, const Point3f& corner,
                                            const Vector3f& edge_u, const Vector3f& edge_v) {
    SphericalRectangle rect;
    rect.ref[0] = ref.x;
    rect.ref[1] = ref.y;
    rect.ref[2] = ref.z;
    rect.corner = corner;
    rect.edge_u = edge_u;
    rect.edge_v = edge_v;
    if (!is_finite(ref) || !is_finite(corner) || !is_finite(edge_u) || !is_finite(edge_v)) {
        return rect;
    }

    Vec3d eu = to_double(edge_u), ev = to_double(edge_v);
    double len_u = length(eu), len_v = length(ev);
    Vec3d normal = cross(eu, ev);
    double len_n = length(normal);
    if (!(len_u > 0) || !(len_v > 0) || !(len_n > 0)) return rect;
    Vec3d x = scale(eu, 1.0 / len_u);
    Vec3d z = scale(normal, 1.0 / len_n);
    Vec3d y = cross(z, x);

    Vec3d d = sub(corner, ref);
    double x0 = dot(d, x), y0 = dot(d, y), z0 = dot(d, z);
    // The inputs carry float rounding: a reference point within a few ulps of the plane is in it.
    double extent = std::max({double(max_abs(ref)), double(max_abs(corner)), len_u, len_v});
    if (std::fabs(z0) <= 4.0 * double(kFloatEpsilon) * extent) return rect;
    if (z0 > 0) {
        z0 = -z0;
        z = scale(z, -1.0);
    }
    double x1 = x0 + len_u, y1 = y0 + len_v;

    // Edge-plane normals n0..n3 (Urena et al. eq. 3): their components written out, since all four
    // vertices share z0; each is divided by its length.
    double z0sq = z0 * z0;
    double l0 = std::sqrt(z0sq + y0 * y0);             // n0 = (0, z0, -y0)
    double l1 = std::sqrt(z0sq + x1 * x1);             // n1 = (-z0, 0, x1)
    double l2 = std::sqrt(z0sq + y1 * y1);             // n2 = (0, -z0, y1)
    double l3 = std::sqrt(z0sq + x0 * x0);             // n3 = (z0, 0, -x0)
    double g0 = interior_angle(y0 * x1 / (l0 * l1));   // -dot(n0, n1)
    double g1 = interior_angle(-x1 * y1 / (l1 * l2));  // -dot(n1, n2)
    double g2 = interior_angle(x0 * y1 / (l2 * l3));   // -dot(n2, n3)
    double g3 = interior_angle(-x0 * y0 / (l3 * l0));  // -dot(n3, n0)
    double k = 2.0 * kPiDouble - g2 - g3;
    double solid = g0 + g1 - k;
    if (!std::isfinite(solid) || solid < kMinRectangleSolidAngle) return rect;

    store(x, rect.x_axis);
    store(y, rect.y_axis);
    store(z, rect.z_axis);
    rect.x0 = x0;
    rect.x1 = x1;
    rect.y0 = y0;
    rect.y1 = y1;
    rect.z0 = z0;
    rect.b0 = -y0 / l0;
    rect.b1 = y1 / l2;
    rect.k = k;
    rect.solid_angle = solid;
    return rect;
}

float solid_angle(const SphericalRectangle& rect) { return float(rect.solid_angle); }

Point3f sample_spherical_rectangle(const SphericalRectangle& rect, Point2f u) {
    if (!(rect.solid_angle > 0)) return rect.corner + rect.edge_u * u.x + rect.edge_v * u.y;
    const double x0 = rect.x0, x1 = rect.x1, y0 = rect.y0, y1 = rect.y1, z0 = rect.z0;
    const double b0 = rect.b0, b1 = rect.b1;

    // The area (solid angle) up to au fixes the x coordinate: cu = cos of the angle at which the
    // plane x = xu cuts the sphere. Urena et al. write cu = sign(fu) / sqrt(fu^2 + b0^2) with
    // fu = (cos(au) b0 - b1) / sin(au); multiplying through by sin(au) avoids dividing by zero at
    // au = pi.
    double au = double(u.x) * rect.solid_angle + rect.k;
    double numerator = std::cos(au) * b0 - b1;
    double sin_au = std::sin(au);
    double denominator = std::sqrt(numerator * numerator + b0 * b0 * sin_au * sin_au);
    double cu = denominator > 0 ? std::copysign(1.0, numerator) * sin_au / denominator : 0.0;
    cu = std::clamp(cu, -1.0, 1.0);
    double sin_cu = safe_sqrt(1.0 - cu * cu);
    double xu = sin_cu > 0 ? -(cu * z0) / sin_cu : (cu * z0 < 0 ? x1 : x0);
    xu = std::clamp(xu, x0, x1);

    // The v coordinate is uniform in h = sin of the elevation along the chosen x = xu strip.
    double dist = std::sqrt(xu * xu + z0 * z0);
    double h0 = y0 / std::sqrt(dist * dist + y0 * y0);
    double h1 = y1 / std::sqrt(dist * dist + y1 * y1);
    double hv = h0 + double(u.y) * (h1 - h0);
    double hv2 = hv * hv;
    double yv = hv2 < 1.0 - 1e-14 ? hv * dist / std::sqrt(1.0 - hv2) : (hv > 0 ? y1 : y0);
    yv = std::clamp(yv, y0, y1);

    const double* ax = rect.x_axis;
    const double* ay = rect.y_axis;
    const double* az = rect.z_axis;
    return {float(rect.ref[0] + xu * ax[0] + yv * ay[0] + z0 * az[0]),
            float(rect.ref[1] + xu * ax[1] + yv * ay[1] + z0 * az[1]),
            float(rect.ref[2] + xu * ax[2] + yv * ay[2] + z0 * az[2])};
}

AliasTable::AliasTable(const std::vector<float>& weights) {
    double total = 0;
    for (float w : weights) total += std::max(0.0f, w);
    if (!(total > 0)) return;
    size_t n = weights.size();
    m_pmf.resize(n);
    m_threshold.assign(n, 1.0f);
    m_alias.resize(n);
    std::vector<double> scaled(n);
    std::vector<uint32_t> small, large;
    for (size_t i = 0; i < n; ++i) {
        m_pmf[i] = float(std::max(0.0f, weights[i]) / total);
        scaled[i] = std::max(0.0f, weights[i]) / total * n;
        m_alias[i] = uint32_t(i);
        (scaled[i] < 1 ? small : large).push_back(uint32_t(i));
    }
    // Each small bin is topped up from a large one, which may then become small.
    while (!small.empty() && !large.empty()) {
        uint32_t s = small.back(), l = large.back();
        small.pop_back();
        m_threshold[s] = float(scaled[s]);
        m_alias[s] = l;
        scaled[l] -= 1 - scaled[s];
        if (scaled[l] < 1) {
            large.pop_back();
            small.push_back(l);
        }
    }
    // What is left is full up to rounding.
    for (uint32_t i : small) m_threshold[i] = 1;
    for (uint32_t i : large) m_threshold[i] = 1;
}

uint32_t AliasTable::sample(float u) const {
    float scaled = u * float(m_pmf.size());
    uint32_t bin = std::min(uint32_t(scaled), uint32_t(m_pmf.size() - 1));
    float rest = scaled - float(bin);
    return rest < m_threshold[bin] ? bin : m_alias[bin];
}

}  // namespace lucent
