// SPDX-License-Identifier: MIT
// Ray intersection with a flat disk or annulus (ring): the shape of disk area lights.
#pragma once

#include "lucent/core/bounds.h"
#include "lucent/core/ray.h"
#include "lucent/geometry/primitive.h"

namespace lucent {

/// The points p with dot(normal, p - center) = 0 and inner_radius <= |p - center| <= radius.
/// The side the normal points to is the front. Build one with make_disk.
struct Disk {
    Point3f center;
    Normal3f normal{0, 0, 1};  ///< Unit length.
    float radius = 1;
    float inner_radius = 0;  ///< Above 0: a ring, with a hole of this radius.
    int material = 0;
    Vector3f u{1, 0, 0},
        v{0, 1, 0};  ///< Unit axes in the disk's plane: u, v, normal is right-handed.
};

/// Disk from its centre, a normal of any non-zero length and radii; false (and disk untouched)
/// unless every value is finite, radius > 0 and 0 <= inner_radius < radius.
bool make_disk(const Point3f& center, const Normal3f& normal, float radius, float inner_radius,
               int material, Disk* disk);

/// The t where the ray crosses the disk's plane within (ray.t_min, t_max), if that point lies
/// on the disk; false when the ray is parallel to the plane, misses, or goes through the hole.
inline bool intersect(const Disk& disk, const Ray& ray, float t_max, float* t) {
    float denom = dot(disk.normal, ray.d);
    if (denom == 0) return false;  // parallel: no hit, or the ray lies in the plane
    Vector3f to_center = disk.center - ray.o;
    float th = dot(disk.normal, to_center) / denom;
    if (!(th > ray.t_min && th < t_max)) return false;  // NaN-safe
    // The distance from the centre measured in the plane: the error of o + t d along the
    // normal does not count against the radius.
    Vector3f f = ray.d * th - to_center;
    float x = dot(f, disk.u), y = dot(f, disk.v);
    float r2 = x * x + y * y;
    if (r2 > disk.radius * disk.radius || r2 < disk.inner_radius * disk.inner_radius) return false;
    *t = th;
    return true;
}

/// Point (projected onto the plane), normals and error bound of the hit at distance t.
void surface(const Disk& disk, const Ray& ray, float t, SurfaceHit* hit);

/// Texture coordinates of a point on the disk: u = distance from the centre / radius, v = the
/// angle around the normal from the u axis, counter-clockwise seen from the front, / 2 pi;
/// both in [0, 1].
void disk_uv(const Disk& disk, const Point3f& p, float* u, float* v);

/// Axis-aligned box around the disk (exact: the extent along axis i is radius sqrt(1 - n_i^2)).
Bounds3f bounds(const Disk& disk);

}  // namespace lucent
