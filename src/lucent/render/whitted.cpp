// SPDX-License-Identifier: MIT
// I = I_local + kr I_reflected + kt I_transmitted, after Whitted (CACM 1980).
#include "lucent/render/whitted.h"

#include <cmath>
#include <optional>

#include "lucent/core/sampling.h"
#include "lucent/geometry/offset.h"
#include "lucent/render/sampler.h"
#include "lucent/scene/scene.h"

namespace lucent {
namespace {

// A shadow ray through many glass surfaces stops counting after this many.
constexpr int kMaxShadowHits = 64;

// Each thread's shadow caches, one for each of the first lights (accel.h's ShadowCache).
constexpr int kCachedLights = 16;
thread_local ShadowCache t_shadow_cache[kCachedLights];

// Fraction of the light that reaches the end of the shadow ray: zero behind an opaque
// occluder, the product of the transmission weights of transparent ones.
// The shadow ray by reference: a copy, read in wide loads just after the narrower stores
// that made it, would wait on the store buffer.
Color transmittance(const Scene& scene, const Ray& shadow, int light_index) {
    if (!scene.has_transmissive) {
        bool blocked = light_index < kCachedLights
                           ? scene.accel->occluded_cached(shadow, &t_shadow_cache[light_index])
                           : scene.accel->occluded(shadow);
        return blocked ? Color(0) : Color(1);
    }
    Ray ray = shadow;
    Color through(1);
    for (int i = 0; i < kMaxShadowHits; ++i) {
        SurfaceHit hit;
        if (!scene.intersect(ray, &hit)) return through;
        const Material& m = scene.materials[hit.material];
        if (!m.is_transmissive()) return Color(0);
        through *= m.transmission;
        if (through.is_black()) return through;
        ray = Ray{offset_origin(hit, ray.d), ray.d, 0.0f, ray.t_max - hit.t, ray.time};
    }
    return Color(0);
}

Color local_light(const Scene& scene, const SurfaceHit& hit, const Normal3f& n,
                  const Vector3f& wo, const Material& m, const Color& base, Sampler& sampler,
                  RayStats& stats, RayObserver* observer) {
    Color result = base * scene.ambient * m.ambient;
    // One shadow ray towards a sampled point of a light, then kd C N.L + ks (R.V)^n.
    auto shade = [&](int light_index, const LightSample& ls) {
        const Vector3f& wi = ls.wi;
        auto shadow_ray = [&] {
            return ls.infinite ? spawn_ray(hit, wi) : spawn_ray_to(hit, ls.target);
        };
        if (dot(n, wi) <= 0) {  // facing away from the light: no shadow ray
            if (observer) observer->shadow(light_index, ls, shadow_ray(), false, Color(0), Color(0));
            return;
        }
        Ray shadow = shadow_ray();
        ++stats.shadow;
        Color visible = transmittance(scene, shadow, light_index);
        if (visible.is_black()) {
            ++stats.shadow_blocked;
            if (observer) observer->shadow(light_index, ls, shadow, true, visible, Color(0));
            return;
        }
        float cos_theta = dot(n, wi);
        Color c = base * (m.diffuse * cos_theta);
        if (!m.specular.is_black()) {
            // Phong: the mirror direction of the light against the direction to the viewer.
            float r_dot_v = dot(reflect(-wi, n), wo);
            if (r_dot_v > 0) c += m.specular * std::pow(r_dot_v, m.shininess);
        }
        result += c * ls.intensity * visible;
        if (observer)
            observer->shadow(light_index, ls, shadow, true, visible, c * ls.intensity * visible);
    };
    for (size_t light_index = 0; light_index < scene.lights.size(); ++light_index) {
        const Light& light = scene.lights[light_index];
        // Area lights take a point of their own for every shading point: over many pixel
        // samples, the shadow rays cover the light and the shadow's edge turns into a penumbra.
        Point2f u;
        float u_pick = 0;
        if (is_area_light(light)) {
            u = sampler.get_2d();
            if (std::holds_alternative<TriangleLight>(light)) u_pick = sampler.get_1d();
        }
        LightSample ls;
        if (sample_light(light, hit.p, u, u_pick, &ls)) shade(int(light_index), ls);
    }
    // An environment map (or sky) is an area light all around: one direction by importance,
    // L / (pi pdf) as for the other area lights. The constant background only shows behind.
    if (scene.environment.has_map()) {
        LightSample ls;
        Color L;
        float pdf = 0;
        ls.infinite = true;
        if (scene.environment.sample(sampler.get_2d(), &ls.wi, &L, &pdf) && pdf > 0 &&
            !L.is_black()) {
            ls.intensity = L * (1 / (kPi * pdf));
            shade(int(scene.lights.size()), ls);
        }
    }
    return result;
}

// A direction from the Phong lobe of the given exponent about the unit direction `axis`.
Vector3f sample_lobe(const Vector3f& axis, float exponent, Point2f u) {
    Vector3f t, b;
    coordinate_system(axis, &t, &b);
    Vector3f l = sample_phong_lobe(u, exponent);
    return normalize(t * l.x + b * l.y + axis * l.z);
}

}  // namespace

const char* ray_kind_name(RayKind kind) {
    switch (kind) {
        case RayKind::Camera: return "camera";
        case RayKind::Shadow: return "shadow";
        case RayKind::Reflected: return "reflected";
        case RayKind::Transmitted: return "transmitted";
    }
    return "?";
}

Color trace_whitted(const Scene& scene, const Ray& ray, int depth, const Color& weight,
                    Sampler& sampler, RayStats& stats, RayObserver* observer) {
    SurfaceHit hit;
    if (!scene.intersect(ray, &hit)) {
        Color L = scene.escaped(ray.d);
        if (observer) observer->miss(L);
        return L;
    }
    if (depth == 1) ++stats.camera_hits;
    const Material& m = scene.materials[hit.material];
    const RenderSettings& settings = scene.settings;

    // Two-sided surfaces turn their normal to the viewer; one-sided ones keep their orientation.
    bool transmissive = m.is_transmissive();
    Normal3f n = hit.ns;
    if (!hit.front_face && (m.two_sided || transmissive)) n = -n;
    Vector3f wo = -ray.d;

    Color base = m.color;
    // A copy only when a texture changes a weight at this point, and made only then.
    std::optional<Material> textured;
    const Material* mat = &m;
    if (m.texture >= 0 || m.has_weight_textures()) {
        TexCoord tc = scene.tex_coord(hit);
        if (m.texture >= 0) base = evaluate(scene.textures[m.texture], tc);
        if (m.has_weight_textures()) {
            textured = with_weight_textures(m, scene.textures, tc);
            mat = &*textured;
        }
    }
    if (observer) observer->hit(hit, n, transmissive && hit.front_face);
    Color result = local_light(scene, hit, n, wo, *mat, base, sampler, stats, observer);
    if (hit.front_face || m.two_sided) result += m.emission;
    if (depth >= settings.max_depth) {
        if (observer) observer->shade(result, Color(0), Color(0), Color(0), Color(0));
        return result;
    }
    const Color local = result;
    Color reflected, transmitted;  // the radiance the child rays bring back

    Color kr = mat->reflection, kt = mat->transmission;
    Normal3f facing = face_forward(n, wo);  // the normal on the side the ray came from
    Vector3f refracted;
    bool refracts = false;
    if (transmissive) {
        // ior is inside relative to outside; entering through the front face bends by 1 / ior.
        float eta = hit.front_face ? 1.0f / m.ior : m.ior;
        refracts = refract(ray.d, facing, eta, &refracted);
        if (m.fresnel) {
            float f = fresnel_dielectric(dot(facing, wo), eta);
            kr = kr + kt * f;
            kt = kt * (1 - f);
        }
        if (!refracts) {
            kr = kr + kt;  // total internal reflection sends the transmitted share back
            kt = Color(0);
        }
    }

    auto worth_tracing = [&](const Color& k) {
        return !k.is_black() && (weight * k).max_component() >= settings.min_weight;
    };
    bool spawn_reflection = settings.spd_rules ? (!m.specular.is_black() || transmissive)
                                               : worth_tracing(kr);
    // Rough surfaces (Cook et al. 1984) send the ray into a Phong lobe around the mirror or
    // Snell direction; the lobe is the sampling density, so the sample keeps weight kr or kt.
    // A direction that the lobe tilts through the surface carries nothing (the lobe's energy
    // lost at grazing angles).
    if (spawn_reflection) {
        Vector3f r = reflect(ray.d, facing);
        if (mat->reflection_exponent > 0)
            r = sample_lobe(r, mat->reflection_exponent, sampler.get_2d());
        if (dot(r, facing) > 0) {
            ++stats.reflected;
            Ray child = spawn_ray(hit, r);
            if (observer) observer->begin_ray(RayKind::Reflected, child, depth + 1, weight * kr);
            reflected = trace_whitted(scene, child, depth + 1, weight * kr, sampler, stats,
                                      observer);
            if (observer) observer->end_ray(reflected);
            result += kr * reflected;
        }
    }
    if (refracts && (settings.spd_rules || worth_tracing(kt))) {
        Vector3f t = normalize(refracted);
        if (mat->transmission_exponent > 0)
            t = sample_lobe(t, mat->transmission_exponent, sampler.get_2d());
        if (dot(t, facing) < 0) {
            ++stats.refracted;
            Ray child = spawn_ray(hit, t);
            if (observer) observer->begin_ray(RayKind::Transmitted, child, depth + 1, weight * kt);
            transmitted = trace_whitted(scene, child, depth + 1, weight * kt, sampler, stats,
                                        observer);
            if (observer) observer->end_ray(transmitted);
            result += kt * transmitted;
        }
    }
    if (observer) observer->shade(local, kr, reflected, kt, transmitted);
    return result;
}

}  // namespace lucent
