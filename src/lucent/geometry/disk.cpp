// SPDX-License-Identifier: MIT
// Disk construction, the surface at a hit, uv and bounds (the intersection is inline in disk.h).
#include "lucent/geometry/disk.h"

#include <cmath>

namespace lucent {

bool make_disk(const Point3f& center, const Normal3f& normal, float radius, float inner_radius,
               int material, Disk* disk) {
    float len = length(normal);
    if (!is_finite(center) || !is_finite(to_vector(normal)) || !std::isfinite(radius) ||
        !std::isfinite(inner_radius) || !(len > 0) || !(radius > 0) || !(inner_radius >= 0) ||
        !(inner_radius < radius))
        return false;
    disk->center = center;
    disk->normal = normal * (1.0f / len);
    disk->radius = radius;
    disk->inner_radius = inner_radius;
    disk->material = material;
    coordinate_system(to_vector(disk->normal), &disk->u, &disk->v);
    return true;
}

void surface(const Disk& disk, const Ray& ray, float t, SurfaceHit* hit) {
    Point3f p = ray.at(t);
    // Project back onto the plane, which removes the error of o + t d along the normal.
    float off = dot(disk.normal, p - disk.center);
    hit->p = p - to_vector(disk.normal) * off;
    hit->ng = disk.normal;
    hit->ns = disk.normal;
    hit->t = t;
    hit->p_error = point_error(max_abs(hit->p) + max_abs(disk.center) + disk.radius);
    hit->material = disk.material;
}

void disk_uv(const Disk& disk, const Point3f& p, float* u, float* v) {
    Vector3f f = p - disk.center;
    float x = dot(f, disk.u), y = dot(f, disk.v);
    *u = std::sqrt(x * x + y * y) / disk.radius;
    float angle = std::atan2(y, x);  // in [-pi, pi]
    *v = (angle < 0 ? angle + 2 * kPi : angle) * (0.5f / kPi);
}

Bounds3f bounds(const Disk& disk) {
    const Normal3f& n = disk.normal;
    float r = disk.radius;
    Vector3f e(r * std::sqrt(std::max(0.0f, 1 - n.x * n.x)),
               r * std::sqrt(std::max(0.0f, 1 - n.y * n.y)),
               r * std::sqrt(std::max(0.0f, 1 - n.z * n.z)));
    Bounds3f b;
    b.extend(disk.center - e);
    b.extend(disk.center + e);
    return b;
}

}  // namespace lucent
