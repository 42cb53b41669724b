// SPDX-License-Identifier: MIT
// The ray tree of one pixel sample, recorded from Whitted's recursion: every ray with what it hit,
// the shadow rays to the lights and the terms of I = local + kr I_r + kt I_t.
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

private:
    std::vector<RayNode> m_nodes;
    std::vector<int> m_open;  // the rays begun and not yet ended, innermost last
};

}  // namespace lucent
