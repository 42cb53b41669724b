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

}  // namespace lucent
