// SPDX-License-Identifier: MIT
// The runtime scene: shapes, materials, lights, camera and the accelerator over the shapes.
#pragma once

#include <memory>
#include <new>
#include <string>
#include <vector>

#include "lucent/accel/accel.h"
#include "lucent/core/sampling.h"
#include "lucent/geometry/shape_set.h"
#include "lucent/scene/camera.h"
#include "lucent/scene/environment.h"
#include "lucent/scene/light.h"
#include "lucent/scene/material.h"
#include "lucent/scene/scene_desc.h"
#include "lucent/scene/texture.h"

namespace lucent {

/// Where a shape of the runtime scene was described, in 16 bytes (a big NFF file has one per
/// polygon): its kind, and its file:line (and mesh file) as indices into Scene::files.
struct ShapeInfo {
    ShapeDesc::Kind kind = ShapeDesc::Kind::Sphere;
    bool light = false;  ///< A visible area light's shape.
    int line = 0;
    uint32_t file = 0;   ///< The scene file it was written in.
    int mesh_file = -1;  ///< The mesh file it places, or -1.
};

/// "polygon", "sphere light", ...: a shape's kind as reports name it.
const char* shape_kind_name(ShapeDesc::Kind kind, bool light);

/// For each runtime primitive, the index into Scene::shape_info of the shape it came from.
struct ShapeOrigins {
    std::vector<int> spheres, moving_spheres, planes, polygons, cones, disks;
    std::vector<int> instances;  ///< -1 for meshes whose triangles came from different shapes
    std::vector<std::vector<int>> mesh_triangles;  ///< by mesh: one per triangle, or empty
};

/// The light each emitting primitive is (-1: none), so that a path that hits an emitter can weigh
/// it against light sampling (pbrt-v4's GeometricPrimitive::areaLight).
struct EmitterLights {
    std::vector<int> spheres, disks, polygons;
    /// By mesh instance: (material, light) pairs, one per emitting material of the mesh.
    std::vector<std::vector<std::pair<int, int>>> instances;
};

struct Scene {
    ShapeSet shapes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Light> lights;
    Camera camera;
    Color background;
    /// What rays that leave the scene see: the background's constant, an HDR map or a sky.
    Environment environment;
    std::string environment_name = "the environment (background)";  ///< For reports.
    /// The distant disk lights (the sun), which rays that leave the scene can see.
    std::vector<int> distant_disks;
    Color ambient{1, 1, 1};
    RenderSettings settings;
    bool has_transmissive = false;
    bool has_cutouts = false;  ///< Some material has an alpha cut-out (Material::has_cutout).
    std::vector<std::string> warnings;  ///< Found while building (unsupported mesh-file fields).
    std::unique_ptr<Accel> accel;
    std::vector<ShapeInfo> shape_info;        ///< The described shapes, then visible lights'.
    std::vector<std::string> files;           ///< The files shape_info names.
    ShapeOrigins origins;
    std::vector<std::string> material_names;  ///< One per material (files' as FILE:NAME).
    std::vector<std::string> light_names;     ///< One per light: its kind and file:line.
    EmitterLights emitter_lights;
    /// Lights from here on are emitting shapes, which rays can hit; those before (points,
    /// directions, invisible area lights) only light sampling finds.
    size_t first_emitter_light = 0;
    /// Path tracing: lights chosen in proportion to their power; the entry after the last light
    /// is the environment when it is not black.
    AliasTable light_choice;
    int environment_light = -1;  ///< Its index in light_choice; -1 when it is black.
    float scene_radius = 1;  ///< Of the bounding sphere of the bounded shapes.
    Point3f scene_center;    ///< The centre of that sphere.

    /// The light of the emitter the hit is on; -1 if it is on none.
    int light_of(const SurfaceHit& hit) const;
    /// The index of the environment in light_choice; -1 when it is black.
    int environment_choice() const { return environment_light; }
    /// The radiance a ray leaving the scene along the unit direction d brings back: the
    /// environment's and that of every distant disk it sees.
    Color escaped(const Vector3f& d) const;

    /// The index into shape_info of the shape the hit is on; -1 if unknown.
    int shape_of(const SurfaceHit& hit) const;
    /// Where shape_info[shape] was described.
    SourceLoc shape_loc(int shape) const;
    /// "KIND at FILE:LINE", then " (MESH FILE)" for a mesh.
    std::string shape_name(int shape) const;

    /// Where textures are looked up at a hit: the point, normal and the shape's uv.
    TexCoord tex_coord(const SurfaceHit& hit) const;

    /// Closest hit of the ray, completed for shading; false if it leaves the scene.
    bool intersect(const Ray& ray, SurfaceHit* hit) const {
        PrimHit ph;
        if (!accel->intersect(ray, &ph)) return false;
        // Built in place, not assigned: a copy of the returned hit read it back in 64-byte loads
        // right after its narrower stores, which the store buffer cannot forward (5% of a
        // render of SPD's mount). SurfaceHit is trivially destructible, so *hit is replaced.
        ::new (static_cast<void*>(hit)) SurfaceHit(shapes.surface(ray, ph));
        return true;
    }
};

}  // namespace lucent
