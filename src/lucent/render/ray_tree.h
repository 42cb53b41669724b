// SPDX-License-Identifier: MIT
// The ray tree of one pixel sample, recorded from Whitted's recursion: every ray with what it hit,
// the shadow rays to the lights and the terms of I = local + kr I_r + kt I_t; or, from the path
// tracer, the chain of a path's segments with its light samples, BSDF samples and roulette.
#pragma once

#include <vector>

#include "lucent/render/ray_observer.h"

namespace lucent {

/// A shadow ray from a hit towards a light.
struct ShadowRecord {
    int light = 0;
    LightSample sample;
    Ray ray;
    bool traced = false;  ///< False when the surface faces away from the light.
    Color visible;        ///< The share of the light that came through.
    Color contribution;   ///< What the light added to the local colour.
};

/// What the path tracer did at the end of one segment of a path.
struct PathRecord {
    bool emission = false;  ///< The segment ended on an emitter or the environment.
    int emission_light = -1;
    Color emitted, emission_contribution;
    float emission_weight = 1;  ///< MIS weight of the emission against light sampling.
    bool vertex = false;        ///< The path scattered here (not past the depth limit).
    const char* bsdf = "";
    Color throughput;           ///< The path's weight arriving here.
    bool light_sample = false;  ///< Next-event estimation sampled a light.
    bool light_traced = false;  ///< ... and traced a shadow ray to it.
    int light = -1;
    float light_pmf = 0, light_weight = 1;
    LightLiSample sample;
    bool light_visible = false;
    Color light_contribution;
    bool scattered = false;  ///< The BSDF chose the next direction.
    BsdfSample scatter;
    Vector3f direction;      ///< The next direction, world space.
    Color throughput_after;  ///< The path's weight after the BSDF sample.
    bool roulette = false;
    float roulette_q = 0;  ///< The probability of ending the path.
    bool survived = true;
};

/// One ray of the tree and what became of it.
struct RayNode {
    RayKind kind = RayKind::Camera;
    Ray ray;
    int depth = 1;
    Color weight{1, 1, 1};
    int parent = -1;
    bool has_hit = false;
    SurfaceHit hit;
    Normal3f normal;        ///< The shading normal as shading used it.
    bool entering = false;  ///< Arrived on the front face of a transmissive surface.
    std::vector<ShadowRecord> shadows;
    std::vector<int> children;  ///< Reflected and transmitted rays, by node index.
    bool shaded = false;
    Color local, kr, reflected, kt, transmitted;
    Color radiance;  ///< What the ray returned.
    bool is_path = false;  ///< Recorded from the path tracer: `path` is filled.
    PathRecord path;
};

/// Builds the tree from the observer's events; nodes[0] is the eye ray.
class RayTreeRecorder final : public RayObserver {
public:
    const std::vector<RayNode>& nodes() const { return m_nodes; }
    void clear() {
        m_nodes.clear();
        m_open.clear();
    }

    void begin_ray(RayKind kind, const Ray& ray, int depth, const Color& weight) override;
    void hit(const SurfaceHit& hit, const Normal3f& normal, bool entering) override;
    void miss(const Color& background) override;
    void shadow(int light, const LightSample& sample, const Ray& shadow_ray, bool traced,
                const Color& visible, const Color& contribution) override;
    void shade(const Color& local, const Color& kr, const Color& reflected, const Color& kt,
               const Color& transmitted) override;
    void end_ray(const Color& radiance) override;
    void path_vertex(int segment, const SurfaceHit& hit, const Bsdf& bsdf,
                     const Color& throughput) override;
    void path_emission(int light, const Color& Le, float mis_weight,
                       const Color& contribution) override;
    void path_light(int light, float pmf, const LightLiSample& sample, bool traced, bool visible,
                    float mis_weight, const Color& contribution) override;
    void path_scatter(const BsdfSample& sample, const Vector3f& wi,
                      const Color& throughput) override;
    void path_roulette(float q, bool survived) override;

private:
    // The path record of the innermost open ray (null when none is open).
    PathRecord* open_path();

    std::vector<RayNode> m_nodes;
    std::vector<int> m_open;  // the rays begun and not yet ended, innermost last
};

}  // namespace lucent
