// SPDX-License-Identifier: MIT
// Texture coordinates of each shape kind.
#include "lucent/scene/scene.h"

#include <cmath>

namespace lucent {

TexCoord Scene::tex_coord(const SurfaceHit& hit) const {
    TexCoord tc;
    tc.p = hit.p;
    tc.n = hit.ng;
    const ShapeSet& s = shapes;
    switch (kind_of(hit.prim)) {
        case PrimKind::Sphere:
            sphere_uv(s.spheres[hit.prim.index].center, hit.p, &tc.u, &tc.v);
            break;
        case PrimKind::MovingSphere:
            // About the centre at the hit's time: the texture travels with the sphere.
            sphere_uv(sphere_at(s.moving_spheres[hit.prim.index], hit.time).center, hit.p, &tc.u,
                      &tc.v);
            break;
        case PrimKind::Disk:
            disk_uv(s.disks[hit.prim.index], hit.p, &tc.u, &tc.v);
            break;
        case PrimKind::Plane:
        case PrimKind::Polygon:
            plane_uv(hit.ng, hit.p, &tc.u, &tc.v);
            break;
        case PrimKind::Triangle: {
            const TriangleMesh& mesh = s.meshes[s.instances[hit.instance].mesh];
            if (mesh.uvs.empty()) {
                tc.u = hit.b1;  // barycentrics: a texture still shows on meshes without uvs
                tc.v = hit.b2;
                break;
            }
            float b0 = 1 - hit.b1 - hit.b2;
            const uint32_t* idx = &mesh.indices[3 * size_t(hit.prim.index)];
            const auto &t0 = mesh.uvs[idx[0]], &t1 = mesh.uvs[idx[1]], &t2 = mesh.uvs[idx[2]];
            tc.u = b0 * t0[0] + hit.b1 * t1[0] + hit.b2 * t2[0];
            tc.v = b0 * t0[1] + hit.b1 * t1[1] + hit.b2 * t2[1];
            break;
        }
        case PrimKind::Cone: {
            // Around the axis and along it, both in [0, 1].
            const Cone& c = s.cones[hit.prim.index];
            Vector3f f = hit.p - c.base;
            tc.u = 0.5f + std::atan2(dot(f, c.v), dot(f, c.u)) * (0.5f / kPi);
            tc.v = dot(f, c.w) / c.height;
            break;
        }
        default:
            break;
    }
    return tc;
}

int Scene::shape_of(const SurfaceHit& hit) const {
    auto at = [](const std::vector<int>& v, size_t i) { return i < v.size() ? v[i] : -1; };
    uint32_t i = hit.prim.index;
    switch (kind_of(hit.prim)) {
        case PrimKind::Sphere: return at(origins.spheres, i);
        case PrimKind::MovingSphere: return at(origins.moving_spheres, i);
        case PrimKind::Plane: return at(origins.planes, i);
        case PrimKind::Polygon: return at(origins.polygons, i);
        case PrimKind::Cone: return at(origins.cones, i);
        case PrimKind::Disk: return at(origins.disks, i);
        case PrimKind::Triangle: {
            if (hit.instance >= shapes.instances.size()) return -1;
            uint32_t mesh = shapes.instances[hit.instance].mesh;
            if (mesh < origins.mesh_triangles.size() && !origins.mesh_triangles[mesh].empty())
                return at(origins.mesh_triangles[mesh], i);
            return at(origins.instances, hit.instance);
        }
        default: return -1;
    }
}

const char* shape_kind_name(ShapeDesc::Kind kind, bool light) {
    switch (kind) {
        case ShapeDesc::Kind::Sphere: return light ? "sphere light" : "sphere";
        case ShapeDesc::Kind::Plane: return light ? "plane light" : "plane";
        case ShapeDesc::Kind::Polygon: return light ? "polygon light" : "polygon";
        case ShapeDesc::Kind::Patch: return light ? "patch light" : "patch";
        case ShapeDesc::Kind::Triangle: return light ? "triangle light" : "triangle";
        case ShapeDesc::Kind::Cone: return light ? "cone light" : "cone";
        case ShapeDesc::Kind::Mesh: return light ? "mesh light" : "mesh";
        case ShapeDesc::Kind::Disk: return light ? "disk light" : "disk";
    }
    return "shape";
}

SourceLoc Scene::shape_loc(int shape) const {
    const ShapeInfo& info = shape_info[shape];
    return SourceLoc{files[info.file], info.line, 0};
}

std::string Scene::shape_name(int shape) const {
    const ShapeInfo& info = shape_info[shape];
    std::string name =
        std::string(shape_kind_name(info.kind, info.light)) + " at " + shape_loc(shape).to_string();
    if (info.mesh_file >= 0) name += " (" + files[info.mesh_file] + ")";
    return name;
}

Color Scene::escaped(const Vector3f& d) const {
    Color L = environment.radiance(d);
    for (int i : distant_disks) {
        const auto& disk = std::get<DistantDiskLight>(lights[i]);
        if (sees(disk, d)) L += disk.radiance;
    }
    return L;
}

int Scene::light_of(const SurfaceHit& hit) const {
    auto lookup = [](const std::vector<int>& table, uint32_t i) {
        return i < table.size() ? table[i] : -1;
    };
    switch (kind_of(hit.prim)) {
        case PrimKind::Sphere:
            return lookup(emitter_lights.spheres, hit.prim.index);
        case PrimKind::Disk:
            return lookup(emitter_lights.disks, hit.prim.index);
        case PrimKind::Polygon:
            return lookup(emitter_lights.polygons, hit.prim.index);
        case PrimKind::Triangle:
            if (hit.instance < emitter_lights.instances.size())
                for (const auto& [material, light] : emitter_lights.instances[hit.instance])
                    if (material == hit.material) return light;
            return -1;
        default:
            return -1;
    }
}

}  // namespace lucent
