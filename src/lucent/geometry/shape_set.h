// SPDX-License-Identifier: MIT
// The scene's shapes, one array per kind, and the switch that dispatches on a PrimRef.
#pragma once

#include <vector>

#include "lucent/core/transform.h"
#include "lucent/geometry/cone.h"
#include "lucent/geometry/disk.h"
#include "lucent/geometry/mesh.h"
#include "lucent/geometry/plane.h"
#include "lucent/geometry/polygon.h"
#include "lucent/geometry/sphere.h"
#include "lucent/geometry/triangle.h"

namespace lucent {

/// One placement of a mesh in the scene. Meshes placed several times share one BVH.
struct MeshInstance {
    uint32_t mesh = 0;
    Transform world_from_object;  ///< At time 0 when moving.
    bool identity = true;  ///< world_from_object is the identity: rays need no transforming.
    bool moving = false;   ///< At time t the placement is interpolate(start, end, t).
    Transform world_from_object_end;  ///< At time 1; used only when moving.
};

/// Where a moving instance is at `time` (clamped to [0, 1]); the static placement otherwise.
inline Transform world_from_object_at(const MeshInstance& inst, float time) {
    return inst.moving ? interpolate(inst.world_from_object, inst.world_from_object_end, time)
                       : inst.world_from_object;
}

/// to_object for a moving instance: inverts its placement at the ray's time (out of line, so
/// that the static path's code stays as it was).
Ray moving_to_object(const MeshInstance& inst, const Ray& ray);

/// The ray in a mesh's object space: same t as in world space (the direction is not
/// renormalised, which the triangle and box tests do not need). Static instances pay only for
/// a predictable branch for motion.
inline Ray to_object(const MeshInstance& inst, const Ray& ray) {
    if (inst.identity) return ray;
    if (inst.moving) return moving_to_object(inst, ray);
    const Transform& t = inst.world_from_object;
    return Ray{t.apply_inverse(ray.o), t.apply_inverse(ray.d), ray.t_min, ray.t_max, ray.time};
}

/// to_object by reference: the world ray itself for an identity instance, else *storage. A copy
/// would read the ray in wide loads just after the narrow stores that made it and wait on the
/// store buffer: 14% of the mesh traversal's time on SPD's sample scene.
inline const Ray& object_ray(const MeshInstance& inst, const Ray& ray, Ray* storage) {
    if (inst.identity) return ray;
    *storage = to_object(inst, ray);
    return *storage;
}

/// Every shape of a scene as plain data (no virtual calls): accelerators store PrimRefs into it.
struct ShapeSet {
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Polygon> polygons;
    std::vector<Point3f> polygon_vertices;
    std::vector<Cone> cones;
    std::vector<Disk> disks;
    std::vector<MovingSphere> moving_spheres;
    std::vector<TriangleMesh> meshes;  ///< All triangles, NFF's and YAML's included.
    std::vector<MeshInstance> instances;  ///< Where the meshes are; a mesh may appear many times.

    /// Adds a mesh placed once, at world_from_object (identity if null); returns its index.
    uint32_t add_mesh(TriangleMesh mesh, const Transform* world_from_object = nullptr) {
        meshes.push_back(std::move(mesh));
        auto index = static_cast<uint32_t>(meshes.size() - 1);
        add_instance(index, world_from_object);
        return index;
    }
    /// Places an existing mesh (once more).
    void add_instance(uint32_t mesh, const Transform* world_from_object = nullptr) {
        MeshInstance inst;
        inst.mesh = mesh;
        if (world_from_object && !world_from_object->is_identity()) {
            inst.world_from_object = *world_from_object;
            inst.identity = false;
        }
        instances.push_back(inst);
    }
    /// Places an existing mesh moving from `start` at time 0 to `end` at time 1 (every matrix
    /// in between must be invertible).
    void add_moving_instance(uint32_t mesh, const Transform& start, const Transform& end) {
        MeshInstance inst;
        inst.mesh = mesh;
        inst.world_from_object = start;
        inst.world_from_object_end = end;
        inst.identity = false;
        inst.moving = true;
        instances.push_back(inst);
    }

    /// Triangles in the scene, counting every instance.
    size_t triangle_count() const {
        size_t n = 0;
        for (const MeshInstance& i : instances) n += meshes[i.mesh].triangle_count();
        return n;
    }

    /// Total number of shapes, counting each triangle.
    size_t size() const {
        return spheres.size() + planes.size() + polygons.size() + cones.size() + disks.size() +
               moving_spheres.size() + triangle_count();
    }

    /// Tests one triangle of a mesh instance with the ray already in object space; on a hit
    /// closer than hit->t, or as close and of a lower index in the same instance (the BVH's
    /// rule for ties, take_closest_lane), updates hit and returns true.
    bool intersect_mesh_triangle(uint32_t instance, uint32_t tri, const Ray& object_ray,
                                 PrimHit* hit) const {
        const TriangleMesh& m = meshes[instances[instance].mesh];
        float t, b1, b2;
        if (!intersect_triangle(m.vertex(tri, 0), m.vertex(tri, 1), m.vertex(tri, 2), object_ray,
                                triangle_t_bound(hit->t), &t, &b1, &b2))
            return false;
        bool tie = t == hit->t && hit->instance == instance &&
                   kind_of(hit->prim) == PrimKind::Triangle && tri < hit->prim.index;
        if (!(t < hit->t || tie)) return false;
        *hit = PrimHit{t, make_prim_ref(PrimKind::Triangle, tri), instance, b1, b2};
        return true;
    }

    /// Tests one shape other than a mesh triangle; on a hit closer than hit->t, updates hit and
    /// returns true.
    bool intersect(PrimRef ref, const Ray& ray, PrimHit* hit) const {
        float t;
        switch (kind_of(ref)) {
            case PrimKind::Sphere:
                if (!lucent::intersect(spheres[ref.index], ray, hit->t, &t)) return false;
                break;
            case PrimKind::Plane:
                if (!lucent::intersect(planes[ref.index], ray, hit->t, &t)) return false;
                break;
            case PrimKind::Polygon:
                if (!lucent::intersect(polygons[ref.index], polygon_vertices.data(), ray, hit->t,
                                       &t))
                    return false;
                break;
            case PrimKind::Cone:
                if (!lucent::intersect(cones[ref.index], ray, hit->t, &t)) return false;
                break;
            case PrimKind::Disk:
                if (!lucent::intersect(disks[ref.index], ray, hit->t, &t)) return false;
                break;
            case PrimKind::MovingSphere:
                if (!lucent::intersect(moving_spheres[ref.index], ray, hit->t, &t)) return false;
                break;
            default:
                return false;
        }
        hit->t = t;
        hit->prim = ref;
        return true;
    }

    /// Completes the closest hit: point, normals, error bound, material, front or back face.
    SurfaceHit surface(const Ray& ray, const PrimHit& hit) const;
};

}  // namespace lucent
