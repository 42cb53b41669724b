// SPDX-License-Identifier: MIT
// Runtime materials of Whitted's illumination model.
#pragma once

#include <vector>

#include "lucent/bsdf/bsdf.h"
#include "lucent/core/color.h"
#include "lucent/core/vector.h"
#include "lucent/scene/texture.h"

namespace lucent {

/// Whitted's model (see MaterialDesc for the meaning of each weight).
struct Material {
    Color color{1, 1, 1};
    int texture = -1;  ///< Index into Scene::textures, replacing color; -1 for none.
    int specular_texture = -1;  ///< Index into Scene::textures, scaling specular; -1 for none.
    int diffuse_texture = -1;   ///< Scales the diffuse weight by the texture's grey.
    int reflection_texture = -1;    ///< Scales the reflection weight.
    int transmission_texture = -1;  ///< Scales the transmission weight.
    int shininess_texture = -1;     ///< Scales the Phong exponent by the texture's grey.

    bool has_weight_textures() const {
        return specular_texture >= 0 || diffuse_texture >= 0 || reflection_texture >= 0 ||
               transmission_texture >= 0 || shininess_texture >= 0;
    }
    float ambient = 0.1f;
    float diffuse = 1;
    Color specular;
    float shininess = 32;
    Color reflection;
    Color transmission;
    float ior = 1;
    bool two_sided = true;
    bool fresnel = false;
    Color emission;
    /// Phong exponents of the lobes that reflected and refracted rays are sampled from, about
    /// the mirror and Snell directions; 0 means a perfect mirror or a clear refraction.
    float reflection_exponent = 0;
    float transmission_exponent = 0;

    bool is_transmissive() const { return !transmission.is_black(); }

    // Path tracing.
    /// The scattering function before textures: the material's own type, or Whitted's weights
    /// mapped onto one (docs/path-tracing.md).
    Bsdf bsdf;
    bool typed = false;             ///< Declared with a type: (a physically based material).
    bool emits_both_faces = false;  ///< Emission from the back face too (explicit two_sided).
    float roughness = 0;            ///< Perceptual roughness of the BSDF, for roughness_texture.
    int roughness_texture = -1;     ///< Scales roughness by the texture's grey.
    int metallic_texture = -1;      ///< Scales a principled material's metallic.
    int emission_texture = -1;      ///< Scales emission by the texture's colour.

    // Surface maps (surface_maps.h), for the path tracer.
    /// A tangent-space normal map (read as linear data, OpenGL's +y up); -1 for none.
    int normal_texture = -1;
    /// normal_texture is a height map instead, displacing the surface by normal_scale times its
    /// grey (in world units) along the normal (bump mapping, OBJ's map_Bump).
    bool normal_is_bump = false;
    float normal_scale = 1;     ///< Scales the map's x and y (glTF's scale), or the heights.
    int alpha_texture = -1;     ///< Coverage (evaluate_coverage) for cut-outs; -1 for none.
    float alpha = 1;            ///< Constant coverage, times alpha_texture's.
    float alpha_cutoff = 0.5f;  ///< Where the coverage is below this, the surface is not there.

    /// True if some of the surface may be cut out.
    bool has_cutout() const { return alpha_texture >= 0 || alpha < alpha_cutoff; }
};

/// The material with its weight textures (specular, diffuse, reflection, transmission,
/// shininess) applied at tc: what Whitted's shading, and the path tracer's mapping of it, see.
Material with_weight_textures(const Material& m, const std::vector<Texture>& textures,
                              const TexCoord& tc);

/// The BSDF Whitted's weights map to in path tracing (docs/path-tracing.md): transmitting
/// materials are glass, mirrors without diffuse are metals of reflectance kr, highlights or
/// mirrors over a diffuse colour are plastic, the rest Lambert; a Phong exponent n of a lobe or
/// highlight becomes the GGX width sqrt(2 / (n + 2)) (Walter et al. 2007).
Bsdf whitted_bsdf(const Material& m);

/// The Phong exponent of a lobe of the given roughness in [0, 1]: 2 / r^2 - 2, the exponent
/// whose lobe matches a Beckmann distribution of that roughness (Walter et al. 2007); 0 for r = 0.
float roughness_to_exponent(float roughness);

/// Fresnel reflectance of an unpolarised dielectric interface; eta = n_incident / n_transmitted.
float fresnel_dielectric(float cos_incident, float eta);

}  // namespace lucent
