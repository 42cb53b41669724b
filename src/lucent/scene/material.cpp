// SPDX-License-Identifier: MIT
// Fresnel's equations.
#include "lucent/scene/material.h"

#include <algorithm>
#include <cmath>

namespace lucent {

float roughness_to_exponent(float roughness) {
    if (roughness <= 0) return 0;
    // At least 1e-3 so that a roughness of 1 still leans towards the mirror direction.
    return std::max(1e-3f, 2 / (roughness * roughness) - 2);
}

float fresnel_dielectric(float cos_i, float eta) {
    cos_i = std::fabs(cos_i);
    float sin2_t = eta * eta * std::max(0.0f, 1.0f - cos_i * cos_i);
    if (sin2_t >= 1) return 1;  // total internal reflection
    float cos_t = std::sqrt(1 - sin2_t);
    // eta = n_i / n_t, so r_s = (n_i cos_i - n_t cos_t) / (n_i cos_i + n_t cos_t), scaled by n_t.
    float r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    float r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5f * (r_s * r_s + r_p * r_p);
}

Material with_weight_textures(const Material& m, const std::vector<Texture>& textures,
                              const TexCoord& tc) {
    Material textured = m;
    if (m.specular_texture >= 0)
        textured.specular = m.specular * evaluate(textures[m.specular_texture], tc);
    if (m.diffuse_texture >= 0)
        textured.diffuse = m.diffuse * evaluate_scalar(textures[m.diffuse_texture], tc);
    if (m.reflection_texture >= 0)
        textured.reflection = m.reflection * evaluate(textures[m.reflection_texture], tc);
    if (m.transmission_texture >= 0)
        textured.transmission = m.transmission * evaluate(textures[m.transmission_texture], tc);
    if (m.shininess_texture >= 0)
        textured.shininess = m.shininess * evaluate_scalar(textures[m.shininess_texture], tc);
    return textured;
}

Bsdf whitted_bsdf(const Material& m) {
    auto alpha_of = [](float exponent) {
        return exponent > 0 ? std::sqrt(2 / (exponent + 2)) : 0.0f;
    };
    Color kd = m.color * m.diffuse;
    if (m.is_transmissive()) {
        float a = alpha_of(m.transmission_exponent);
        return DielectricBsdf{m.ior > 0 ? m.ior : 1.5f, a, a, m.transmission};
    }
    if (!m.reflection.is_black() && kd.is_black()) {
        ConductorBsdf c;
        c.use_f0 = true;
        c.f0 = m.reflection;
        c.alpha_x = c.alpha_y = alpha_of(m.reflection_exponent);
        return c;
    }
    if (!m.reflection.is_black()) return PlasticBsdf{kd, 1.5f, alpha_of(m.reflection_exponent)};
    if (!m.specular.is_black()) return PlasticBsdf{kd, 1.5f, alpha_of(m.shininess)};
    return DiffuseBsdf{kd};
}

}  // namespace lucent
