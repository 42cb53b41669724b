// SPDX-License-Identifier: MIT
// Spawning secondary rays off a surface without re-hitting it ("acne").
#pragma once

#include "lucent/core/ray.h"
#include "lucent/geometry/primitive.h"

namespace lucent {

/// The origin for a ray leaving hit in direction w: p pushed along the geometric normal, to the
/// side w goes, by the hit's error bound. The push scales with the magnitude of the coordinates.
inline Point3f offset_origin(const SurfaceHit& hit, const Vector3f& w) {
    Vector3f push = to_vector(hit.ng) * hit.p_error;
    return dot(hit.ng, w) >= 0 ? hit.p + push : hit.p - push;
}

/// A ray from the hit in unit direction w, reaching to t_max, at the hit's time.
inline Ray spawn_ray(const SurfaceHit& hit, const Vector3f& w, float t_max = kInfinity) {
    return Ray{offset_origin(hit, w), w, 0.0f, t_max, hit.time};
}

/// A ray from the hit towards the point `target` that stops just short of it, at the hit's time.
inline Ray spawn_ray_to(const SurfaceHit& hit, const Point3f& target) {
    Point3f o = offset_origin(hit, target - hit.p);
    Vector3f d = target - o;
    float dist = length(d);
    return Ray{o, d / dist, 0.0f, dist * (1.0f - 1e-4f), hit.time};
}

}  // namespace lucent
