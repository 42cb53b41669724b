// SPDX-License-Identifier: MIT
// SPPM against the path tracer on a scene both can render: a diffuse box lit by a panel in its
// ceiling, where the two estimate the same image (SPPM with the bias of its shrinking radius).
#include <gtest/gtest.h>

#include <cmath>

#include "lucent/render/sppm.h"
#include "test_scenes.h"

namespace lucent {
namespace {

using testing::polygon_shape;

MaterialDesc diffuse(const std::string& name, Color color) {
    return testing::typed(name, "diffuse", color);
}

// A unit Cornell box, open to the camera at y = 0, with a panel of radiance 12 in its ceiling.
SceneDesc diffuse_box(int size) {
    SceneDesc d = testing::camera_scene(size, size, 48, {0.5f, -1.1f, 0.5f}, {0.5f, 0.5f, 0.5f},
                                        {0, 0, 1}, 1);
    d.materials = {diffuse("white", Color(0.7f)), diffuse("red", Color(0.7f, 0.1f, 0.1f)),
                   diffuse("green", Color(0.1f, 0.7f, 0.1f))};
    d.shapes = {polygon_shape({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, "white"),
                polygon_shape({{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}, "white"),
                polygon_shape({{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}}, "white"),
                polygon_shape({{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}, "red"),
                polygon_shape({{1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}}, "green")};
    LightDesc panel;
    panel.kind = LightDesc::Kind::Rect;
    panel.corner = Point3f(0.35f, 0.35f, 0.999f);
    panel.edge_u = Vector3f(0, 0.3f, 0);
    panel.edge_v = Vector3f(0.3f, 0, 0);  // edge_u x edge_v points down, into the box
    panel.color = Color(12);
    d.lights = {panel};
    return d;
}

double mean(const Film& f) {
    double s = 0;
    for (const Color& c : f.pixels()) s += c.r + c.g + c.b;
    return s / (3.0 * f.pixels().size());
}

double rmse(const Film& a, const Film& b) {
    double s = 0;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        const Color &x = a.pixels()[i], &y = b.pixels()[i];
        s += (x.r - y.r) * (x.r - y.r) + (x.g - y.g) * (x.g - y.g) + (x.b - y.b) * (x.b - y.b);
    }
    return std::sqrt(s / (3.0 * a.pixels().size()));
}

TEST(SppmImage, DiffuseBoxConvergesToThePathTracersImage) {
    const int size = 16;
    SceneDesc path = diffuse_box(size);
    path.settings.integrator = "path";
    path.settings.spp = 1024;
    path.settings.max_depth = 6;
    Film reference = testing::render(path, 2);

    auto sppm_image = [&](int iterations) {
        SceneDesc d = diffuse_box(size);
        d.settings.integrator = "sppm";
        d.settings.spp = iterations;
        d.settings.photons = 20000;
        d.settings.max_depth = 6;
        d.settings.sppm_radius = 0.05f;
        auto scene = build_scene(d, AccelKind::Bvh);
        RenderOptions options;
        options.threads = 2;
        return SppmIntegrator().render_image(*scene, options, nullptr);
    };
    Film few = sppm_image(4), many = sppm_image(48);
    std::printf("mean: path %.5f, sppm %.5f (4 iterations) %.5f (48); rmse %.5f, %.5f\n",
                mean(reference), mean(few), mean(many), rmse(few, reference),
                rmse(many, reference));
    EXPECT_NEAR(mean(many), mean(reference), 0.01 * mean(reference));
    EXPECT_LT(rmse(many, reference), 0.7 * rmse(few, reference));
}

}  // namespace
}  // namespace lucent
