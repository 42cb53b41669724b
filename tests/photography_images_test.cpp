// SPDX-License-Identifier: MIT
// Light from the sky and the physical camera, checked against closed forms: a diffuse floor
// under an environment map of known irradiance (path tracing and Whitted's shadow rays), the
// white furnace inside a map, the floor under Preetham's sky and sun against a quadrature of
// the model, and one stop per doubling of shutter time or ISO.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "lucent/io/image_io.h"
#include "lucent/scene/sky.h"
#include "test_scenes.h"

namespace lucent {
namespace {

using testing::camera_scene;
using testing::render;
using testing::sphere_shape;

double mean_red(const Film& film) {
    double sum = 0;
    for (const Color& c : film.pixels()) sum += c.r;
    return sum / double(film.pixels().size());
}

// Writes a map to a temporary EXR and points the scene's environment at it.
void use_map(SceneDesc& d, const Film& map, const std::string& name) {
    std::string path = (std::filesystem::temp_directory_path() /
                        (name + "-" + std::to_string(::getpid()) + ".exr"))
                           .string();
    write_image(map, path);
    d.environment.kind = EnvironmentDesc::Kind::Map;
    d.environment.file = path;
}

// A floor y = 0 facing up, seen from straight above.
SceneDesc floor_from_above(const std::string& integrator, int spp) {
    SceneDesc d = camera_scene(24, 24, 40, {0, 2, 0}, {0, 0, 0}, {0, 0, -1}, spp);
    d.settings.integrator = integrator;
    d.settings.max_depth = 2;
    MaterialDesc m;
    m.name = "floor";
    if (integrator == "path") {
        m.type = "diffuse";
        m.color = Color(0.5f);
    } else {  // Whitted's weights: kd C N.L per unit of light, no ambient
        m.color = Color(1);
        m.diffuse = 0.5f;
        m.ambient = 0;
    }
    d.materials.push_back(m);
    ShapeDesc plane;
    plane.kind = ShapeDesc::Kind::Plane;
    plane.normal = Normal3f(0, 1, 0);
    plane.material = "floor";
    d.shapes.push_back(plane);
    return d;
}

// A sky of radiance c cos(theta) above the horizon and black below: the irradiance of an
// upward floor is the integral of c cos^2 over the hemisphere, 2 pi c / 3, so a diffuse floor of
// albedo rho shows rho / pi * 2 pi c / 3 = 2 rho c / 3.
Film cosine_sky(int width, int height, float c) {
    Film map(width, height);
    for (int y = 0; y < height / 2; ++y)
        for (int x = 0; x < width; ++x)
            map.at(x, y) = Color(c * std::cos(float(M_PI) * (y + 0.5f) / height));
    return map;
}

TEST(EnvironmentImage, PathTracedFloorShowsTheMapsIrradiance) {
    SceneDesc d = floor_from_above("path", 64);
    use_map(d, cosine_sky(128, 64, 3), "cosine-sky-path");
    EXPECT_NEAR(mean_red(render(d, 2)), 2 * 0.5 * 3 / 3.0, 0.01);
}

TEST(EnvironmentImage, WhittedShadowRaysSampleTheMap) {
    SceneDesc d = floor_from_above("whitted", 64);
    use_map(d, cosine_sky(128, 64, 3), "cosine-sky-whitted");
    EXPECT_NEAR(mean_red(render(d, 2)), 2 * 0.5 * 3 / 3.0, 0.01);
}

TEST(EnvironmentImage, WhiteFurnaceInsideAConstantMap) {
    // A convex Lambertian sphere of albedo 0.8 under radiance 1 from everywhere shows 0.8; the
    // map around it shows 1, exactly.
    SceneDesc d = camera_scene(32, 32, 30, {0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 64);
    d.settings.integrator = "path";
    MaterialDesc m;
    m.name = "grey";
    m.type = "diffuse";
    m.color = Color(0.8f);
    d.materials.push_back(m);
    d.shapes.push_back(sphere_shape({0, 0, 0}, 1, "grey"));
    Film map(32, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) map.at(x, y) = Color(1);
    use_map(d, map, "furnace");
    Film image = render(d, 2);
    double inside = 0, outside_error = 0;
    int n_inside = 0;
    auto scene = build_scene(d);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            // Pixels wholly on the sphere or wholly off it: their corners and centre agree.
            int hits = 0;
            for (auto [fx, fy] : {std::pair{0.5f, 0.5f}, {0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f},
                                  {1.0f, 1.0f}}) {
                SurfaceHit hit;
                hits += scene->intersect(scene->camera.generate_ray(x + fx, y + fy), &hit);
            }
            if (hits == 5) {
                inside += image.at(x, y).r;
                ++n_inside;
            } else if (hits == 0) {
                outside_error = std::max(outside_error, std::fabs(image.at(x, y).r - 1.0));
            }
        }
    ASSERT_GT(n_inside, 100);
    EXPECT_NEAR(inside / n_inside, 0.8, 0.01);
    EXPECT_LT(outside_error, 1e-5);
}

TEST(SkyImage, FloorUnderSunAndSkyMatchesTheModelsIrradiance) {
    const float elevation = 35, turbidity = 3;
    SceneDesc d = floor_from_above("path", 64);
    d.environment.kind = EnvironmentDesc::Kind::Sky;
    float e = elevation * float(M_PI) / 180;
    d.environment.sun = Vector3f(0.3f * std::cos(e), std::sin(e), -0.95f * std::cos(e));
    d.environment.sun = normalize(d.environment.sun);
    d.environment.turbidity = turbidity;
    Film image = render(d, 2);

    // The expectation, independently: the sun's irradiance L omega cos(theta_s) plus the sky's,
    // integrated from the model's radiance by the midpoint rule, times rho / pi.
    PreethamSky sky(d.environment.sun, turbidity);
    const float omega = 2 * float(M_PI) * (1 - std::cos(kSunAngularRadius));
    double E = luminance(sky.sun_radiance()) * omega * d.environment.sun.y;
    double E_sun = E;
    const int nt = 400, np = 800;
    for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
            double theta = (i + 0.5) * (M_PI / 2) / nt, phi = (j + 0.5) * 2 * M_PI / np;
            Vector3f w(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                       float(std::sin(theta) * std::sin(phi)));
            E += luminance(sky.radiance(w)) * std::cos(theta) * std::sin(theta) * (M_PI / 2 / nt) *
                 (2 * M_PI / np);
        }
    ASSERT_GT(E_sun, 0.5 * E);  // the sun gives most of it
    double expected = 0.5 / M_PI * E;
    double measured = 0;
    for (const Color& c : image.pixels()) measured += luminance(c);
    measured /= double(image.pixels().size());
    EXPECT_NEAR(measured, expected, 0.02 * expected);
}

TEST(DistantDiskImage, DirectionalLightGivenASizeKeepsItsIrradiance) {
    for (const char* integrator : {"path", "whitted"}) {
        double mean[2];
        for (int sized = 0; sized < 2; ++sized) {
            SceneDesc d = floor_from_above(integrator, 16);
            LightDesc sun;
            sun.kind = LightDesc::Kind::Directional;
            sun.direction = Vector3f(0.3f, -1, 0.2f);
            sun.color = Color(2);
            sun.angle = sized ? 10 : 0;
            d.lights.push_back(sun);
            mean[sized] = mean_red(render(d, 2));
        }
        // The disk's cone averages cos over 5 degrees about the axis: 1 - 2e-3 relative at most.
        EXPECT_NEAR(mean[1], mean[0], 5e-3 * mean[0]) << integrator;
    }
}

TEST(PhysicalCameraImage, DoublingShutterOrIsoAddsOneStopToEveryPixel) {
    SceneDesc d = floor_from_above("path", 4);
    LightDesc sun;
    sun.kind = LightDesc::Kind::Directional;
    sun.direction = Vector3f(0.3f, -1, 0.2f);
    sun.color = Color(5e4f, 4e4f, 3e4f);
    d.lights.push_back(sun);
    d.camera.physical = true;
    d.camera.iso = 100;
    d.camera.exposure_time = 1.0f / 250;
    Film base = render(d, 2);
    d.camera.exposure_time = 1.0f / 125;
    Film slower = render(d, 2);
    d.camera.exposure_time = 1.0f / 250;
    d.camera.iso = 200;
    Film faster_film = render(d, 2);
    ASSERT_GT(mean_red(base), 0.01);
    for (size_t i = 0; i < base.pixels().size(); ++i) {
        EXPECT_NEAR(slower.pixels()[i].g, 2 * base.pixels()[i].g, 1e-5 * base.pixels()[i].g);
        EXPECT_NEAR(faster_film.pixels()[i].g, 2 * base.pixels()[i].g, 1e-5 * base.pixels()[i].g);
    }
}

}  // namespace
}  // namespace lucent
