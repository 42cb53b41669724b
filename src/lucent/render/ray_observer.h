// SPDX-License-Identifier: MIT
// Hooks into Whitted's recursion, for `lucent explain` and the debug images: the renderer itself
// passes none, and pays one null test per event.
#pragma once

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
};

}  // namespace lucent
