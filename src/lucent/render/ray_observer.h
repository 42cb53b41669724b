// SPDX-License-Identifier: MIT
// Hooks into Whitted's recursion, for `lucent explain` and the debug images: the renderer itself
// passes none, and pays one null test per event.
#pragma once

#include "lucent/bsdf/bsdf.h"
#include "lucent/core/color.h"
#include "lucent/core/ray.h"
#include "lucent/geometry/primitive.h"
#include "lucent/scene/light.h"

namespace lucent {

enum class RayKind { Camera, Shadow, Reflected, Transmitted };

/// "camera", "shadow", "reflected", "transmitted".
const char* ray_kind_name(RayKind kind);

/// Receives the events of one ray tree in order: begin_ray, then hit or miss, then for a hit its
/// shadow rays, the child rays (each begin_ray ... end_ray) and shade; end_ray closes the ray.
class RayObserver {
public:
    virtual ~RayObserver() = default;
    /// A ray of this kind is about to be traced at `depth` (the eye ray is 1) with this weight.
    virtual void begin_ray(RayKind kind, const Ray& ray, int depth, const Color& weight) = 0;
    /// The ray hit; `normal` is the shading normal turned the way shading uses it; `entering`
    /// is true when the ray arrives on the front face of a transmissive surface.
    virtual void hit(const SurfaceHit& hit, const Normal3f& normal, bool entering) = 0;
    /// The ray left the scene and returns the background.
    virtual void miss(const Color& background) = 0;
    /// The shadow ray to light `light` from the current hit: traced (false when the surface faces
    /// away), the share of the light that came through, and what it added to the local colour.
    virtual void shadow(int light, const LightSample& sample, const Ray& shadow_ray, bool traced,
                        const Color& visible, const Color& contribution) = 0;
    /// The current hit's colour, I = local + kr I_reflected + kt I_transmitted, by its terms.
    virtual void shade(const Color& local, const Color& kr, const Color& reflected,
                       const Color& kt, const Color& transmitted) = 0;
    /// The ray begun last returns this radiance.
    virtual void end_ray(const Color& radiance) = 0;

    // The path tracer's events, one path per sample: for each vertex, path_vertex, then its
    // light sample, then the BSDF sample and roulette; emission where a segment ends on an
    // emitter (or the environment); path_end with the sample's radiance. No-ops by default.
    /// Segment `segment` (the eye ray is 1) hit; throughput is the path's weight so far.
    virtual void path_vertex(int /*segment*/, const SurfaceHit& /*hit*/, const Bsdf& /*bsdf*/,
                             const Color& /*throughput*/) {}
    /// The segment ended on an emitter (light -1: not a sampled light) or, without a hit, on the
    /// environment: the radiance, its MIS weight and what it added.
    virtual void path_emission(int /*light*/, const Color& /*Le*/, float /*mis_weight*/,
                               const Color& /*contribution*/) {}
    /// Next-event estimation: light chosen with probability pmf, its sample, whether a shadow
    /// ray was traced (not when the light is behind the surface, the BSDF sends nothing its way
    /// or its MIS weight is 0) and got through, the MIS weight and what it added.
    virtual void path_light(int /*light*/, float /*pmf*/, const LightLiSample& /*sample*/,
                            bool /*traced*/, bool /*visible*/, float /*mis_weight*/,
                            const Color& /*contribution*/) {}
    /// The BSDF sampled the next direction (world space); throughput after it.
    virtual void path_scatter(const BsdfSample& /*sample*/, const Vector3f& /*wi*/,
                              const Color& /*throughput*/) {}
    /// Russian roulette with probability q of ending the path.
    virtual void path_roulette(float /*q*/, bool /*survived*/) {}
    /// The sample's radiance.
    virtual void path_end(const Color& /*L*/) {}
};

}  // namespace lucent
