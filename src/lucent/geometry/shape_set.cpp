// SPDX-License-Identifier: MIT
// Completing a hit record from the shape kind it refers to, and rays into moving instances.
#include "lucent/geometry/shape_set.h"

namespace lucent {

Ray moving_to_object(const MeshInstance& inst, const Ray& ray) {
    Transform t = world_from_object_at(inst, ray.time);
    return Ray{t.apply_inverse(ray.o), t.apply_inverse(ray.d), ray.t_min, ray.t_max, ray.time};
}

SurfaceHit ShapeSet::surface(const Ray& ray, const PrimHit& ph) const {
    SurfaceHit hit;
    switch (kind_of(ph.prim)) {
        case PrimKind::Sphere:
            lucent::surface(spheres[ph.prim.index], ray, ph.t, &hit);
            break;
        case PrimKind::Plane:
            lucent::surface(planes[ph.prim.index], ray, ph.t, &hit);
            break;
        case PrimKind::Polygon:
            lucent::surface(polygons[ph.prim.index], polygon_vertices.data(), ray, ph.t, &hit);
            break;
        case PrimKind::Triangle: {
            const MeshInstance& inst = instances[ph.instance];
            const TriangleMesh& mesh = meshes[inst.mesh];
            uint32_t tri = ph.prim.index;
            Normal3f n[3];
            bool smooth = !mesh.normals.empty();
            if (smooth)
                for (int i = 0; i < 3; ++i) n[i] = mesh.normals[mesh.indices[3 * tri + i]];
            triangle_surface(mesh.vertex(tri, 0), mesh.vertex(tri, 1), mesh.vertex(tri, 2),
                             smooth ? n : nullptr, ph.t, ph.b1, ph.b2, &hit);
            if (!inst.identity) {
                // Object space to world: points directly, normals by the inverse transpose;
                // a moving instance where it was at the ray's time.
                Transform moved;
                if (inst.moving) moved = world_from_object_at(inst, ray.time);
                const Transform& t = inst.moving ? moved : inst.world_from_object;
                hit.p = t(hit.p);
                hit.ng = normalize(t(hit.ng));
                hit.ns = normalize(t(hit.ns));
                hit.p_error = point_error(2 * max_abs(hit.p)) + hit.p_error * max_abs(t(Vector3f(1, 1, 1)));
            }
            hit.material = mesh.material_of(tri);
            break;
        }
        case PrimKind::Cone:
            lucent::surface(cones[ph.prim.index], ray, ph.t, &hit);
            break;
        case PrimKind::Disk:
            lucent::surface(disks[ph.prim.index], ray, ph.t, &hit);
            break;
        case PrimKind::MovingSphere:
            lucent::surface(sphere_at(moving_spheres[ph.prim.index], ray.time), ray, ph.t, &hit);
            break;
        default:
            break;
    }
    hit.prim = ph.prim;
    hit.instance = ph.instance;
    hit.b1 = ph.b1;
    hit.b2 = ph.b2;
    hit.time = ray.time;
    hit.front_face = dot(hit.ng, ray.d) < 0;
    return hit;
}

}  // namespace lucent
