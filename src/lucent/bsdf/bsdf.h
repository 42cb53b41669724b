// SPDX-License-Identifier: MIT
// Physically based scattering functions in a local shading frame (+z the shading normal):
// the closed set of BSDFs the path tracer uses, as a variant of small value types.
#pragma once

#include <cstdint>
#include <variant>

#include "lucent/core/color.h"
#include "lucent/core/vector.h"

namespace lucent {

/// What a lobe does; a BSDF's flags are the union of its lobes'.
enum BsdfFlags : uint32_t {
    kBsdfReflection = 1u << 0,
    kBsdfTransmission = 1u << 1,
    kBsdfDiffuse = 1u << 2,
    kBsdfGlossy = 1u << 3,
    kBsdfSpecular = 1u << 4,  ///< A Dirac delta: f and pdf are 0 for any given pair of directions.
};

/// Which quantity a path carries: radiance from the camera, or importance from a light
/// (refraction scales radiance by 1/eta^2, importance not).
enum class TransportMode { Radiance, Importance };

/// One direction drawn from a BSDF. The path's throughput is multiplied by f |cos wi| / pdf.
/// For a specular lobe, pdf is the discrete probability of choosing it and f carries the delta's
/// weight divided by |cos wi| (pbrt's convention), so the same formula holds.
struct BsdfSample {
    Color f;
    Vector3f wi;         ///< Local frame, unit.
    float pdf = 0;       ///< Per unit solid angle, or the lobe's probability when specular.
    uint32_t flags = 0;  ///< The sampled lobe's flags.
    float eta = 1;       ///< n_transmitted / n_incident for a refraction, else 1.
    bool is_specular() const { return (flags & kBsdfSpecular) != 0; }
    bool is_transmission() const { return (flags & kBsdfTransmission) != 0; }
};

/// Lambert: f = reflectance / pi, sampled by the cosine.
struct DiffuseBsdf {
    Color reflectance{0.5f, 0.5f, 0.5f};
};

/// A metal: Fresnel of a complex index of refraction eta + i k (per RGB channel) over a GGX
/// distribution (smooth when alpha_x = alpha_y = 0); sampled by visible normals (Heitz 2018).
/// With use_f0, Fresnel is Schlick's with normal-incidence reflectance f0 instead (the
/// metallic-roughness model's metals, and Whitted's mirrors with constant kr).
struct ConductorBsdf {
    Color eta{0.2f, 0.92f, 1.1f};
    Color k{3.9f, 2.45f, 2.14f};
    bool use_f0 = false;
    Color f0{1, 1, 1};
    float alpha_x = 0, alpha_y = 0;  ///< GGX widths; 0: a perfect mirror.
};

/// Glass: Fresnel-weighted reflection and refraction of index eta (inside over outside), smooth or
/// rough (Walter et al. 2007), from either side, with total internal reflection.
struct DielectricBsdf {
    float eta = 1.5f;
    float alpha_x = 0, alpha_y = 0;
    Color tint{1, 1, 1};  ///< Scales the transmitted light (Whitted's kt colour).
};

/// A thin sheet of glass (a window): the inter-reflections of its two parallel faces summed;
/// transmitted rays go straight on.
struct ThinDielectricBsdf {
    float eta = 1.5f;
};

/// Diffuse base under a smooth or rough dielectric coat (Mitsuba's plastic / roughplastic).
struct PlasticBsdf {
    Color diffuse{0.5f, 0.5f, 0.5f};
    float eta = 1.5f;
    float alpha = 0;  ///< GGX width of the coat; 0: smooth.
};

/// glTF's metallic-roughness model: a dielectric specular (f0 = 0.04 for ior 1.5) over a diffuse
/// base_color, blended with a Schlick metal of f0 = base_color by `metallic`.
struct PrincipledBsdf {
    Color base_color{0.8f, 0.8f, 0.8f};
    float metallic = 0;
    float roughness = 0.5f;  ///< Perceptual; the GGX width is roughness^2.
    float eta = 1.5f;
    float transmission =
        0;  ///< Share of the dielectric part that is refracted (glTF KHR_materials_transmission).
};

using Bsdf = std::variant<DiffuseBsdf, ConductorBsdf, DielectricBsdf, ThinDielectricBsdf,
                          PlasticBsdf, PrincipledBsdf>;

/// The GGX width for a perceptual roughness in [0, 1] (alpha = roughness^2).
inline float roughness_to_alpha(float roughness) { return roughness * roughness; }

/// The lobes the BSDF has.
uint32_t bsdf_flags(const Bsdf& bsdf);

/// f(wo, wi) for unit directions in the local frame (0 for specular lobes).
Color bsdf_f(const Bsdf& bsdf, const Vector3f& wo, const Vector3f& wi,
             TransportMode mode = TransportMode::Radiance);

/// Density (solid angle) with which sample_bsdf picks wi given wo (0 for specular lobes).
float bsdf_pdf(const Bsdf& bsdf, const Vector3f& wo, const Vector3f& wi);

/// Draws wi given wo with the numbers uc (lobe choice) and u; false if nothing is scattered.
bool sample_bsdf(const Bsdf& bsdf, const Vector3f& wo, float uc, Point2f u, BsdfSample* sample,
                 TransportMode mode = TransportMode::Radiance);

/// A name for reports and `lucent explain`: "diffuse", "conductor", ...
const char* bsdf_name(const Bsdf& bsdf);

/// Named complex indices of refraction of metals (RGB): gold, silver, copper, aluminium, ...;
/// false for an unknown name.
bool conductor_preset(const char* name, Color* eta, Color* k);
/// The preset names conductor_preset knows, comma-separated, for error messages.
const char* conductor_preset_names();

}  // namespace lucent
