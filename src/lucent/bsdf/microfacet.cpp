// SPDX-License-Identifier: MIT
// GGX visible-normal sampling and the Fresnel reflectances that need more than a few lines.
#include "lucent/bsdf/microfacet.h"

#include <complex>

namespace lucent {

Vector3f GgxDistribution::sample_visible_normal(const Vector3f& w, Point2f u) const {
    // Stretch w into the configuration where the distribution is the hemisphere of radius 1.
    Vector3f vh{alpha_x * w.x, alpha_y * w.y, w.z};
    float len = length(vh);
    if (!(len > 0)) return {0, 0, 1};
    vh = vh / len;
    if (vh.z < 0) vh = -vh;

    // An orthonormal basis about vh (t1 horizontal), with a fallback at the pole.
    float len2 = vh.x * vh.x + vh.y * vh.y;
    Vector3f t1 = len2 > 0 ? Vector3f{-vh.y, vh.x, 0} / std::sqrt(len2) : Vector3f{1, 0, 0};
    Vector3f t2 = cross(vh, t1);

    // A point on the disk, then warped to the visible half of the projected hemisphere.
    float r = std::sqrt(u.x);
    float phi = 2.0f * kPi * u.y;
    float p1 = r * std::cos(phi), p2 = r * std::sin(phi);
    float s = 0.5f * (1.0f + vh.z);
    p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
    float pz = std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2));
    Vector3f nh = t1 * p1 + t2 * p2 + vh * pz;

    // Back to the ellipsoid configuration: normals transform with the inverse stretch.
    Vector3f wm{alpha_x * nh.x, alpha_y * nh.y, std::max(0.0f, nh.z)};
    float len_m = length(wm);
    if (!(len_m > 0)) return {0, 0, 1};
    return wm / len_m;
}

float conductor_reflectance(float cos_i, float eta, float k) {
    using Complex = std::complex<float>;
    cos_i = clamp(std::fabs(cos_i), 0.0f, 1.0f);
    Complex n(eta, k);
    float sin2_i = 1.0f - cos_i * cos_i;
    // Snell's law with a complex index gives a complex "cosine" of the transmitted angle.
    Complex sin2_t = sin2_i / (n * n);
    Complex cos_t = std::sqrt(Complex(1.0f) - sin2_t);
    Complex r_parallel = (n * cos_i - cos_t) / (n * cos_i + cos_t);
    Complex r_perpendicular = (cos_i - n * cos_t) / (cos_i + n * cos_t);
    float f = 0.5f * (std::norm(r_parallel) + std::norm(r_perpendicular));
    return std::isfinite(f) ? clamp(f, 0.0f, 1.0f) : 1.0f;
}

Color conductor_reflectance(float cos_i, const Color& eta, const Color& k) {
    return {conductor_reflectance(cos_i, eta.r, k.r), conductor_reflectance(cos_i, eta.g, k.g),
            conductor_reflectance(cos_i, eta.b, k.b)};
}

float diffuse_fresnel_reflectance(float eta) {
    if (!(eta > 0)) return 0;
    if (eta < 1) return 1.0f - eta * eta * (1.0f - diffuse_fresnel_reflectance(1.0f / eta));
    float e1 = 1.0f / eta, e2 = e1 * e1, e3 = e2 * e1, e4 = e3 * e1, e5 = e4 * e1;
    return 0.919317f - 3.4793f * e1 + 6.75335f * e2 - 7.80989f * e3 + 4.98554f * e4 - 1.36881f * e5;
}

}  // namespace lucent
