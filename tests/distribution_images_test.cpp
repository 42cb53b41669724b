// SPDX-License-Identifier: MIT
// Distribution ray tracing checked against closed forms: the irradiance under a rectangular
// light, a penumbra from similar triangles, the circle of confusion of a thin lens, the
// coverage of an anti-aliased edge, a moving sphere's share of the shutter and the part of a
// glossy lobe above its surface; and the same image for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "lucent/core/transform.h"
#include "lucent/render/distribution.h"
#include "lucent/scene/camera.h"
#include "test_scenes.h"

namespace lucent {
namespace {

using testing::camera_scene;
using testing::flat_material;
using testing::ground_plane;
using testing::ground_point;
using testing::pixel_mean;
using testing::polygon_shape;
using testing::rect_form_factor;
using testing::render;
using testing::sphere_shape;
using testing::white_diffuse;

// The fraction of a disk of unit radius on the side x < s of the line x = s (s in [-1, 1]):
// the profile of a penumbra and of a defocused edge.
double disk_fraction_below(double s) {
    if (s <= -1) return 0;
    if (s >= 1) return 1;
    return 1 - (std::acos(s) - s * std::sqrt(1 - s * s)) / M_PI;
}

TEST(DistributionImage, IrradianceUnderARectangleLightIsItsFormFactor) {
    // A white diffuse floor under a 1 x 2 panel of radiance 2 at height 1; seen from above
    // through the panel, which is left invisible.
    SceneDesc d = camera_scene(48, 48, 70, {0.3f, 0.2f, 4}, {0.3f, 0.2f, 0}, {0, 1, 0}, 64);
    d.materials.push_back(white_diffuse());
    d.shapes.push_back(ground_plane("white"));
    d.lights.push_back(testing::floor_panel(false));
    auto scene = build_scene(d);
    Film film = render(d);
    double worst = 0;
    std::string where;
    for (int y = 0; y < 48; y += 3)
        for (int x = 0; x < 48; x += 3) {
            double expected = pixel_mean(x, y, [&](float fx, float fy) {
                Point3f p = ground_point(*scene, fx, fy);
                return 2 * rect_form_factor(-0.5 - p.x, 0.5 - p.x, -1 - p.y, 1 - p.y, 1);
            });
            if (std::fabs(film.at(x, y).r - expected) > worst) {
                worst = std::fabs(film.at(x, y).r - expected);
                where = fmt::format("pixel ({}, {}): {} expected {}", x, y, film.at(x, y).r, expected);
            }
        }
    EXPECT_LT(worst, 0.004) << where;
}

TEST(DistributionImage, PenumbraFollowsSimilarTriangles) {
    // A spherical light of radius R at height H above the edge of a half-plane occluder at
    // height h (x < 0). From a ground point p the occluder's plane through p and the edge cuts
    // the light's disc at an angular distance delta from its centre; the lit share is the
    // disc's segment beyond that line: a penumbra 2 R h / (H - h) wide below the edge.
    const float R = 0.2f, H = 4, h = 1;
    SceneDesc d = camera_scene(96, 64, 22, {2.5f, 0, 0.9f}, {0, 0, 0}, {0, 0, 1}, 256);
    d.materials.push_back(white_diffuse());
    d.materials.push_back(flat_material("black", Color(0)));
    d.shapes.push_back(ground_plane("white"));
    d.shapes.push_back(polygon_shape({{-20, -20, h}, {0, -20, h}, {0, 20, h}, {-20, 20, h}},
                                     "black"));
    LightDesc light;
    light.position = Point3f(0, 0, H);
    light.radius = R;
    d.lights.push_back(light);
    auto scene = build_scene(d);
    Film film = render(d);
    double worst = 0;
    std::string where;
    int in_penumbra = 0;
    double penumbra_error = 0, penumbra_bias = 0;
    for (int y = 0; y < 64; y += 2)
        for (int x = 0; x < 96; x += 2) {
            Point3f centre = ground_point(*scene, x + 0.5f, y + 0.5f);
            if (std::fabs(centre.x) > 3 || std::fabs(centre.y) > 3) continue;  // finite occluder
            double lit_centre = 0;
            double expected = pixel_mean(x, y, [&](float fx, float fy) {
                Point3f p = ground_point(*scene, fx, fy);
                Vector3f to_light = Point3f(0, 0, H) - p;
                float dist = length(to_light);
                Vector3f axis = to_light / dist;
                Vector3f occluder_normal =
                    normalize(cross(Vector3f(0, 1, 0), Point3f(0, p.y, h) - p));
                double delta = std::asin(dot(occluder_normal, axis));
                double alpha = std::asin(R / dist);
                double lit = 1 - disk_fraction_below(-delta / alpha);
                lit_centre += lit / 64;
                return lit * axis.z;
            });
            if (lit_centre > 0.05 && lit_centre < 0.95) {
                ++in_penumbra;
                penumbra_error += std::fabs(film.at(x, y).r - expected);
                penumbra_bias += film.at(x, y).r - expected;
            }
            if (std::fabs(film.at(x, y).r - expected) > worst) {
                worst = std::fabs(film.at(x, y).r - expected);
                where = fmt::format("pixel ({}, {}): {} expected {}", x, y, film.at(x, y).r, expected);
            }
        }
    EXPECT_GT(in_penumbra, 40);
    // Sample noise bounds single pixels; a wrong penumbra would move the mean.
    EXPECT_LT(worst, 0.05) << where;
    EXPECT_LT(penumbra_error / in_penumbra, 0.02);
    EXPECT_LT(std::fabs(penumbra_bias / in_penumbra), 0.003);
}

TEST(DistributionImage, ThinLensKeepsTheFocusPlaneSharpAndBlursOthersByTheCircleOfConfusion) {
    // A white half-plane x > 0 at distance D on black. Through a lens of radius A focused at F,
    // a pixel at view-plane coordinate sx sees white from the lens points with
    // o.x < sx D F / (D - F): the disc's share below that line.
    const int w = 64;
    const float D = 10, A = 0.4f;
    auto scene_at = [&](float focus) {
        SceneDesc d = camera_scene(w, 8, 2.5f, {0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 256);
        d.camera.aperture = A;
        d.camera.focus_distance = focus;
        d.materials.push_back(flat_material("white", Color(1)));
        d.shapes.push_back(
            polygon_shape({{0, -50, -D}, {50, -50, -D}, {50, 50, -D}, {0, 50, -D}}, "white"));
        return d;
    };
    Film sharp = render(scene_at(D));
    for (int x = 0; x < w; ++x)
        EXPECT_NEAR(sharp.at(x, 4).r, x < w / 2 ? 0 : 1, 0.01) << x;

    const float F = 6;
    SceneDesc d = scene_at(F);
    auto scene = build_scene(d);
    Film blurred = render(d);
    double pixel = scene->camera.pixel_size();
    double coc_pixels = 2 * A * (D - F) / (D * F * pixel);  // its diameter, in pixels
    ASSERT_GT(coc_pixels, 8);
    double worst = 0;
    std::string where;
    for (int x = 0; x < w; ++x) {
        // The pixel's box filter averages the profile over its width.
        double expected = 0;
        for (int k = 0; k < 64; ++k) {
            double sx = ((x + (k + 0.5) / 64) * 2.0 / w - 1) * (w / 2 * pixel);
            expected += disk_fraction_below(sx * D * F / ((D - F) * A)) / 64;
        }
        worst = std::max(worst, std::fabs(blurred.at(x, 4).r - expected));
    }
    EXPECT_LT(worst, 0.02) << "circle of confusion " << coc_pixels << " pixels";
}

// The area of the unit pixel square [x, x+1] x [y, y+1] where a u + b v < c.
double covered_area(double x, double y, double a, double b, double c) {
    std::vector<std::pair<double, double>> poly = {{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}};
    std::vector<std::pair<double, double>> out;
    for (size_t i = 0; i < poly.size(); ++i) {
        auto p = poly[i], q = poly[(i + 1) % poly.size()];
        double fp = a * p.first + b * p.second - c, fq = a * q.first + b * q.second - c;
        if (fp < 0) out.push_back(p);
        if ((fp < 0) != (fq < 0)) {
            double t = fp / (fp - fq);
            out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
        }
    }
    double area = 0;
    for (size_t i = 0; i < out.size(); ++i) {
        auto p = out[i], q = out[(i + 1) % out.size()];
        area += p.first * q.second - q.first * p.second;
    }
    return std::fabs(area) / 2;
}

TEST(DistributionImage, AntiAliasedEdgeCoversEachPixelByItsExactArea) {
    // The view plane at distance 1 with a 90 degree view is [-1, 1]^2: a white polygon there
    // bounded by a slanted line is, in pixel units, the half-plane a u + b v < c.
    const int n = 24;
    SceneDesc d = camera_scene(n, n, 90, {0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 256);
    d.materials.push_back(flat_material("white", Color(1)));
    // World line 0.3 x + y = 0.1 on z = -1; white below it (0.3 x + y < 0.1).
    auto world = [&](float x) { return Point3f(x, 0.1f - 0.3f * x, -1); };
    d.shapes.push_back(polygon_shape({world(-3), {-3, -5, -1}, {3, -5, -1}, world(3)}, "white"));
    for (const char* sampler : {"sobol", "stratified"}) {
        d.settings.sampler = sampler;
        Film film = render(d);
        // Pixel u = (x + 1) n / 2, v = (1 - y) n / 2, so x = 2u/n - 1, y = 1 - 2v/n.
        double a = 0.3 * 2 / n, b = -2.0 / n, c = 0.1 + 0.3 - 1;
        double worst = 0;
    std::string where;
        int partial = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                double expected = covered_area(x, y, a, b, c);
                partial += expected > 0.01 && expected < 0.99;
                if (std::fabs(film.at(x, y).r - expected) > worst) {
                worst = std::fabs(film.at(x, y).r - expected);
                where = fmt::format("pixel ({}, {}): {} expected {}", x, y, film.at(x, y).r, expected);
            }
            }
        EXPECT_GT(partial, n);
        EXPECT_LT(worst, 0.02) << sampler;
    }
}

TEST(DistributionImage, MovingSphereShowsForItsShareOfTheShutter) {
    // A white sphere moving from x = -1 to x = 1 while the shutter is open: a pixel shows it
    // for the share of [0, 1] during which its ray passes within R of the moving centre.
    const int n = 48;
    const float R = 0.5f;
    SceneDesc d = camera_scene(n, n, 20, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 512);
    d.camera.shutter_open = 0;
    d.camera.shutter_close = 1;
    d.materials.push_back(flat_material("white", Color(1)));
    ShapeDesc ball = sphere_shape({-1, 0, 0}, R, "white");
    ball.moving = true;
    ball.world_from_object_end = Transform::translate(Vector3f(2, 0, 0));
    d.shapes.push_back(ball);
    auto scene = build_scene(d);
    Film film = render(d);
    auto share = [&](float fx, float fy) {
        Ray r = scene->camera.generate_ray(fx, fy);
        // |w_perp + t v_perp|^2 = R^2 with w = c0 - o, v = (2, 0, 0).
        Vector3f w = Point3f(-1, 0, 0) - r.o, v(2, 0, 0);
        Vector3f wp = w - r.d * dot(w, r.d), vp = v - r.d * dot(v, r.d);
        double qa = dot(vp, vp), qb = 2 * dot(wp, vp), qc = dot(wp, wp) - R * R;
        double disc = qb * qb - 4 * qa * qc;
        if (disc <= 0) return 0.0;
        double t0 = (-qb - std::sqrt(disc)) / (2 * qa), t1 = (-qb + std::sqrt(disc)) / (2 * qa);
        return std::max(0.0, std::min(1.0, t1) - std::max(0.0, t0));
    };
    double worst = 0;
    std::string where;
    for (int y = 0; y < n; y += 2)
        for (int x = 0; x < n; x += 2) {
            double expected = pixel_mean(x, y, share);
            if (std::fabs(film.at(x, y).r - expected) > worst) {
                worst = std::fabs(film.at(x, y).r - expected);
                where = fmt::format("pixel ({}, {}): {} expected {}", x, y, film.at(x, y).r, expected);
            }
        }
    EXPECT_LT(worst, 0.03) << where;
}

// The probability that a direction from the Phong lobe cos^n about a direction at angle theta
// from the normal stays above the surface, by quadrature over the lobe.
double lobe_share_above(double n, double theta) {
    const int steps = 800;
    double above = 0, total = 0;
    for (int i = 0; i < steps; ++i) {
        double a = (i + 0.5) / steps * M_PI / 2;  // angle from the lobe axis
        double weight = std::pow(std::cos(a), n) * std::sin(a);
        for (int j = 0; j < steps; ++j) {
            double phi = (j + 0.5) / steps * 2 * M_PI;
            // Lobe axis in the x-z plane at theta from z; the direction's z component:
            double z = std::cos(a) * std::cos(theta) + std::sin(a) * std::cos(phi) * std::sin(theta);
            total += weight;
            if (z > 0) above += weight;
        }
    }
    return above / total;
}

TEST(DistributionImage, GlossyMirrorReflectsTheShareOfItsLobeAboveTheSurface) {
    // A rough mirror floor (kr = 1, nothing else) under a uniform white sky: each pixel shows
    // the share of its lobe that leaves the floor, which falls off towards grazing views.
    const float roughness = 0.5f;
    const double exponent = 2 / (roughness * roughness) - 2;
    SceneDesc d = camera_scene(32, 32, 60, {0, 0, 1}, {0, 3, 0}, {0, 0, 1}, 256);
    d.background = Color(1);
    MaterialDesc m;
    m.name = "glossy";
    m.ambient = 0;
    m.diffuse = 0;
    m.reflection = Color(1);
    m.roughness = roughness;
    d.materials.push_back(m);
    d.shapes.push_back(ground_plane("glossy"));
    auto scene = build_scene(d);
    Film film = render(d);
    double worst = 0;
    std::string where;
    int grazing = 0;
    for (int y = 16; y < 32; y += 2) {
        Ray r = scene->camera.generate_ray(16.5f, y + 0.5f);
        double theta = std::acos(std::fabs(r.d.z));  // the mirror direction's angle to the normal
        double expected = lobe_share_above(exponent, theta);
        grazing += expected < 0.9;
        worst = std::max(worst, std::fabs(film.at(16, y).r - expected));
    }
    EXPECT_GT(grazing, 2);
    EXPECT_LT(worst, 0.02);
}

TEST(DistributionImage, SameImageForAnyThreadCount) {
    // Every sampled feature at once: area lights, soft point light, glossy and rough glass,
    // depth of field, motion, a wide filter and adaptive refinement.
    SceneDesc d = camera_scene(40, 30, 50, {0, -4, 1.5f}, {0, 0, 0.5f}, {0, 0, 1}, 4);
    d.camera.aperture = 0.05f;
    d.camera.shutter_close = 1;
    d.settings.filter = "mitchell";
    d.settings.adaptive_threshold = 0.05f;
    d.settings.max_spp = 16;
    d.settings.seed = 7;
    d.materials.push_back(white_diffuse());
    MaterialDesc glossy = white_diffuse();
    glossy.name = "glossy";
    glossy.reflection = Color(0.5f);
    glossy.roughness = 0.3f;
    d.materials.push_back(glossy);
    MaterialDesc glass = white_diffuse();
    glass.name = "glass";
    glass.diffuse = 0.1f;
    glass.transmission = Color(0.9f);
    glass.ior = 1.5f;
    glass.transmission_roughness = 0.2f;
    d.materials.push_back(glass);
    d.shapes.push_back(ground_plane("glossy"));
    d.shapes.push_back(sphere_shape({-0.8f, 0, 0.5f}, 0.5f, "glass"));
    ShapeDesc moving = sphere_shape({0.8f, 0, 0.5f}, 0.4f, "white");
    moving.moving = true;
    moving.world_from_object_end = Transform::translate(Vector3f(0, 0, 0.3f));
    d.shapes.push_back(moving);
    LightDesc soft;
    soft.position = Point3f(2, -2, 4);
    soft.radius = 0.3f;
    d.lights.push_back(soft);
    LightDesc panel;
    panel.kind = LightDesc::Kind::Rect;
    panel.corner = Point3f(-1, -1, 3);
    panel.edge_u = Vector3f(0, 1, 0);
    panel.edge_v = Vector3f(1, 0, 0);
    panel.color = Color(3);
    d.lights.push_back(panel);
    for (const char* sampler : {"sobol", "stratified", "independent"}) {
        d.settings.sampler = sampler;
        RayStats one, two;
        Film a = render(d, 1, &one), b = render(d, 2, &two);
        EXPECT_EQ(a.hash(), b.hash()) << sampler;
        EXPECT_EQ(one.total(), two.total()) << sampler;
        EXPECT_GT(one.camera, uint64_t(40 * 30 * 4)) << "adaptive refinement added samples";
    }
}

TEST(DistributionImage, PixelsFinishedAtOnceGiveThePassesImageBitForBit) {
    // One sample per pixel through the box filter: the render that develops each pixel as soon
    // as it is sampled (no film of sums) must give render_passes' developed image exactly, on
    // a scene with reflection, refraction, shadows and an off-centre sample position (sobol).
    SceneDesc d = camera_scene(48, 32, 50, {0, -4, 1.5f}, {0, 0, 0.5f}, {0, 0, 1}, 1);
    d.materials.push_back(white_diffuse());
    MaterialDesc mirror = white_diffuse();
    mirror.name = "mirror";
    mirror.reflection = Color(0.6f);
    d.materials.push_back(mirror);
    MaterialDesc glass = white_diffuse();
    glass.name = "glass";
    glass.diffuse = 0.1f;
    glass.transmission = Color(0.9f);
    glass.ior = 1.5f;
    d.materials.push_back(glass);
    d.shapes.push_back(ground_plane("mirror"));
    d.shapes.push_back(sphere_shape({-0.8f, 0, 0.5f}, 0.5f, "glass"));
    d.shapes.push_back(sphere_shape({0.8f, 0, 0.5f}, 0.4f, "white"));
    LightDesc light;
    light.position = Point3f(2, -2, 4);
    d.lights.push_back(light);
    for (const char* sampler : {"sobol", "independent"}) {
        d.settings.sampler = sampler;
        auto scene = build_scene(d, AccelKind::Bvh);
        ASSERT_TRUE(DistributionIntegrator::finishes_pixels_at_once(*scene));
        RenderOptions options;
        options.threads = 2;
        RenderState state(scene->camera.width(), scene->camera.height());
        RayStats passes_rays, direct_rays;
        ASSERT_TRUE(DistributionIntegrator().render_passes(*scene, state, options, &passes_rays));
        Film passes = state.film.develop();
        Film direct =
            DistributionIntegrator().render_finished_pixels(*scene, options, &direct_rays);
        EXPECT_EQ(passes.hash(), direct.hash()) << sampler;
        EXPECT_EQ(passes_rays.total(), direct_rays.total()) << sampler;
        EXPECT_GT(passes_rays.shadow, 0u);
        // And the hashes see the pixels: moving the light changes the image.
        d.lights[0].position = Point3f(-2, -2, 4);
        auto other = build_scene(d, AccelKind::Bvh);
        EXPECT_NE(DistributionIntegrator().render_finished_pixels(*other, options, nullptr).hash(),
                  direct.hash())
            << sampler;
        d.lights[0].position = Point3f(2, -2, 4);
    }
    // Renders that revisit their pixels, or spread samples over several, keep their sums.
    auto finishes = [&](auto change) {
        SceneDesc e = d;
        change(e);
        return DistributionIntegrator::finishes_pixels_at_once(*build_scene(e, AccelKind::Bvh));
    };
    EXPECT_FALSE(finishes([](SceneDesc& e) { e.settings.spp = 4; }));
    EXPECT_FALSE(finishes([](SceneDesc& e) { e.settings.filter = "tent"; }));
    EXPECT_FALSE(finishes([](SceneDesc& e) {
        e.settings.adaptive_threshold = 0.05f;
        e.settings.max_spp = 4;
    }));
}

}  // namespace
}  // namespace lucent
