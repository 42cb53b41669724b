// SPDX-License-Identifier: MIT
// The BSDF models (Lambert, conductor, dielectric, thin dielectric, plastic, glTF principled) and
// the variant dispatch behind bsdf_f, bsdf_pdf and sample_bsdf.
#include "lucent/bsdf/bsdf.h"

#include <cctype>

#include "lucent/bsdf/microfacet.h"
#include "lucent/core/sampling.h"

namespace lucent {
namespace {

// Reflection lobes here are two-sided: a wo below the surface (wo.z < 0) sees the same lobe
// mirrored through the tangent plane, as in pbrt-v4. The helpers below evaluate them in the upper
// hemisphere after mirroring both directions.
inline Vector3f mirror_z(const Vector3f& v) { return {v.x, v.y, -v.z}; }
inline bool same_hemisphere(const Vector3f& a, const Vector3f& b) { return a.z * b.z > 0; }

inline float channel_mean(const Color& c) { return (c.r + c.g + c.b) * (1.0f / 3.0f); }
inline Color one_minus(const Color& c) { return {1.0f - c.r, 1.0f - c.g, 1.0f - c.b}; }
inline Color clamp_positive(const Color& c) {
    // Guards the no-negative, no-NaN promise against rounding in the callers' sums.
    auto fix = [](float v) { return v > 0 && std::isfinite(v) ? v : 0.0f; };
    return {fix(c.r), fix(c.g), fix(c.b)};
}
inline float clamp_positive(float v) { return v > 0 && std::isfinite(v) ? v : 0.0f; }

// wo mirrored about the unit normal n (both pointing away from the surface).
inline Vector3f reflect_about(const Vector3f& wo, const Vector3f& n) {
    return -wo + n * (2.0f * dot(wo, n));
}

// Refraction of wo (pointing away) through a surface of normal n and index eta = n_inside /
// n_outside, n's side being outside; wo on n's far side swaps the media. Returns the refracted
// direction (pointing away on the other side) and the relative index n_t / n_i; false under total
// internal reflection.
bool refract_about(const Vector3f& wo, Vector3f n, float eta, Vector3f* wi, float* etap) {
    float cos_i = dot(n, wo);
    if (cos_i < 0) {
        eta = 1.0f / eta;
        cos_i = -cos_i;
        n = -n;
    }
    float sin2_t = std::max(0.0f, 1.0f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0f) return false;
    float cos_t = std::sqrt(1.0f - sin2_t);
    *wi = -wo / eta + n * (cos_i / eta - cos_t);
    *etap = eta;
    return true;
}

// Rough reflection, shared by the conductor, plastic and principled models. Directions are
// in the upper hemisphere (wo.z > 0, wi.z > 0).

// The half vector and D G2 / (4 cos_o cos_i); false if degenerate.
bool microfacet_reflection(const GgxDistribution& ggx, const Vector3f& wo, const Vector3f& wi,
                           Vector3f* wm, float* value) {
    if (!(wo.z > 0 && wi.z > 0)) return false;
    Vector3f h = wo + wi;
    float len2 = length_squared(h);
    if (!(len2 > 0)) return false;
    *wm = h / std::sqrt(len2);
    *value = ggx.d(*wm) * ggx.g2(wo, wi) / (4.0f * wo.z * wi.z);
    return std::isfinite(*value);
}

// Density of reflect_about(wo, wm) when wm is drawn from the visible normals: the Jacobian of the
// reflection is 1 / (4 wo.wm).
float microfacet_reflection_pdf(const GgxDistribution& ggx, const Vector3f& wo,
                                const Vector3f& wi) {
    if (!(wo.z > 0 && wi.z > 0)) return 0;
    Vector3f h = wo + wi;
    float len2 = length_squared(h);
    if (!(len2 > 0)) return 0;
    Vector3f wm = h / std::sqrt(len2);
    float cos_m = dot(wo, wm);
    if (!(cos_m > 0)) return 0;
    return clamp_positive(ggx.visible_normal_pdf(wo, wm) / (4.0f * cos_m));
}

// A reflected direction about a visible normal; false if it falls below the horizon.
bool sample_microfacet_reflection(const GgxDistribution& ggx, const Vector3f& wo, Point2f u,
                                  Vector3f* wi) {
    Vector3f wm = ggx.sample_visible_normal(wo, u);
    *wi = reflect_about(wo, wm);
    return wi->z > 0;
}

// Rough transmission, shared by the dielectric and principled models (Walter et al. 2007 with
// pbrt-v4's generalised half vector). wo and wi are on opposite sides.

struct TransmissionGeometry {
    Vector3f wm;      // Facing +z.
    float etap = 1;   // n_t / n_i for light going from wo's side to wi's.
    float denom = 0;  // (wi.wm + wo.wm / etap)^2, the Jacobian's denominator.
};

bool transmission_geometry(const Vector3f& wo, const Vector3f& wi, float eta,
                           TransmissionGeometry* g) {
    if (!(wo.z * wi.z < 0)) return false;
    g->etap = wo.z > 0 ? eta : 1.0f / eta;
    Vector3f h = wi * g->etap + wo;
    float len2 = length_squared(h);
    if (!(len2 > 0)) return false;
    g->wm = h / std::sqrt(len2);
    if (g->wm.z < 0) g->wm = -g->wm;
    // Facets that face away from either direction transmit nothing.
    float cos_im = dot(wi, g->wm), cos_om = dot(wo, g->wm);
    if (cos_im * wi.z < 0 || cos_om * wo.z < 0) return false;
    float s = cos_im + cos_om / g->etap;
    g->denom = s * s;
    return g->denom > 0;
}

// The BTDF without the Fresnel factor: D G2 |wi.wm| |wo.wm| / (|cos_i| |cos_o| denom), with the
// 1 / etap^2 radiance scaling.
float transmission_value(const GgxDistribution& ggx, const Vector3f& wo, const Vector3f& wi,
                         const TransmissionGeometry& g, TransportMode mode) {
    float v = ggx.d(g.wm) * ggx.g2(wo, wi) *
              std::fabs(dot(wi, g.wm) * dot(wo, g.wm) / (wi.z * wo.z * g.denom));
    if (mode == TransportMode::Radiance) v /= g.etap * g.etap;
    return clamp_positive(v);
}

// Density of the refraction of wo about a visible normal: D_wo(wm) |dwm / dwi|.
float transmission_pdf(const GgxDistribution& ggx, const Vector3f& wo, const Vector3f& wi,
                       const TransmissionGeometry& g) {
    float dwm_dwi = std::fabs(dot(wi, g.wm)) / g.denom;
    return clamp_positive(ggx.visible_normal_pdf(wo, g.wm) * dwm_dwi);
}

// Lambert: constant f, cosine-weighted sampling.

uint32_t flags_of(const DiffuseBsdf& b) {
    return b.reflectance.is_black() ? 0u : kBsdfReflection | kBsdfDiffuse;
}

Color f_of(const DiffuseBsdf& b, const Vector3f& wo, const Vector3f& wi, TransportMode) {
    if (!same_hemisphere(wo, wi)) return {};
    return clamp_positive(b.reflectance * (1.0f / kPi));
}

float pdf_of(const DiffuseBsdf&, const Vector3f& wo, const Vector3f& wi) {
    if (!same_hemisphere(wo, wi)) return 0;
    return cosine_hemisphere_pdf(std::fabs(wi.z));
}

bool sample_of(const DiffuseBsdf& b, const Vector3f& wo, float, Point2f u, TransportMode mode,
               BsdfSample* s) {
    if (wo.z == 0) return false;
    Vector3f wi = sample_cosine_hemisphere(u);
    if (wo.z < 0) wi = mirror_z(wi);
    float pdf = pdf_of(b, wo, wi);
    if (!(pdf > 0)) return false;
    *s = BsdfSample{f_of(b, wo, wi, mode), wi, pdf, kBsdfReflection | kBsdfDiffuse, 1};
    return true;
}

// Conductor after pbrt-v4's ConductorBxDF: a mirror, or GGX sampled by visible normals.

Color conductor_fresnel(const ConductorBsdf& b, float cos_i) {
    return b.use_f0 ? schlick_reflectance(cos_i, b.f0) : conductor_reflectance(cos_i, b.eta, b.k);
}

GgxDistribution ggx_of(const ConductorBsdf& b) {
    return GgxDistribution::make(b.alpha_x, b.alpha_y);
}

uint32_t flags_of(const ConductorBsdf& b) {
    return kBsdfReflection | (ggx_of(b).effectively_smooth() ? kBsdfSpecular : kBsdfGlossy);
}

Color f_of(const ConductorBsdf& b, Vector3f wo, Vector3f wi, TransportMode) {
    GgxDistribution ggx = ggx_of(b);
    if (ggx.effectively_smooth() || !same_hemisphere(wo, wi)) return {};
    if (wo.z < 0) {
        wo = mirror_z(wo);
        wi = mirror_z(wi);
    }
    Vector3f wm;
    float value;
    if (!microfacet_reflection(ggx, wo, wi, &wm, &value)) return {};
    return clamp_positive(conductor_fresnel(b, dot(wo, wm)) * value);
}

float pdf_of(const ConductorBsdf& b, Vector3f wo, Vector3f wi) {
    GgxDistribution ggx = ggx_of(b);
    if (ggx.effectively_smooth() || !same_hemisphere(wo, wi)) return 0;
    if (wo.z < 0) {
        wo = mirror_z(wo);
        wi = mirror_z(wi);
    }
    return microfacet_reflection_pdf(ggx, wo, wi);
}

bool sample_of(const ConductorBsdf& b, const Vector3f& wo, float, Point2f u, TransportMode mode,
               BsdfSample* s) {
    if (wo.z == 0) return false;
    GgxDistribution ggx = ggx_of(b);
    if (ggx.effectively_smooth()) {
        Vector3f wi{-wo.x, -wo.y, wo.z};
        float cos_i = std::fabs(wi.z);
        *s = BsdfSample{clamp_positive(conductor_fresnel(b, cos_i) * (1.0f / cos_i)), wi, 1,
                        kBsdfReflection | kBsdfSpecular, 1};
        return true;
    }
    Vector3f wo_up = wo.z < 0 ? mirror_z(wo) : wo, wi;
    if (!sample_microfacet_reflection(ggx, wo_up, u, &wi)) return false;
    if (wo.z < 0) wi = mirror_z(wi);
    float pdf = pdf_of(b, wo, wi);
    if (!(pdf > 0)) return false;
    *s = BsdfSample{f_of(b, wo, wi, mode), wi, pdf, kBsdfReflection | kBsdfGlossy, 1};
    return true;
}

// Dielectric after pbrt-v4's DielectricBxDF: both sides, the lobe chosen by Fresnel.

GgxDistribution ggx_of(const DielectricBsdf& b) {
    return GgxDistribution::make(b.alpha_x, b.alpha_y);
}

// eta == 1 is no interface at all: light passes straight on, whatever the roughness.
bool is_specular(const DielectricBsdf& b) { return b.eta == 1 || ggx_of(b).effectively_smooth(); }

uint32_t flags_of(const DielectricBsdf& b) {
    uint32_t lobes = b.eta == 1 ? kBsdfTransmission : kBsdfReflection | kBsdfTransmission;
    return lobes | (is_specular(b) ? kBsdfSpecular : kBsdfGlossy);
}

Color f_of(const DielectricBsdf& b, const Vector3f& wo, const Vector3f& wi, TransportMode mode) {
    if (is_specular(b) || wo.z == 0 || wi.z == 0) return {};
    GgxDistribution ggx = ggx_of(b);
    if (same_hemisphere(wo, wi)) {
        Vector3f wo_up = wo.z < 0 ? mirror_z(wo) : wo, wi_up = wo.z < 0 ? mirror_z(wi) : wi;
        Vector3f wm;
        float value;
        if (!microfacet_reflection(ggx, wo_up, wi_up, &wm, &value)) return {};
        // The Fresnel cosine keeps its sign: from inside, the media swap.
        float cos_m = wo.z < 0 ? -dot(wo_up, wm) : dot(wo_up, wm);
        return Color(clamp_positive(dielectric_reflectance(cos_m, b.eta) * value));
    }
    TransmissionGeometry g;
    if (!transmission_geometry(wo, wi, b.eta, &g)) return {};
    float t = 1.0f - dielectric_reflectance(dot(wo, g.wm), b.eta);
    return clamp_positive(b.tint * (t * transmission_value(ggx, wo, wi, g, mode)));
}

float pdf_of(const DielectricBsdf& b, const Vector3f& wo, const Vector3f& wi) {
    if (is_specular(b) || wo.z == 0 || wi.z == 0) return 0;
    GgxDistribution ggx = ggx_of(b);
    if (same_hemisphere(wo, wi)) {
        Vector3f wo_up = wo.z < 0 ? mirror_z(wo) : wo, wi_up = wo.z < 0 ? mirror_z(wi) : wi;
        Vector3f h = wo_up + wi_up;
        float len2 = length_squared(h);
        if (!(len2 > 0)) return 0;
        float cos_m = dot(wo_up, h / std::sqrt(len2));
        float r = dielectric_reflectance(wo.z < 0 ? -cos_m : cos_m, b.eta);
        return clamp_positive(r * microfacet_reflection_pdf(ggx, wo_up, wi_up));
    }
    TransmissionGeometry g;
    if (!transmission_geometry(wo, wi, b.eta, &g)) return 0;
    float t = 1.0f - dielectric_reflectance(dot(wo, g.wm), b.eta);
    return clamp_positive(t * transmission_pdf(ggx, wo, wi, g));
}

bool sample_of(const DielectricBsdf& b, const Vector3f& wo, float uc, Point2f u, TransportMode mode,
               BsdfSample* s) {
    if (wo.z == 0) return false;
    if (is_specular(b)) {
        float r = dielectric_reflectance(wo.z, b.eta), t = 1.0f - r;
        if (uc < r / (r + t)) {
            Vector3f wi{-wo.x, -wo.y, wo.z};
            *s = BsdfSample{Color(r / std::fabs(wi.z)), wi, r / (r + t),
                            kBsdfReflection | kBsdfSpecular, 1};
            return true;
        }
        Vector3f wi;
        float etap;
        if (!refract_about(wo, {0, 0, 1}, b.eta, &wi, &etap) || wi.z == 0) return false;
        float value = t / std::fabs(wi.z);
        if (mode == TransportMode::Radiance) value /= etap * etap;
        *s = BsdfSample{clamp_positive(b.tint * value), wi, t / (r + t),
                        kBsdfTransmission | kBsdfSpecular, etap};
        return true;
    }
    // Choose the lobe by the Fresnel reflectance of the sampled microfacet; f and pdf then come
    // from the evaluation functions so that they agree with bsdf_f and bsdf_pdf exactly.
    GgxDistribution ggx = ggx_of(b);
    Vector3f wm = ggx.sample_visible_normal(wo, u);
    float r = dielectric_reflectance(dot(wo, wm), b.eta);
    Vector3f wi;
    uint32_t flags;
    float eta = 1;
    if (uc < r) {
        wi = reflect_about(wo, wm);
        if (!same_hemisphere(wo, wi)) return false;
        flags = kBsdfReflection | kBsdfGlossy;
    } else {
        if (!refract_about(wo, wm, b.eta, &wi, &eta) || !(wo.z * wi.z < 0)) return false;
        flags = kBsdfTransmission | kBsdfGlossy;
    }
    float pdf = pdf_of(b, wo, wi);
    if (!(pdf > 0)) return false;
    *s = BsdfSample{f_of(b, wo, wi, mode), wi, pdf, flags, eta};
    return true;
}

// Thin dielectric after pbrt-v4's ThinDielectricBxDF: only deltas, so f and pdf are 0.

uint32_t flags_of(const ThinDielectricBsdf&) {
    return kBsdfReflection | kBsdfTransmission | kBsdfSpecular;
}

Color f_of(const ThinDielectricBsdf&, const Vector3f&, const Vector3f&, TransportMode) {
    return {};
}

float pdf_of(const ThinDielectricBsdf&, const Vector3f&, const Vector3f&) { return 0; }

bool sample_of(const ThinDielectricBsdf& b, const Vector3f& wo, float uc, Point2f, TransportMode,
               BsdfSample* s) {
    if (wo.z == 0) return false;
    float r = dielectric_reflectance(std::fabs(wo.z), b.eta), t = 1.0f - r;
    // The geometric series of inter-reflections between the two faces.
    if (r < 1) {
        r += t * t * r / (1.0f - r * r);
        t = 1.0f - r;
    }
    float cos_o = std::fabs(wo.z);
    if (uc < r / (r + t)) {
        *s = BsdfSample{Color(r / cos_o),
                        {-wo.x, -wo.y, wo.z},
                        r / (r + t),
                        kBsdfReflection | kBsdfSpecular,
                        1};
    } else {
        *s = BsdfSample{Color(t / cos_o), -wo, t / (r + t), kBsdfTransmission | kBsdfSpecular, 1};
    }
    return true;
}

// Plastic after Mitsuba 3's plastic and roughplastic: coat reflection plus a diffuse base.

struct PlasticLobes {
    GgxDistribution ggx;
    bool smooth = true;
    float inv_eta2 = 1;
    float fdr_internal = 0;
    float specular_weight = 1;  // Mitsuba's specular sampling weight: 1 / (1 + mean diffuse).
};

PlasticLobes lobes_of(const PlasticBsdf& b) {
    PlasticLobes l;
    l.ggx = GgxDistribution::make(b.alpha, b.alpha);
    l.smooth = l.ggx.effectively_smooth();
    l.inv_eta2 = 1.0f / (b.eta * b.eta);
    l.fdr_internal = diffuse_fresnel_reflectance(1.0f / b.eta);
    l.specular_weight = 1.0f / (1.0f + std::max(0.0f, channel_mean(b.diffuse)));
    return l;
}

// Probability of sampling the coat for an upper-hemisphere wo.
float coat_probability(const PlasticBsdf& b, const PlasticLobes& l, float cos_o) {
    float f = dielectric_reflectance(cos_o, b.eta);
    float p_coat = f * l.specular_weight, p_base = (1.0f - f) * (1.0f - l.specular_weight);
    return p_coat + p_base > 0 ? p_coat / (p_coat + p_base) : 1.0f;
}

uint32_t flags_of(const PlasticBsdf& b) {
    return kBsdfReflection | kBsdfDiffuse |
           (GgxDistribution::make(b.alpha, b.alpha).effectively_smooth() ? kBsdfSpecular
                                                                         : kBsdfGlossy);
}

Color f_of(const PlasticBsdf& b, Vector3f wo, Vector3f wi, TransportMode) {
    if (!same_hemisphere(wo, wi)) return {};
    if (wo.z < 0) {
        wo = mirror_z(wo);
        wi = mirror_z(wi);
    }
    PlasticLobes l = lobes_of(b);
    // Light enters and leaves the coat through a smooth interface, and the base's light that the
    // coat reflects back down is summed as a geometric series (1 - diffuse Fdr)^-1.
    float t_io = (1.0f - dielectric_reflectance(wi.z, b.eta)) *
                 (1.0f - dielectric_reflectance(wo.z, b.eta)) * l.inv_eta2 / kPi;
    Color base{b.diffuse.r / (1.0f - b.diffuse.r * l.fdr_internal),
               b.diffuse.g / (1.0f - b.diffuse.g * l.fdr_internal),
               b.diffuse.b / (1.0f - b.diffuse.b * l.fdr_internal)};
    Color f = base * t_io;
    if (!l.smooth) {
        Vector3f wm;
        float value;
        if (microfacet_reflection(l.ggx, wo, wi, &wm, &value))
            f += Color(dielectric_reflectance(dot(wo, wm), b.eta) * value);
    }
    return clamp_positive(f);
}

float pdf_of(const PlasticBsdf& b, Vector3f wo, Vector3f wi) {
    if (!same_hemisphere(wo, wi)) return 0;
    if (wo.z < 0) {
        wo = mirror_z(wo);
        wi = mirror_z(wi);
    }
    PlasticLobes l = lobes_of(b);
    float p_coat = coat_probability(b, l, wo.z);
    float pdf = (1.0f - p_coat) * cosine_hemisphere_pdf(wi.z);
    if (!l.smooth) pdf += p_coat * microfacet_reflection_pdf(l.ggx, wo, wi);
    return clamp_positive(pdf);
}

bool sample_of(const PlasticBsdf& b, const Vector3f& wo, float uc, Point2f u, TransportMode mode,
               BsdfSample* s) {
    if (wo.z == 0) return false;
    Vector3f wo_up = wo.z < 0 ? mirror_z(wo) : wo, wi;
    PlasticLobes l = lobes_of(b);
    float p_coat = coat_probability(b, l, wo_up.z);
    if (uc < p_coat && l.smooth) {
        // The coat's mirror reflection: a delta taken with probability p_coat.
        wi = {-wo.x, -wo.y, wo.z};
        float f = dielectric_reflectance(wo_up.z, b.eta) / wo_up.z;
        *s = BsdfSample{Color(f), wi, p_coat, kBsdfReflection | kBsdfSpecular, 1};
        return true;
    }
    uint32_t flags;
    if (uc < p_coat) {
        if (!sample_microfacet_reflection(l.ggx, wo_up, u, &wi)) return false;
        flags = kBsdfReflection | kBsdfGlossy;
    } else {
        wi = sample_cosine_hemisphere(u);
        flags = kBsdfReflection | kBsdfDiffuse;
    }
    if (wo.z < 0) wi = mirror_z(wi);
    float pdf = pdf_of(b, wo, wi);
    if (!(pdf > 0)) return false;
    *s = BsdfSample{f_of(b, wo, wi, mode), wi, pdf, flags, 1};
    return true;
}

// Principled: glTF 2.0 metallic-roughness (appendix B), with KHR_materials_transmission.
//
// f = (1 - metallic) [F_d spec + (1 - F_d) (1 - tr) diffuse + tr btdf] + metallic F_m spec
// with Schlick Fresnel F_d (f0 = ((eta - 1) / (eta + 1))^2) and F_m (f0 = base_color) at the half
// vector, spec = D G2 / (4 cos_o cos_i), diffuse = base_color / pi. The btdf is the rough
// dielectric transmission above, tinted by base_color, in place of the diffuse share tr; it
// carries its own exact (1 - F) rather than glTF's Schlick (1 - F_d). The width is
// max(roughness^2, 1e-3): roughness 0 is a very sharp GGX lobe, never a delta, so the model's
// flags are never specular. Reflection is two-sided (mirrored for wo.z < 0); transmission from
// below sees the index inverted, as glass does.

struct PrincipledLobes {
    GgxDistribution ggx;
    float metallic = 0, transmission = 0, f0 = 0.04f;
    float p_specular = 1, p_diffuse = 0, p_transmission = 0;
};

PrincipledLobes lobes_of(const PrincipledBsdf& b, float cos_o) {
    PrincipledLobes l;
    float alpha = std::max(roughness_to_alpha(clamp(b.roughness, 0.0f, 1.0f)), kGgxSmoothAlpha);
    l.ggx = GgxDistribution::make(alpha, alpha);
    l.metallic = clamp(b.metallic, 0.0f, 1.0f);
    l.transmission = clamp(b.transmission, 0.0f, 1.0f);
    l.f0 = b.eta > 0 ? dielectric_f0(b.eta) : 0.0f;
    // Lobe weights at wo: the share of each lobe in the albedo, roughly (Fresnel at cos_o).
    float f_d = schlick_reflectance(cos_o, l.f0);
    float w_spec = (1.0f - l.metallic) * f_d +
                   l.metallic * channel_mean(schlick_reflectance(cos_o, b.base_color));
    float w_base = (1.0f - l.metallic) * (1.0f - f_d) * std::max(0.0f, channel_mean(b.base_color));
    float w_diff = w_base * (1.0f - l.transmission), w_trans = w_base * l.transmission;
    float total = w_spec + w_diff + w_trans;
    if (!(total > 0)) return l;
    // At least 10% for the specular lobe, so that highlights over a bright base converge.
    l.p_specular = 0.1f + 0.9f * (w_spec / total);
    l.p_diffuse = 0.9f * (w_diff / total);
    l.p_transmission = 0.9f * (w_trans / total);
    return l;
}

bool has_base(const PrincipledBsdf& b) { return b.metallic < 1 && !b.base_color.is_black(); }

uint32_t flags_of(const PrincipledBsdf& b) {
    uint32_t flags = kBsdfReflection | kBsdfGlossy;
    if (has_base(b) && b.transmission < 1) flags |= kBsdfDiffuse;
    if (has_base(b) && b.transmission > 0) flags |= kBsdfTransmission;
    return flags;
}

Color f_of(const PrincipledBsdf& b, Vector3f wo, Vector3f wi, TransportMode mode) {
    if (wo.z == 0 || wi.z == 0) return {};
    PrincipledLobes l = lobes_of(b, std::fabs(wo.z));
    if (!same_hemisphere(wo, wi)) {
        if (!(l.transmission > 0) || !(l.metallic < 1)) return {};
        TransmissionGeometry g;
        if (!transmission_geometry(wo, wi, b.eta, &g)) return {};
        float t = 1.0f - dielectric_reflectance(dot(wo, g.wm), b.eta);
        float scale =
            (1.0f - l.metallic) * l.transmission * t * transmission_value(l.ggx, wo, wi, g, mode);
        return clamp_positive(b.base_color * scale);
    }
    if (wo.z < 0) {
        wo = mirror_z(wo);
        wi = mirror_z(wi);
    }
    Vector3f wm;
    float spec;
    if (!microfacet_reflection(l.ggx, wo, wi, &wm, &spec)) return {};
    float cos_h = dot(wo, wm);
    float f_d = schlick_reflectance(cos_h, l.f0);
    Color f_m = schlick_reflectance(cos_h, b.base_color);
    Color dielectric =
        b.base_color * ((1.0f - f_d) * (1.0f - l.transmission) / kPi) + Color(f_d * spec);
    return clamp_positive(dielectric * (1.0f - l.metallic) + f_m * (l.metallic * spec));
}

float pdf_of(const PrincipledBsdf& b, Vector3f wo, Vector3f wi) {
    if (wo.z == 0 || wi.z == 0) return 0;
    PrincipledLobes l = lobes_of(b, std::fabs(wo.z));
    if (!same_hemisphere(wo, wi)) {
        if (!(l.p_transmission > 0)) return 0;
        TransmissionGeometry g;
        if (!transmission_geometry(wo, wi, b.eta, &g)) return 0;
        return clamp_positive(l.p_transmission * transmission_pdf(l.ggx, wo, wi, g));
    }
    if (wo.z < 0) {
        wo = mirror_z(wo);
        wi = mirror_z(wi);
    }
    return clamp_positive(l.p_specular * microfacet_reflection_pdf(l.ggx, wo, wi) +
                          l.p_diffuse * cosine_hemisphere_pdf(wi.z));
}

bool sample_of(const PrincipledBsdf& b, const Vector3f& wo, float uc, Point2f u, TransportMode mode,
               BsdfSample* s) {
    if (wo.z == 0) return false;
    PrincipledLobes l = lobes_of(b, std::fabs(wo.z));
    Vector3f wi;
    uint32_t flags;
    float eta = 1;
    // Lobe 0 specular, 1 diffuse, 2 transmission; rounding in the probabilities' sum never picks
    // a lobe of probability 0.
    int lobe = 0;
    if (uc >= l.p_specular) {
        bool past_diffuse = uc >= l.p_specular + l.p_diffuse;
        if (l.p_transmission > 0 && (past_diffuse || !(l.p_diffuse > 0))) {
            lobe = 2;
        } else if (l.p_diffuse > 0) {
            lobe = 1;
        }
    }
    if (lobe != 2) {
        Vector3f wo_up = wo.z < 0 ? mirror_z(wo) : wo;
        if (lobe == 0) {
            if (!sample_microfacet_reflection(l.ggx, wo_up, u, &wi)) return false;
            flags = kBsdfReflection | kBsdfGlossy;
        } else {
            wi = sample_cosine_hemisphere(u);
            flags = kBsdfReflection | kBsdfDiffuse;
        }
        if (wo.z < 0) wi = mirror_z(wi);
    } else {
        Vector3f wm = l.ggx.sample_visible_normal(wo, u);
        if (!refract_about(wo, wm, b.eta, &wi, &eta) || !(wo.z * wi.z < 0)) return false;
        flags = kBsdfTransmission | kBsdfGlossy;
    }
    float pdf = pdf_of(b, wo, wi);
    if (!(pdf > 0)) return false;
    *s = BsdfSample{f_of(b, wo, wi, mode), wi, pdf, flags, eta};
    return true;
}

// Names for reports, and case-insensitive preset look-up.

const char* name_of(const DiffuseBsdf&) { return "diffuse"; }
const char* name_of(const ConductorBsdf&) { return "conductor"; }
const char* name_of(const DielectricBsdf&) { return "dielectric"; }
const char* name_of(const ThinDielectricBsdf&) { return "thin_dielectric"; }
const char* name_of(const PlasticBsdf&) { return "plastic"; }
const char* name_of(const PrincipledBsdf&) { return "principled"; }

bool equals_ignoring_case(const char* a, const char* b) {
    for (; *a && *b; ++a, ++b)
        if (std::tolower(static_cast<unsigned char>(*a)) !=
            std::tolower(static_cast<unsigned char>(*b)))
            return false;
    return *a == *b;
}

}  // namespace

uint32_t bsdf_flags(const Bsdf& bsdf) {
    return std::visit([](const auto& b) { return flags_of(b); }, bsdf);
}

Color bsdf_f(const Bsdf& bsdf, const Vector3f& wo, const Vector3f& wi, TransportMode mode) {
    return std::visit([&](const auto& b) { return f_of(b, wo, wi, mode); }, bsdf);
}

float bsdf_pdf(const Bsdf& bsdf, const Vector3f& wo, const Vector3f& wi) {
    return std::visit([&](const auto& b) { return pdf_of(b, wo, wi); }, bsdf);
}

bool sample_bsdf(const Bsdf& bsdf, const Vector3f& wo, float uc, Point2f u, BsdfSample* sample,
                 TransportMode mode) {
    return std::visit([&](const auto& b) { return sample_of(b, wo, uc, u, mode, sample); }, bsdf);
}

const char* bsdf_name(const Bsdf& bsdf) {
    return std::visit([](const auto& b) { return name_of(b); }, bsdf);
}

bool conductor_preset(const char* name, Color* eta, Color* k) {
    // RGB fits of measured spectral data (the tables of Mitsuba and Tungsten).
    struct Preset {
        const char* name;
        const char* symbol;
        Color eta, k;
    };
    static constexpr Preset kPresets[] = {
        {"gold", "Au", {0.143119f, 0.374957f, 1.44248f}, {3.98316f, 2.38572f, 1.60322f}},
        {"silver", "Ag", {0.155265f, 0.116723f, 0.138342f}, {4.82835f, 3.12225f, 2.14696f}},
        {"copper", "Cu", {0.200438f, 0.924033f, 1.10221f}, {3.91295f, 2.45285f, 2.14219f}},
        {"aluminium", "Al", {1.65746f, 0.880369f, 0.521229f}, {9.22387f, 6.26952f, 4.837f}},
        {"aluminum", "Al", {1.65746f, 0.880369f, 0.521229f}, {9.22387f, 6.26952f, 4.837f}},
    };
    if (name == nullptr) return false;
    for (const Preset& p : kPresets) {
        if (equals_ignoring_case(name, p.name) || equals_ignoring_case(name, p.symbol)) {
            if (eta) *eta = p.eta;
            if (k) *k = p.k;
            return true;
        }
    }
    return false;
}

}  // namespace lucent

namespace lucent {

const char* conductor_preset_names() {
    return "gold (Au), silver (Ag), copper (Cu), aluminium (Al)";
}

}  // namespace lucent
