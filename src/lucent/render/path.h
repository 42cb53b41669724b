// SPDX-License-Identifier: MIT
// Path tracing: the rendering equation's series I = ge + ge(Rg) + ge(Rg)^2 + ... summed one
// random path per sample, with light sampling and BSDF sampling combined by multiple importance.
#pragma once

#include "lucent/bsdf/bsdf.h"
#include "lucent/core/frame.h"
#include "lucent/core/ray.h"
#include "lucent/render/integrator.h"
#include "lucent/render/ray_observer.h"

namespace lucent {

class Sampler;
struct Material;
struct SurfaceHit;

/// The radiance along the eye ray: next-event estimation at every non-specular vertex on every
/// light (and the environment), BSDF sampling, both weighed by Veach's power heuristic, Russian
/// roulette after settings.rr_depth segments; paths have at most settings.max_depth segments
/// (the eye ray is the first); settings.clamp > 0 clamps the sample's largest channel.
Color trace_path(const Scene& scene, const Ray& ray, Sampler& sampler, RayStats& stats,
                 RayObserver* observer);

/// The BSDF of the material at the hit, its textures applied (colour, roughness, metallic).
Bsdf bsdf_at(const Scene& scene, const Material& material, const SurfaceHit& hit);

/// The shading frame at the hit (the mapped shading normal as +z) and the geometric normal ng,
/// both turned to the side of wo (unit, leaving the surface) unless the BSDF transmits: then
/// outward, so that the BSDF tells inside from outside.
Frame shading_frame(const Scene& scene, const Material& material, const SurfaceHit& hit,
                    const Bsdf& bsdf, const Vector3f& wo, Vector3f* ng);

/// The radiance the material emits at the hit towards the side the ray came from (front faces
/// only, unless the material is explicitly two-sided).
Color emitted_at(const Scene& scene, const Material& material, const SurfaceHit& hit);

}  // namespace lucent
