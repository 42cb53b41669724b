// SPDX-License-Identifier: MIT
// Whitted's recursive ray tracer: local Phong shading with shadow rays, plus mirror reflection
// and Snell refraction traced recursively; with distribution ray tracing's random choices (area
// light points, glossy directions) taken from a sampler.
#pragma once

#include "lucent/core/ray.h"
#include "lucent/render/integrator.h"
#include "lucent/render/ray_observer.h"

namespace lucent {

class Sampler;

/// Radiance along the ray, which is at the given depth (the eye ray is depth 1) and carries
/// the product of the reflection and transmission weights that led to it. Point lights and
/// mirrors use no random numbers; area lights and rough surfaces draw theirs from sampler. An
/// observer, if given, hears every event of the ray tree below this ray.
Color trace_whitted(const Scene& scene, const Ray& ray, int depth, const Color& weight,
                    Sampler& sampler, RayStats& stats, RayObserver* observer = nullptr);

}  // namespace lucent
