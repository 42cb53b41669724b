// SPDX-License-Identifier: MIT
// `lucent explain` against the render and against hand-worked rays: the explained pixel is the
// rendered pixel bit for bit, the tree of a ray through a glass slab has the distances and
// directions Snell's law gives, and broken samples are counted and kept out of the image.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <random>

#include "lucent/app/explain.h"
#include "lucent/io/nff_reader.h"
#include "lucent/io/yaml_reader.h"
#include "lucent/render/distribution.h"
#include "lucent/render/ray_tree.h"
#include "test_scenes.h"

namespace lucent {
namespace {

using testing::polygon_shape;

// Renders the scene and checks render_one_pixel against many pixels of it, exactly.
void expect_pixels_reproduced(const SceneDesc& desc, int count) {
    auto scene = build_scene(desc);
    Film film(scene->camera.width(), scene->camera.height());
    RenderOptions options;
    options.threads = 2;
    film = DistributionIntegrator().render_image(*scene, options, nullptr);
    std::mt19937 rng(12111);
    for (int i = 0; i < count; ++i) {
        int x = int(rng() % film.width()), y = int(rng() % film.height());
        RayStats stats;
        Color c = render_one_pixel(*scene, x, y, stats);
        const Color& r = film.at(x, y);
        EXPECT_TRUE(c.r == r.r && c.g == r.g && c.b == r.b)
            << desc.source << " pixel (" << x << ", " << y << "): " << c.r << " " << c.g << " "
            << c.b << " rendered " << r.r << " " << r.g << " " << r.b;
    }
}

std::string scene_path(const std::string& name) {
    return std::string(LUCENT_SOURCE_DIR) + "/scenes/" + name;
}

TEST(Explain, PixelIsTheRenderedPixelForWhitted) {
    SceneDesc d = read_yaml_scene(scene_path("whitted.yaml"));
    d.camera.width = 96;
    d.camera.height = 54;
    expect_pixels_reproduced(d, 60);
}

TEST(Explain, PixelIsTheRenderedPixelWithSamplesFiltersAndAdaptiveBatches) {
    SceneDesc d = read_yaml_scene(scene_path("gallery/distribution.yaml"));
    d.camera.width = 48;
    d.camera.height = 30;
    d.settings.spp = 4;
    d.settings.filter = "mitchell";
    d.settings.adaptive_threshold = 0.05f;
    d.settings.max_spp = 12;
    expect_pixels_reproduced(d, 40);
    d.settings.filter = "gaussian";
    d.settings.sampler = "stratified";
    d.settings.adaptive_threshold = 0;
    expect_pixels_reproduced(d, 30);
}

TEST(Explain, PixelIsTheRenderedPixelForThePathTracer) {
    SceneDesc d = read_yaml_scene(scene_path("gallery/distribution.yaml"));
    d.camera.width = 40;
    d.camera.height = 24;
    d.settings.integrator = "path";
    d.settings.spp = 4;
    d.settings.filter = "mitchell";
    expect_pixels_reproduced(d, 40);
    d.settings.adaptive_threshold = 0.1f;
    d.settings.max_spp = 12;
    d.settings.filter = "box";
    expect_pixels_reproduced(d, 30);
}

TEST(Explain, PixelIsTheRenderedPixelForAnNffScene) {
    std::string path = std::string(LUCENT_SOURCE_DIR) + "/scenes/spd/balls-s2.nff";
    SceneDesc d = read_nff(path);
    d.camera.width = d.camera.height = 64;
    d.settings.spp = 2;
    d.settings.light_radius = 0.1f;
    expect_pixels_reproduced(d, 40);
}

// A camera at the origin looking down -z through a glass slab (z from -1 to -2, ior 1.5, no
// reflection) at a white floor z = -5 lit from behind the camera.
SceneDesc slab_scene() {
    SceneDesc d;
    d.source = "slab";
    d.camera.from = Point3f(0, 0, 0);
    d.camera.at = Point3f(0, 0, -1);
    d.camera.fov = 90;
    d.camera.width = d.camera.height = 3;
    MaterialDesc glass;
    glass.name = "glass";
    glass.ambient = 0;
    glass.diffuse = 0;
    glass.transmission = Color(1);
    glass.ior = 1.5f;
    glass.two_sided = false;
    d.materials.push_back(glass);
    MaterialDesc floor;
    floor.name = "floor";
    floor.ambient = 0;
    d.materials.push_back(floor);
    const float s = 50;
    // Front face towards the camera (+z normal), back face towards the floor (-z normal).
    d.shapes.push_back(polygon_shape({{-s, -s, -1}, {s, -s, -1}, {s, s, -1}, {-s, s, -1}}, "glass"));
    d.shapes.push_back(polygon_shape({{-s, -s, -2}, {-s, s, -2}, {s, s, -2}, {s, -s, -2}}, "glass"));
    d.shapes.push_back(polygon_shape({{-s, -s, -5}, {s, -s, -5}, {s, s, -5}, {-s, s, -5}}, "floor"));
    LightDesc light;
    light.position = Point3f(0, 0, 1);
    d.lights.push_back(light);
    return d;
}

std::vector<RayNode> tree_of(const Scene& scene, int x, int y, Color* sample) {
    SamplingPlan plan = make_sampling_plan(scene.settings);
    Sampler sampler(plan.sampler, plan.spp, plan.seed);
    RayTreeRecorder tree;
    RayStats stats;
    Point2f film;
    *sample = trace_pixel_sample(scene, plan, sampler, x, y, 0, &film, stats, &tree);
    return tree.nodes();
}

TEST(Explain, RayThroughAGlassSlabHasTheHandWorkedTree) {
    auto scene = build_scene(slab_scene());
    Color sample;
    // Pixel (2, 1): the view plane at distance 1 spans [-1, 1]; its centre is at x = 2/3.
    std::vector<RayNode> nodes = tree_of(*scene, 2, 1, &sample);
    ASSERT_EQ(nodes.size(), 3u);
    const double dx = 2.0 / 3, len = std::sqrt(dx * dx + 1);
    const double sin1 = dx / len, sin2 = sin1 / 1.5, cos2 = std::sqrt(1 - sin2 * sin2);

    const RayNode& eye = nodes[0];
    EXPECT_EQ(eye.kind, RayKind::Camera);
    ASSERT_TRUE(eye.has_hit);
    EXPECT_NEAR(eye.hit.t, len, 1e-5);  // reaches z = -1 at distance |(2/3, 0, -1)|
    EXPECT_TRUE(eye.hit.front_face);
    EXPECT_TRUE(eye.entering);
    EXPECT_EQ(scene->material_names[eye.hit.material], "glass");
    EXPECT_EQ(scene->shape_info[scene->shape_of(eye.hit)].kind, ShapeDesc::Kind::Polygon);
    EXPECT_EQ(scene->shape_of(eye.hit), 0);
    ASSERT_EQ(eye.children.size(), 1u);

    // Inside: bent towards the normal by Snell's law, 1 unit of depth at cos2.
    const RayNode& inside = nodes[eye.children[0]];
    EXPECT_EQ(inside.kind, RayKind::Transmitted);
    EXPECT_EQ(inside.depth, 2);
    EXPECT_NEAR(inside.ray.d.x, sin2, 1e-5);
    EXPECT_NEAR(inside.ray.d.z, -cos2, 1e-5);
    ASSERT_TRUE(inside.has_hit);
    // Spawned rays start p_error off the surface (here about 4e-4: the slab's corners are 50
    // away), so the glass they still cross is 1 - p_error thick.
    const double off1 = eye.hit.p_error, off2 = inside.hit.p_error;
    EXPECT_GT(off1, 0);
    EXPECT_LT(off1, 1e-3);
    EXPECT_NEAR(inside.ray.o.z, -1 - off1, 1e-6);
    EXPECT_NEAR(inside.hit.t, (1 - off1) / cos2, 2e-5);
    EXPECT_FALSE(inside.hit.front_face);  // the back polygon faces -z, the way the ray goes
    EXPECT_FALSE(inside.entering);        // so the ray leaves the glass there
    EXPECT_EQ(scene->shape_of(inside.hit), 1);
    ASSERT_EQ(inside.children.size(), 1u);

    // Out again parallel to the eye ray, 3 units of depth to the floor.
    const RayNode& out = nodes[inside.children[0]];
    EXPECT_EQ(out.depth, 3);
    EXPECT_NEAR(out.ray.d.x, sin1, 1e-5);
    ASSERT_TRUE(out.has_hit);
    EXPECT_NEAR(out.hit.t, (3 - off2) * len, 2e-5);
    // The slab shifts the ray sideways by its thickness times tan of the inner angle.
    EXPECT_NEAR(out.hit.p.x, dx + (1 - off1) * sin2 / cos2 + (3 - off2) * dx, 2e-5);
    EXPECT_NEAR(out.hit.p.z, -5, 1e-5);
    EXPECT_EQ(scene->material_names[out.hit.material], "floor");
    ASSERT_EQ(out.shadows.size(), 1u);
    EXPECT_TRUE(out.shadows[0].traced);
    EXPECT_NEAR(out.shadows[0].visible.r, 1, 1e-6);  // through kt = 1 glass twice

    // The colour: the floor's diffuse term, passed back through kt = 1 twice.
    Vector3f to_light = normalize(Point3f(0, 0, 1) - out.hit.p);
    EXPECT_NEAR(out.radiance.r, to_light.z, 1e-5);
    EXPECT_EQ(eye.radiance, sample);
    EXPECT_EQ(inside.kt, Color(1));
}

TEST(Explain, JsonAndSvgDescribeTheSameTree) {
    auto scene = build_scene(slab_scene());
    Color sample;
    std::vector<RayNode> nodes = tree_of(*scene, 1, 1, &sample);
    YAML::Node json = YAML::Load(ray_tree_json(*scene, nodes));  // JSON is YAML
    EXPECT_EQ(json["kind"].as<std::string>(), "camera");
    EXPECT_NEAR(json["hit"]["t"].as<double>(), 1, 1e-5);
    EXPECT_EQ(json["children"][0]["kind"].as<std::string>(), "transmitted");
    EXPECT_EQ(json["children"][0]["children"][0]["hit"]["material"].as<std::string>(), "floor");
    std::string svg = ray_tree_svg(*scene, nodes);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("[3]"), std::string::npos);
    std::string text = ray_tree_text(*scene, nodes);
    EXPECT_NE(text.find("transmitted ray"), std::string::npos);
    EXPECT_NE(text.find("material 'floor'"), std::string::npos);
    EXPECT_NE(text.find("entering"), std::string::npos);
}

TEST(Explain, BrokenSamplesAreCountedAndKeptOutOfTheImage) {
    SceneDesc d = slab_scene();
    d.camera.width = d.camera.height = 8;
    auto scene = build_scene(d);
    scene->materials[1].color = Color(std::nanf(""), 0, 0);  // the floor turns NaN
    Film film(8, 8);
    RayStats stats;
    RenderOptions options;
    options.threads = 2;
    film = DistributionIntegrator().render_image(*scene, options, &stats);
    EXPECT_EQ(stats.problems[int(SampleProblem::NaN)], 64u);
    EXPECT_EQ(stats.first_problem_pixel[int(SampleProblem::NaN)], 0u);  // pixel (0, 0)
    for (const Color& c : film.pixels()) EXPECT_FALSE(std::isnan(c.r) || std::isnan(c.g));
    scene->materials[1].color = Color(-1, 0, 0);
    RayStats negative;
    film = DistributionIntegrator().render_image(*scene, options, &negative);
    EXPECT_EQ(negative.problems[int(SampleProblem::Negative)], 64u);
}

}  // namespace
}  // namespace lucent
