// SPDX-License-Identifier: MIT
// Brute-force intersection over every shape.
#include "lucent/accel/accel.h"

namespace lucent {

LinearAccel::LinearAccel(const ShapeSet& shapes) : m_shapes(shapes) {}

// Calls f(ref) for every shape; f returns true to stop early.
template <typename F>
static bool for_each_shape(const ShapeSet& s, F&& f) {
    uint32_t counts[static_cast<uint32_t>(PrimKind::Count)] = {};
    auto count = [&](PrimKind kind, size_t n) {
        counts[static_cast<uint32_t>(kind)] = static_cast<uint32_t>(n);
    };
    count(PrimKind::Sphere, s.spheres.size());
    count(PrimKind::Plane, s.planes.size());
    count(PrimKind::Polygon, s.polygons.size());
    count(PrimKind::Cone, s.cones.size());
    count(PrimKind::Disk, s.disks.size());
    count(PrimKind::MovingSphere, s.moving_spheres.size());
    // Triangles are tested per mesh instance, below.
    for (uint32_t kind = 0; kind < static_cast<uint32_t>(PrimKind::Count); ++kind)
        for (uint32_t i = 0; i < counts[kind]; ++i)
            if (f(make_prim_ref(static_cast<PrimKind>(kind), i))) return true;
    return false;
}

// Calls f(instance, triangle, object-space ray) for every triangle of every mesh instance; f
// returns true to stop early.
template <typename F>
static bool for_each_triangle(const ShapeSet& s, const Ray& ray, F&& f) {
    for (uint32_t i = 0; i < s.instances.size(); ++i) {
        Ray object_ray = to_object(s.instances[i], ray);
        size_t n = s.meshes[s.instances[i].mesh].triangle_count();
        for (uint32_t t = 0; t < n; ++t)
            if (f(i, t, object_ray)) return true;
    }
    return false;
}

bool LinearAccel::intersect(const Ray& ray, PrimHit* hit) const {
    hit->t = ray.t_max;
    bool found = false;
    for_each_shape(m_shapes, [&](PrimRef ref) {
        found |= m_shapes.intersect(ref, ray, hit);
        return false;
    });
    for_each_triangle(m_shapes, ray, [&](uint32_t i, uint32_t t, const Ray& object_ray) {
        found |= m_shapes.intersect_mesh_triangle(i, t, object_ray, hit);
        return false;
    });
    return found;
}

bool LinearAccel::occluded(const Ray& ray) const {
    PrimHit hit;
    hit.t = ray.t_max;
    return for_each_shape(m_shapes, [&](PrimRef ref) { return m_shapes.intersect(ref, ray, &hit); }) ||
           for_each_triangle(m_shapes, ray, [&](uint32_t i, uint32_t t, const Ray& object_ray) {
               return m_shapes.intersect_mesh_triangle(i, t, object_ray, &hit);
           });
}

}  // namespace lucent
