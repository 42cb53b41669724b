// SPDX-License-Identifier: MIT
// The anisotropic GGX (Trowbridge-Reitz) microfacet distribution with Smith shadowing and
// visible-normal sampling, and the Fresnel reflectances of dielectrics and conductors.
#pragma once

#include <algorithm>
#include <cmath>

#include "lucent/core/color.h"
#include "lucent/core/math.h"
#include "lucent/core/vector.h"

namespace lucent {

/// Widths below this (in both directions) make a GGX surface a perfect mirror or window.
inline constexpr float kGgxSmoothAlpha = 1e-3f;

/// Anisotropic GGX in the local frame (+z the macro normal): alpha_x along x, alpha_y along y.
/// Directions passed to the methods are unit; microfacet normals wm have wm.z > 0.
struct GgxDistribution {
    float alpha_x = 0, alpha_y = 0;

    /// A distribution of the given widths; a rough one keeps both widths above 1e-4 because D
    /// and Lambda divide by them (pbrt-v4 does the same).
    static GgxDistribution make(float alpha_x, float alpha_y) {
        GgxDistribution d{std::max(alpha_x, 0.0f), std::max(alpha_y, 0.0f)};
        if (!d.effectively_smooth()) {
            d.alpha_x = std::max(d.alpha_x, 1e-4f);
            d.alpha_y = std::max(d.alpha_y, 1e-4f);
        }
        return d;
    }

    /// True when the surface should be treated as a specular delta.
    bool effectively_smooth() const { return std::max(alpha_x, alpha_y) < kGgxSmoothAlpha; }

    /// Density of microfacet normals per unit solid angle, normalised so that the integral of
    /// D(wm) wm.z over the hemisphere is 1; 0 for wm.z <= 0.
    float d(const Vector3f& wm) const {
        if (!(wm.z > 0)) return 0;
        // For unit wm, cos^4 (1 + tan^2 (cos^2 phi / ax^2 + sin^2 phi / ay^2))^2 = e^2 below,
        // which avoids tan at the pole and the horizon.
        float x = wm.x / alpha_x, y = wm.y / alpha_y;
        float e = x * x + y * y + wm.z * wm.z;
        return 1.0f / (kPi * alpha_x * alpha_y * e * e);
    }

    /// Smith's auxiliary function: the projected area of back-facing microfacets over the
    /// projected area of the surface, for the direction w (infinite at the horizon).
    float lambda(const Vector3f& w) const {
        float z2 = w.z * w.z;
        if (z2 == 0) return kInfinity;
        float a2_tan2 = (alpha_x * alpha_x * w.x * w.x + alpha_y * alpha_y * w.y * w.y) / z2;
        return (std::sqrt(1.0f + a2_tan2) - 1.0f) * 0.5f;
    }

    /// Fraction of microfacets visible from w (Smith's masking).
    float g1(const Vector3f& w) const { return 1.0f / (1.0f + lambda(w)); }

    /// Height-correlated masking-shadowing of the pair (Heitz 2014).
    float g2(const Vector3f& wo, const Vector3f& wi) const {
        return 1.0f / (1.0f + lambda(wo) + lambda(wi));
    }

    /// Density of the normals visible from w, per unit solid angle of wm:
    /// G1(w) max(0, w.wm) D(wm) / |cos w|. For w below the surface, that of -w (the normals
    /// facing it), matching sample_visible_normal.
    float visible_normal_pdf(const Vector3f& w, const Vector3f& wm) const {
        if (w.z == 0) return 0;
        Vector3f wu = w.z < 0 ? -w : w;
        float cos_m = dot(wu, wm);
        if (!(cos_m > 0)) return 0;
        return g1(wu) * cos_m * d(wm) / wu.z;
    }

    /// A microfacet normal drawn with visible_normal_pdf(w, .) (Heitz 2018); for w below the
    /// surface, the normals visible from -w. The result has z >= 0 (z == 0 only at the limits).
    Vector3f sample_visible_normal(const Vector3f& w, Point2f u) const;
};

/// Unpolarised Fresnel reflectance of a dielectric interface, exact (pbrt-v4's FrDielectric).
/// eta = n_inside / n_outside and cos_i is the incident direction's cosine with the outward
/// normal: cos_i < 0 (light from inside) swaps the media. 1 under total internal reflection.
inline float dielectric_reflectance(float cos_i, float eta) {
    cos_i = clamp(cos_i, -1.0f, 1.0f);
    if (cos_i < 0) {
        eta = 1.0f / eta;
        cos_i = -cos_i;
    }
    float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0f) return 1.0f;
    float cos_t = std::sqrt(std::max(0.0f, 1.0f - sin2_t));
    float r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    float r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5f * (r_parallel * r_parallel + r_perpendicular * r_perpendicular);
}

/// Unpolarised Fresnel reflectance of a conductor of complex index eta + i k (relative to the
/// outside medium), exact (pbrt-v4's FrComplex); |cos_i| is used.
float conductor_reflectance(float cos_i, float eta, float k);

/// conductor_reflectance per RGB channel.
Color conductor_reflectance(float cos_i, const Color& eta, const Color& k);

/// Schlick's approximation f0 + (1 - f0)(1 - cos)^5, with cos clamped to [0, 1].
inline float schlick_reflectance(float cos_i, float f0) {
    float m = 1.0f - clamp(cos_i, 0.0f, 1.0f);
    float m2 = m * m;
    return f0 + (1.0f - f0) * (m2 * m2 * m);
}

/// schlick_reflectance per RGB channel.
inline Color schlick_reflectance(float cos_i, const Color& f0) {
    return {schlick_reflectance(cos_i, f0.r), schlick_reflectance(cos_i, f0.g),
            schlick_reflectance(cos_i, f0.b)};
}

/// Normal-incidence reflectance ((eta - 1) / (eta + 1))^2 of a dielectric of relative index eta.
inline float dielectric_f0(float eta) {
    float r = (eta - 1.0f) / (eta + 1.0f);
    return r * r;
}

/// Diffuse Fresnel reflectance Fdr = int_0^1 F(mu, eta) 2 mu dmu: dielectric_reflectance averaged
/// over cosine-distributed light arriving from outside (eta = n_inside / n_outside; eta < 1 is
/// the internal reflectance of a denser medium). d'Eon and Irving's fit (2011) for eta >= 1;
/// eta < 1 from it by 1 - Fdr(eta) = eta^2 (1 - Fdr(1 / eta)), which follows from reciprocity.
float diffuse_fresnel_reflectance(float eta);

}  // namespace lucent
