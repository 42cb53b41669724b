// SPDX-License-Identifier: MIT
// Helpers for tests that build small scenes in code and render them.
#pragma once

#include <memory>
#include <string>

#include "lucent/render/film.h"
#include "lucent/render/distribution.h"
#include "lucent/scene/build_scene.h"

namespace lucent::testing {

/// A material that shows only its colour (ambient 1, no diffuse): flat, independent of lights.
inline MaterialDesc flat_material(const std::string& name, Color color) {
    MaterialDesc m;
    m.name = name;
    m.color = color;
    m.ambient = 1;
    m.diffuse = 0;
    return m;
}

inline ShapeDesc sphere_shape(Point3f center, float radius, const std::string& material) {
    ShapeDesc s;
    s.kind = ShapeDesc::Kind::Sphere;
    s.center = center;
    s.radius = radius;
    s.material = material;
    return s;
}

inline ShapeDesc polygon_shape(std::vector<Point3f> points, const std::string& material) {
    ShapeDesc s;
    s.kind = ShapeDesc::Kind::Polygon;
    s.points = std::move(points);
    s.material = material;
    return s;
}

inline Film render(const SceneDesc& desc, int threads = 1, RayStats* stats = nullptr,
                   AccelKind accel = AccelKind::Bvh) {
    auto scene = build_scene(desc, accel);
    Film film(scene->camera.width(), scene->camera.height());
    RenderOptions options;
    options.threads = threads;
    DistributionIntegrator().render(*scene, film, options, stats);
    return film;
}

}  // namespace lucent::testing
