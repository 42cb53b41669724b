// SPDX-License-Identifier: MIT
// SPPM's parts checked against what can be worked out apart from it: the progressive rule by
// hand and step by step, the photons' split over the lights by chi-square, the power that a
// glass sphere focuses onto the floor by a quadrature of Fresnel's equations, and the image's
// independence of the thread count.
#include "lucent/render/sppm.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lucent/scene/build_scene.h"
#include "lucent/scene/scene.h"
#include "statistics.h"
#include "test_scenes.h"

namespace lucent {
namespace {

using testing::camera_scene;
using testing::ground_plane;
using testing::sphere_shape;
using testing::typed;


// A glass sphere of radius 1 at height 2 over a diffuse floor (z = 0), lit from straight above
// by a directional light of irradiance E = 1 (or a point light high above).
SceneDesc glass_sphere_scene(int size, bool directional) {
    SceneDesc d = camera_scene(size, size, 50, {0, -5, 4}, {0, 0, 1}, {0, 0, 1}, 4);
    d.settings.integrator = "sppm";
    d.materials = {typed("floor", "diffuse", Color(0.8f)), typed("glass", "dielectric", Color(1))};
    d.shapes = {ground_plane("floor"), sphere_shape({0, 0, 2}, 1, "glass")};
    LightDesc light;
    if (directional) {
        light.kind = LightDesc::Kind::Directional;
        light.direction = Vector3f(0, 0, -1);
        light.color = Color(1);
    } else {
        light.kind = LightDesc::Kind::Point;
        light.position = Point3f(0.5f, 0.3f, 8);
        light.color = Color(40);
    }
    d.lights = {light};
    return d;
}

TEST(Sppm, ProgressiveRuleByHand) {
    // N = 0, r = 1: 3 photons of flux 6 with alpha 2/3 keep N = 2, r^2 = 2/3 and tau = 4.
    SppmPixel p;
    p.radius = 1;
    sppm_update(p, 3, Color(6), 2.0f / 3);
    EXPECT_FLOAT_EQ(p.photons, 2);
    EXPECT_FLOAT_EQ(p.radius * p.radius, 2.0f / 3);
    EXPECT_FLOAT_EQ(p.flux.r, 4);
    // No photon: nothing changes.
    sppm_update(p, 0, Color(0), 2.0f / 3);
    EXPECT_FLOAT_EQ(p.photons, 2);
    EXPECT_FLOAT_EQ(p.radius * p.radius, 2.0f / 3);
    // 6 more of flux 3: N = 2 + 4 = 6, r^2 = 2/3 * 6/8 = 1/2, tau = (4 + 3) * 6/8 = 5.25.
    sppm_update(p, 6, Color(3), 2.0f / 3);
    EXPECT_FLOAT_EQ(p.photons, 6);
    EXPECT_FLOAT_EQ(p.radius * p.radius, 0.5f);
    EXPECT_FLOAT_EQ(p.flux.r, 5.25f);
    EXPECT_EQ(p.last_photons, 6);
}

TEST(Sppm, RadiusSequenceOfARenderFollowsTheRule) {
    // Every pixel's radius and photon count, iteration after iteration, recomputed in double
    // from the previous state and the photons it received.
    SceneDesc d = glass_sphere_scene(12, false);
    d.settings.spp = 6;
    d.settings.photons = 20000;
    d.settings.sppm_alpha = 0.5f;
    d.settings.sppm_radius = 0.5f;
    auto scene = build_scene(d, AccelKind::Bvh);
    std::vector<SppmPixel> before(size_t(12 * 12));
    for (SppmPixel& p : before) p.radius = 0.5f;
    int checked = 0, iterations = 0;
    SppmIntegrator sppm;
    sppm.on_iteration = [&](int iteration, const std::vector<SppmPixel>& pixels) {
        EXPECT_EQ(iteration, iterations++);
        for (size_t i = 0; i < pixels.size(); ++i) {
            const SppmPixel &a = before[i], &b = pixels[i];
            const double m = double(b.last_photons);
            const double n = a.photons + 0.5 * m;
            const double r = m > 0 ? a.radius * std::sqrt(n / (a.photons + m)) : a.radius;
            ASSERT_NEAR(b.photons, n, 1e-6 * n);
            ASSERT_NEAR(b.radius, r, 1e-6 * r);
            if (m > 0) ++checked;
        }
        before = pixels;
    };
    SampleFilm film(12, 12);
    RenderOptions options;
    sppm.render(*scene, film, options, nullptr);
    EXPECT_EQ(iterations, 6);
    EXPECT_GT(checked, 100) << "many updates received photons (the caustic's pixels)";
}

// The power of the photons that reach a diffuse sphere of radius 5 about the origin first.
double landed_power(SceneDesc d, int photons) {
    d.materials.push_back(typed("wall", "diffuse", Color(0.5f)));
    d.shapes.push_back(sphere_shape({0, 0, 0}, 5, "wall"));
    auto scene = build_scene(d, AccelKind::Bvh);
    std::vector<RayStats> per_thread(2);
    double sum[2] = {0, 0};
    trace_photons(*scene, 0, photons, 2,
                  [&](const PhotonHit& hit, int thread) {
                      if (hit.depth == 0) sum[thread] += hit.power.g;
                  },
                  per_thread);
    return (sum[0] + sum[1]) / photons;
}

TEST(Sppm, EachLightKindsPhotonsCarryItsPower) {
    // Inside the sphere all of a light's power lands on it; from outside (parallel light, the
    // environment) the power that crosses its cross-section, or its whole surface.
    const SceneDesc empty = camera_scene(8, 8, 50, {0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 1);
    struct Case {
        const char* what;
        LightDesc light;
        double power;
    };
    std::vector<Case> cases;
    LightDesc l;
    l.position = Point3f(0.3f, -0.2f, 0.1f);
    l.color = Color(2);
    cases.push_back({"point, 4 pi I", l, 4 * M_PI * 2});
    l.radius = 0.5f;
    cases.push_back({"point of radius 0.5, 4 pi I", l, 4 * M_PI * 2});
    l = LightDesc();
    l.kind = LightDesc::Kind::Rect;
    l.corner = Point3f(-0.5f, -1, 1);
    l.edge_u = Vector3f(0, 2, 0);
    l.edge_v = Vector3f(1, 0, 0);
    l.color = Color(1);
    cases.push_back({"rect, pi A L", l, M_PI * 2});
    l.two_sided = true;
    cases.push_back({"two-sided rect, 2 pi A L", l, 2 * M_PI * 2});
    l = LightDesc();
    l.kind = LightDesc::Kind::Disk;
    l.position = Point3f(0, 0, 1);
    l.radius = 0.5f;
    l.color = Color(2);
    cases.push_back({"disk, pi (pi r^2) L", l, M_PI * M_PI * 0.25 * 2});
    l = LightDesc();
    l.kind = LightDesc::Kind::Sphere;
    l.position = Point3f(0, 1, 0);
    l.radius = 0.5f;
    l.color = Color(1);
    cases.push_back({"sphere, 4 pi^2 r^2 L", l, 4 * M_PI * M_PI * 0.25});
    l = LightDesc();
    l.kind = LightDesc::Kind::Directional;
    l.direction = Vector3f(0.3f, -1, 0.2f);
    l.color = Color(1.5f);
    cases.push_back({"directional, E pi R^2 of the sphere", l, 1.5 * M_PI * 25});
    for (const Case& c : cases) {
        SceneDesc d = empty;
        d.lights = {c.light};
        EXPECT_NEAR(landed_power(d, 40000), c.power, 0.01 * c.power) << c.what;
    }
    // An emissive triangle of area 0.5 and radiance 3: pi A L.
    SceneDesc d = empty;
    MaterialDesc lamp = typed("lamp", "diffuse", Color(0));
    lamp.emission = Color(3);
    d.materials = {lamp};
    d.shapes = {testing::polygon_shape({{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, "lamp")};
    EXPECT_NEAR(landed_power(d, 40000), M_PI * 0.5 * 3, 0.01 * M_PI * 1.5) << "emissive mesh";
    // A constant environment of radiance L lights the outside: pi L on each of 4 pi r^2.
    d = empty;
    d.background = Color(0.25f);
    EXPECT_NEAR(landed_power(d, 40000), 4 * M_PI * M_PI * 25 * 0.25, 0.01 * M_PI * M_PI * 25)
        << "environment";
}

TEST(Sppm, PhotonCountsPerLightFollowThePowerSplit) {
    SceneDesc d = camera_scene(8, 8, 50, {0, -5, 2}, {0, 0, 0}, {0, 0, 1}, 1);
    d.settings.sampler = "independent";  // a multinomial draw, as the chi-square test assumes
    d.materials = {typed("floor", "diffuse", Color(0.5f))};
    d.shapes = {testing::polygon_shape({{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}}, "floor")};
    LightDesc point, rect, sphere;
    point.position = Point3f(0, 0, 3);
    point.color = Color(2);  // 4 pi I = 8 pi
    rect.kind = LightDesc::Kind::Rect;
    rect.corner = Point3f(-0.5f, -1, 2);
    rect.edge_u = Vector3f(0, 2, 0);
    rect.edge_v = Vector3f(1, 0, 0);
    rect.color = Color(1);  // pi A L = 2 pi
    rect.visible = false;
    sphere.kind = LightDesc::Kind::Sphere;
    sphere.position = Point3f(1, 1, 1);
    sphere.radius = 0.5f;
    sphere.color = Color(3);  // 4 pi^2 r^2 L = 3 pi^2
    sphere.visible = false;
    d.lights = {point, rect, sphere};
    auto scene = build_scene(d, AccelKind::Bvh);
    const double power[3] = {8 * M_PI, 2 * M_PI, 3 * M_PI * M_PI};
    const double total = power[0] + power[1] + power[2];
    const int photons = 30000;
    std::vector<RayStats> per_thread(2);
    std::vector<uint64_t> emitted;
    trace_photons(*scene, 0, photons, 2, [](const PhotonHit&, int) {}, per_thread, &emitted);
    ASSERT_EQ(emitted.size(), 3u);
    std::vector<double> observed, expected;
    for (int i = 0; i < 3; ++i) {
        observed.push_back(double(emitted[i]));
        expected.push_back(photons * power[i] / total);
    }
    EXPECT_GT(testing::chi_square_p_value(observed, expected), 0.01)
        << emitted[0] << " " << emitted[1] << " " << emitted[2];
}

// Fresnel reflectance of unpolarised light from air into glass of index eta at incidence
// cos_i (Hecht's s and p amplitudes); the same inside at the refracted angle.
double fresnel(double cos_i, double eta) {
    double sin_t = std::sqrt(std::max(0.0, 1 - cos_i * cos_i)) / eta;
    double cos_t = std::sqrt(std::max(0.0, 1 - sin_t * sin_t));
    double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    return 0.5 * (rs * rs + rp * rp);
}

TEST(Sppm, GlassSphereSendsTheFresnelTransmittedPowerToTheFloor) {
    // Parallel light of irradiance E onto a glass sphere of radius r: the ray at impact
    // parameter b meets the surface at theta_i = asin(b / r) and inside at theta_t every time.
    // It leaves after k internal reflections with the share (1 - F)^2 F^k, turned by
    // 2 (theta_i - theta_t) + k (pi - 2 theta_t); the outer reflection F is turned by
    // pi - 2 theta_i. Every share leaving downwards reaches the infinite floor. Averaged over
    // the disk (b^2 uniform) by the midpoint rule.
    const double eta = 1.5, r = 1, E = 1;
    double transmitted = 0, reflected = 0;
    const int steps = 20000;
    for (int s = 0; s < steps; ++s) {
        double b = std::sqrt((s + 0.5) / steps) * r;  // equal-area rings
        double theta_i = std::asin(b / r), theta_t = std::asin(b / r / eta);
        double F = fresnel(std::cos(theta_i), eta);
        if (std::cos(M_PI - 2 * theta_i) > 0) reflected += F;
        double share = (1 - F) * (1 - F);
        for (int k = 0; k < 40; ++k, share *= F)
            if (std::cos(2 * (theta_i - theta_t) + k * (M_PI - 2 * theta_t)) > 0)
                transmitted += share;
    }
    transmitted *= E * M_PI * r * r / steps;
    reflected *= E * M_PI * r * r / steps;

    auto scene = build_scene(glass_sphere_scene(8, true), AccelKind::Bvh);
    const int photons = 400000;
    std::vector<RayStats> per_thread(2);
    double sum[2] = {0, 0};
    trace_photons(*scene, 0, photons, 2,
                  [&](const PhotonHit& hit, int thread) {
                      // The caustic: photons on the floor after the sphere, and only it.
                      if (hit.depth > 0 && hit.specular_only && hit.p.z < 1e-3f)
                          sum[thread] += hit.power.g;
                  },
                  per_thread);
    const double measured = (sum[0] + sum[1]) / photons;
    RecordProperty("transmitted_expected", std::to_string(transmitted));
    RecordProperty("reflected_expected", std::to_string(reflected));
    RecordProperty("measured", std::to_string(measured));
    std::printf("caustic power: measured %.5f, expected %.5f (transmitted %.5f + reflected "
                "%.5f; E pi r^2 = %.5f)\n",
                measured, transmitted + reflected, transmitted, reflected, E * M_PI * r * r);
    EXPECT_NEAR(measured, transmitted + reflected, 0.02 * (transmitted + reflected));
}

TEST(Sppm, SameImageForOneAndTwoThreads) {
    SceneDesc d = glass_sphere_scene(20, false);
    d.settings.spp = 3;
    d.settings.photons = 6000;
    auto scene = build_scene(d, AccelKind::Bvh);
    uint64_t hashes[2];
    for (int threads : {1, 2}) {
        RenderOptions options;
        options.threads = threads;
        hashes[threads - 1] = SppmIntegrator().render_image(*scene, options, nullptr).hash();
    }
    EXPECT_EQ(hashes[0], hashes[1]);
}

}  // namespace
}  // namespace lucent
