// SPDX-License-Identifier: MIT
// A unidirectional path tracer after pbrt-v4's PathIntegrator (Pharr, Jakob, Humphreys), with
// the power heuristic of Veach and Guibas (1995).
#include "lucent/render/path.h"

#include <algorithm>
#include <cmath>

#include "lucent/core/frame.h"
#include "lucent/core/sampling.h"
#include "lucent/geometry/offset.h"
#include "lucent/render/sampler.h"
#include "lucent/scene/scene.h"
#include "lucent/scene/surface_maps.h"

namespace lucent {
namespace {

// Veach's power heuristic (beta = 2) for a sample of density f against one of density g.
inline float power_heuristic(float f, float g) {
    float ff = f * f, gg = g * g;
    return ff + gg > 0 ? ff / (ff + gg) : 0;
}

// The weight of a sample of density `own` that one strategy drew, against the other
// strategy's density `other` for the same direction; from_light tells which strategy drew it.
inline float mis_weight(PathSampling strategy, float own, float other, bool from_light) {
    switch (strategy) {
        case PathSampling::Light:
            return from_light ? 1.0f : 0.0f;
        case PathSampling::Bsdf:
            return from_light ? 0.0f : 1.0f;
        default:
            return power_heuristic(own, other);
    }
}

// True if the BSDF sends light through the surface, so both sides of it are told apart.
bool transmits(const Bsdf& bsdf) { return (bsdf_flags(bsdf) & kBsdfTransmission) != 0; }

// Sets the colour parameter of the BSDF (Lambert's reflectance, the base colour...). Whitted's
// colour texture is the diffuse colour only: its mirrors and glass keep kr and kt.
void set_color(Bsdf& bsdf, const Color& c, float diffuse_weight, bool whitted) {
    if (auto* d = std::get_if<DiffuseBsdf>(&bsdf)) {
        d->reflectance = c * diffuse_weight;
    } else if (auto* p = std::get_if<PlasticBsdf>(&bsdf)) {
        p->diffuse = c * diffuse_weight;
    } else if (whitted) {
        return;
    } else if (auto* q = std::get_if<PrincipledBsdf>(&bsdf)) {
        q->base_color = c;
    } else if (auto* m = std::get_if<ConductorBsdf>(&bsdf)) {
        if (m->use_f0) m->f0 = c;
    } else if (auto* g = std::get_if<DielectricBsdf>(&bsdf)) {
        g->tint = c;
    }
}

void set_roughness(Bsdf& bsdf, float roughness) {
    float alpha = roughness_to_alpha(roughness);
    if (auto* m = std::get_if<ConductorBsdf>(&bsdf))
        m->alpha_x = m->alpha_y = alpha;
    else if (auto* g = std::get_if<DielectricBsdf>(&bsdf))
        g->alpha_x = g->alpha_y = alpha;
    else if (auto* p = std::get_if<PlasticBsdf>(&bsdf))
        p->alpha = alpha;
    else if (auto* q = std::get_if<PrincipledBsdf>(&bsdf))
        q->roughness = roughness;
}

// Sampler dimensions of a path vertex: light choice, light point (2), triangle choice, lobe
// choice, BSDF direction (2), roulette.
constexpr int kDimensionsPerVertex = 8;

// True if sampling the light needs a number to choose one of its triangles.
bool needs_pick(const Scene& scene, int light) {
    if (size_t(light) >= scene.lights.size()) return false;
    const auto* tris = std::get_if<TriangleLight>(&scene.lights[light]);
    return tris && tris->cdf.size() > 1;
}

}  // namespace

Bsdf bsdf_at(const Scene& scene, const Material& m, const SurfaceHit& hit) {
    bool weights = !m.typed && m.has_weight_textures();
    if (m.texture < 0 && m.roughness_texture < 0 && m.metallic_texture < 0 && !weights)
        return m.bsdf;
    TexCoord tc = scene.tex_coord(hit);
    // Whitted materials with weight textures (MTL's map_Ks, map_Ns...) map as they shade there.
    Material textured;
    const Material* w = &m;
    if (weights) {
        textured = with_weight_textures(m, scene.textures, tc);
        w = &textured;
    }
    Bsdf bsdf = weights ? whitted_bsdf(textured) : m.bsdf;
    // Whitted materials keep kd as a weight on their texture, as Whitted's shading does.
    if (m.texture >= 0)
        set_color(bsdf, evaluate(scene.textures[m.texture], tc), m.typed ? 1.0f : w->diffuse,
                  !m.typed);
    if (m.roughness_texture >= 0)
        set_roughness(bsdf, m.roughness * evaluate_scalar(scene.textures[m.roughness_texture], tc));
    if (m.metallic_texture >= 0)
        if (auto* q = std::get_if<PrincipledBsdf>(&bsdf))
            q->metallic *= evaluate_scalar(scene.textures[m.metallic_texture], tc);
    return bsdf;
}

Frame shading_frame(const Scene& scene, const Material& m, const SurfaceHit& hit,
                    const Bsdf& bsdf, const Vector3f& wo, Vector3f* ng) {
    // Opaque surfaces scatter on the side the ray came from, whichever way they face;
    // transmitting ones keep their outward normal so the BSDF knows inside from outside.
    Vector3f ns = to_vector(mapped_shading_normal(scene, m, hit));
    *ng = to_vector(hit.ng);
    if (!transmits(bsdf) && dot(*ng, wo) < 0) {
        ns = -ns;
        *ng = -*ng;
    }
    return Frame::from_z(ns);
}

Color emitted_at(const Scene& scene, const Material& m, const SurfaceHit& hit) {
    if (m.emission.is_black() || !(hit.front_face || m.emits_both_faces)) return Color(0);
    if (m.emission_texture < 0) return m.emission;
    return m.emission * evaluate(scene.textures[m.emission_texture], scene.tex_coord(hit));
}

Color trace_path(const Scene& scene, const Ray& eye_ray, Sampler& sampler, RayStats& stats,
                 RayObserver* observer) {
    const RenderSettings& settings = scene.settings;
    const int environment = scene.environment_choice();
    const bool has_lights = !scene.light_choice.empty();
    const bool single_light = scene.light_choice.size() == 1;
    Color L(0), beta(1);
    Ray ray = eye_ray;
    // What MIS needs of the vertex the current segment left: its point, the BSDF's density of
    // the direction taken, and whether that was a delta lobe (then no light sample competed).
    Point3f previous_point = ray.o;
    float previous_pdf = 1;
    bool previous_specular = true;
    // The product of eta^2 over refractions, so that roulette does not see the radiance
    // scaling of a path inside glass as a loss.
    float eta_scale = 1;
    int segment = 1;
    int cutouts_crossed = 0;
    auto finish = [&](bool by_roulette) {
        int bin = std::min(segment, kPathLengthBins - 1);
        ++stats.path_length[bin];
        if (by_roulette) ++stats.roulette_ends;
        if (settings.clamp > 0) {
            float m = L.max_component();
            if (m > settings.clamp) L = L * (settings.clamp / m);
        }
        if (observer) {
            observer->path_end(L);
            // Each segment after the eye ray was begun as a ray of its own; the eye ray is
            // closed by the caller.
            for (int k = segment; k > 1; --k) observer->end_ray(L);
        }
        return L;
    };
    for (;; ++segment) {
        SurfaceHit hit;
        if (!scene.intersect(ray, &hit)) {
            if (observer) {
                observer->miss(scene.escaped(ray.d));
                // A black environment adds nothing; said so that explain shows the path's end.
                if (environment < 0 && scene.distant_disks.empty())
                    observer->path_emission(-1, Color(0), 1, Color(0));
            }
            // The environment and the distant disks the ray sees, each weighed against the
            // light sample that could have found it.
            auto add_escaped = [&](int light, const Color& Le, float light_pdf) {
                float w = 1;
                if (!previous_specular)
                    w = mis_weight(settings.path_sampling, previous_pdf,
                                   scene.light_choice.pmf(light) * light_pdf, false);
                L += beta * Le * w;
                if (observer) observer->path_emission(light, Le, w, beta * Le * w);
            };
            if (environment >= 0)
                add_escaped(environment, scene.environment.radiance(ray.d),
                            scene.environment.pdf(ray.d));
            for (int i : scene.distant_disks) {
                const auto& disk = std::get<DistantDiskLight>(scene.lights[i]);
                if (sees(disk, ray.d)) add_escaped(i, disk.radiance, 1 / solid_angle(disk));
            }
            return finish(false);
        }
        const Material& m = scene.materials[hit.material];
        if (cutouts_crossed < kMaxCutoutCrossings && is_cut_out(scene, m, hit)) {
            // Not there: on through it, in the same segment (the loop's ++segment is undone).
            ++cutouts_crossed;
            ray = spawn_ray(hit, ray.d, ray.t_max - hit.t);
            --segment;
            continue;
        }
        if (segment == 1) ++stats.camera_hits;
        if (observer) {
            bool through = transmits(m.bsdf);
            Normal3f facing = through ? hit.ns : face_forward(hit.ns, -ray.d);
            observer->hit(hit, facing, through && hit.front_face);
        }
        Color Le = emitted_at(scene, m, hit);
        if (!Le.is_black()) {
            int light = scene.light_of(hit);
            float w = 1;
            if (!previous_specular && light >= 0) {
                float light_pdf = scene.light_choice.pmf(light) *
                                  pdf_li(scene.lights[light], previous_point, hit.p, hit.ng);
                w = mis_weight(settings.path_sampling, previous_pdf, light_pdf, false);
            }
            L += beta * Le * w;
            if (observer) observer->path_emission(light, Le, w, beta * Le * w);
        }
        if (segment >= settings.max_depth) return finish(false);

        Bsdf bsdf = bsdf_at(scene, m, hit);
        Vector3f wo = -ray.d, ng;
        Frame frame = shading_frame(scene, m, hit, bsdf, wo, &ng);
        if (observer) observer->path_vertex(segment, hit, bsdf, beta);
        Vector3f wo_local = frame.to_local(wo);
        const uint32_t flags = bsdf_flags(bsdf);

        // Every vertex takes the same eight dimensions, so that each dimension means the same
        // thing on every path; those a vertex does not need are skipped, which costs nothing.
        const uint32_t vertex_dimension = uint32_t(sampler.dimension());
        auto dimension = [&](uint32_t offset) {
            sampler.skip(int(vertex_dimension + offset) - sampler.dimension());
        };

        // Next-event estimation: one light, chosen by power.
        if (has_lights && (flags & (kBsdfDiffuse | kBsdfGlossy))) {
            int light = single_light ? 0 : int(scene.light_choice.sample(sampler.get_1d()));
            dimension(1);
            Point2f u_light_point = sampler.get_2d();
            float u_light_pick = needs_pick(scene, light) ? sampler.get_1d() : 0.0f;
            float pmf = scene.light_choice.pmf(light);
            LightLiSample ls;
            bool sampled = false;
            if (light == environment) {
                ls.delta = false;
                ls.infinite = true;
                sampled = scene.environment.sample(u_light_point, &ls.wi, &ls.L, &ls.pdf);
            } else {
                sampled = sample_li(scene.lights[light], hit.p, u_light_point, u_light_pick, &ls);
            }
            if (sampled && ls.pdf > 0 && !ls.L.is_black()) {
                Vector3f wi_local = frame.to_local(ls.wi);
                Color f = bsdf_f(bsdf, wo_local, wi_local) * std::fabs(wi_local.z);
                bool geometric_side = transmits(bsdf) || dot(ng, ls.wi) > 0;
                // Rays can hit emitting shapes and the environment, so BSDF sampling competes
                // for those; the other lights only this strategy finds.
                bool hittable = size_t(light) >= scene.first_emitter_light ||
                                light == environment ||
                                std::holds_alternative<DistantDiskLight>(scene.lights[light]);
                float w = 1;
                if (!ls.delta && hittable)
                    w = mis_weight(settings.path_sampling, pmf * ls.pdf,
                                   bsdf_pdf(bsdf, wo_local, wi_local), true);
                if (observer && !(!f.is_black() && geometric_side && w > 0))
                    observer->path_light(light, pmf, ls, false, false, w, Color(0));
                if (!f.is_black() && geometric_side && w > 0) {
                    Ray shadow = ls.infinite ? spawn_ray(hit, ls.wi) : spawn_ray_to(hit, ls.target);
                    ++stats.shadow;
                    bool visible = !occluded_with_cutouts(scene, shadow);
                    Color contribution(0);
                    if (visible) {
                        contribution = beta * f * ls.L * (w / (pmf * ls.pdf));
                        L += contribution;
                    } else {
                        ++stats.shadow_blocked;
                    }
                    if (observer)
                        observer->path_light(light, pmf, ls, true, visible, w, contribution);
                }
            }
        }

        // The next direction, from the BSDF.
        dimension(4);
        float u_lobe = sampler.get_1d();
        Point2f u_bsdf = sampler.get_2d();
        BsdfSample bs;
        if (!sample_bsdf(bsdf, wo_local, u_lobe, u_bsdf, &bs) || !(bs.pdf > 0) || bs.f.is_black())
            return finish(false);
        Vector3f wi = normalize(frame.from_local(bs.wi));
        beta *= bs.f * (std::fabs(bs.wi.z) / bs.pdf);
        if (observer) observer->path_scatter(bs, wi, beta);
        if (bs.is_transmission()) {
            ++stats.refracted;
            eta_scale *= bs.eta * bs.eta;
        } else {
            ++stats.reflected;
        }
        previous_specular = bs.is_specular();
        previous_pdf = bs.pdf;
        previous_point = hit.p;
        ray = spawn_ray(hit, wi);
        if (beta.is_black()) return finish(false);

        // Russian roulette once the path is long enough (pbrt-v4's rule on beta * eta_scale).
        if (segment >= settings.rr_depth) {
            float weight = (beta * eta_scale).max_component();
            if (weight < 1) {
                dimension(7);
                float q = std::max(0.0f, 1 - weight);
                bool survived = sampler.get_1d() >= q;
                if (observer) observer->path_roulette(q, survived);
                if (!survived) return finish(true);
                beta = beta * (1 / (1 - q));
            }
        }
        if (observer)
            observer->begin_ray(bs.is_transmission() ? RayKind::Transmitted : RayKind::Reflected,
                                ray, segment + 1, beta);
        dimension(kDimensionsPerVertex);
    }
}

}  // namespace lucent
