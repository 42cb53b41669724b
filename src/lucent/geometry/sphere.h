// SPDX-License-Identifier: MIT
// Ray/sphere intersection: the quadratic in t, solved in a numerically stable form; moving spheres.
#pragma once

#include <cmath>
#include <utility>

#include "lucent/core/ray.h"
#include "lucent/geometry/primitive.h"

namespace lucent {

/// Sphere |p - center| = radius. With inward set, the normal points inside (NFF's negative radius).
struct Sphere {
    Point3f center;
    float radius = 1;
    int material = 0;
    bool inward = false;
};

/// The closest root t of |o + t d - c|^2 = r^2 in (ray.t_min, t_max); false if none. The
/// discriminant is formed from the distance of the centre to the ray's line (Haines et al.,
/// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems ch. 7), which keeps
/// far-away or tiny spheres accurate in float. Inline: it is the innermost test of most scenes.
inline bool intersect(const Sphere& s, const Ray& ray, float t_max, float* t) {
    // With |d| = 1 the quadratic is t^2 - 2 b t + c = 0, b = -f.d, c = |f|^2 - r^2.
    Vector3f f = ray.o - s.center;
    float b = -dot(f, ray.d);
    Vector3f perp = f + ray.d * b;  // from the centre to the closest point of the line
    float r2 = s.radius * s.radius;
    float discriminant = r2 - dot(perp, perp);
    if (discriminant < 0) return false;
    float c = dot(f, f) - r2;
    // q has the sign of b, so b + q never cancels; the roots are q and c / q.
    float q = b + std::copysign(std::sqrt(discriminant), b);
    float t0 = q != 0 ? c / q : 0, t1 = q;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > ray.t_min && t0 < t_max) {
        *t = t0;
        return true;
    }
    if (t1 > ray.t_min && t1 < t_max) {
        *t = t1;
        return true;
    }
    return false;
}

/// Point, normal and error bound of the hit at distance t.
void surface(const Sphere& s, const Ray& ray, float t, SurfaceHit* hit);

/// A sphere whose centre moves on a straight line from center0 at time 0 to center1 at time 1
/// (and rests there before and after); the radius stays the same.
struct MovingSphere {
    Point3f center0, center1;
    float radius = 1;
    int material = 0;
    bool inward = false;
};

/// The sphere where it is at `time`, clamped to [0, 1].
inline Sphere sphere_at(const MovingSphere& s, float time) {
    // (1 - t) a + t b per coordinate: exactly center0 at 0 and center1 at 1.
    float t = clamp(time, 0.0f, 1.0f), u = 1 - t;
    const Point3f &a = s.center0, &b = s.center1;
    Point3f c(u * a.x + t * b.x, u * a.y + t * b.y, u * a.z + t * b.z);
    return Sphere{c, s.radius, s.material, s.inward};
}

/// The sphere at the ray's time, tested as a static sphere there.
inline bool intersect(const MovingSphere& s, const Ray& ray, float t_max, float* t) {
    return intersect(sphere_at(s, ray.time), ray, t_max, t);
}

}  // namespace lucent
