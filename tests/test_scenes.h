// SPDX-License-Identifier: MIT
// Helpers for tests that build small scenes in code and render them.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "lucent/render/distribution.h"
#include "lucent/render/film.h"
#include "lucent/render/sppm.h"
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

/// A material of the path tracer's kind (`type:` diffuse, dielectric...), of index 1.5.
inline MaterialDesc typed(const std::string& name, const std::string& type, Color color) {
    MaterialDesc m;
    m.name = name;
    m.type = type;
    m.color = color;
    m.ior = 1.5f;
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

inline SceneDesc camera_scene(int width, int height, float fov, Point3f from, Point3f at,
                              Vector3f up, int spp) {
    SceneDesc d;
    d.source = "test";
    d.camera.from = from;
    d.camera.at = at;
    d.camera.up = up;
    d.camera.fov = fov;
    d.camera.width = width;
    d.camera.height = height;
    d.background = Color(0);
    d.settings.spp = spp;
    return d;
}

inline MaterialDesc white_diffuse() {
    MaterialDesc m;
    m.name = "white";
    m.ambient = 0;
    m.diffuse = 1;
    return m;
}

inline ShapeDesc ground_plane(const std::string& material) {
    ShapeDesc p;
    p.kind = ShapeDesc::Kind::Plane;
    p.normal = Normal3f(0, 0, 1);
    p.offset = 0;
    p.material = material;
    return p;
}

// Where the pinhole ray through image position (fx, fy) meets the plane z = 0.
inline Point3f ground_point(const Scene& scene, float fx, float fy) {
    Ray r = scene.camera.generate_ray(fx, fy);
    return r.at(-r.o.z / r.d.z);
}

// The mean of f over an 8 x 8 grid in pixel (x, y): what the box filter's pixel shows.
inline double pixel_mean(int x, int y, const std::function<double(float, float)>& f) {
    double sum = 0;
    for (int k = 0; k < 64; ++k) sum += f(x + (k % 8 + 0.5f) / 8, y + (k / 8 + 0.5f) / 8);
    return sum / 64;
}

// Form factor from a point to a rectangle parallel to its surface, at height h, with the
// rectangle [x0, x1] x [y0, y1] relative to the point: sums of corner rectangles (Howell C-11).
inline double rect_form_factor(double x0, double x1, double y0, double y1, double h) {
    auto corner = [&](double x, double y) {
        double a = std::fabs(x) / h, b = std::fabs(y) / h;
        double f = (a / std::sqrt(1 + a * a) * std::atan(b / std::sqrt(1 + a * a)) +
                    b / std::sqrt(1 + b * b) * std::atan(a / std::sqrt(1 + b * b))) /
                   (2 * M_PI);
        return (x < 0 ? -f : f) * (y < 0 ? -1 : 1);
    };
    return corner(x1, y1) - corner(x0, y1) - corner(x1, y0) + corner(x0, y0);
}

/// A 1 x 2 panel of radiance 2 at height 1 above the floor z = 0, facing down to it, spanning
/// x in [-0.5, 0.5], y in [-1, 1]; visible: also an emitting shape that rays hit.
inline LightDesc floor_panel(bool visible) {
    LightDesc panel;
    panel.kind = LightDesc::Kind::Rect;
    panel.corner = Point3f(-0.5f, -1, 1);
    panel.edge_u = Vector3f(0, 2, 0);
    panel.edge_v = Vector3f(1, 0, 0);  // edge_u x edge_v points down, to the floor
    panel.color = Color(2);
    panel.visible = visible;
    return panel;
}

inline Film render(const SceneDesc& desc, int threads = 1, RayStats* stats = nullptr,
                   AccelKind accel = AccelKind::Bvh) {
    auto scene = build_scene(desc, accel);
    Film film(scene->camera.width(), scene->camera.height());
    RenderOptions options;
    options.threads = threads;
    // SPPM's photons are a pass of their own, which the pixel loop does not run.
    if (scene->settings.integrator == "sppm")
        return SppmIntegrator().render_image(*scene, options, stats);
    film = DistributionIntegrator().render_image(*scene, options, stats);
    return film;
}

}  // namespace lucent::testing
