// SPDX-License-Identifier: MIT
// The path tracer checked against closed forms: the inside of an emitting sphere term by term
// of the lecture's series, the white furnace, the irradiance under a rectangular light, the
// three light-finding strategies against each other, and the 1/sqrt(spp) convergence of error.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "test_scenes.h"

namespace lucent {
namespace {

using testing::camera_scene;
using testing::ground_plane;
using testing::ground_point;
using testing::pixel_mean;
using testing::rect_form_factor;
using testing::render;
using testing::sphere_shape;
using testing::typed;


// Mean and standard error of the mean of the image's red channel.
struct MeanError {
    double mean = 0, error = 0;
};
MeanError mean_and_error(const Film& film) {
    double sum = 0, sum2 = 0;
    size_t n = film.pixels().size();
    for (const Color& c : film.pixels()) {
        sum += c.r;
        sum2 += double(c.r) * c.r;
    }
    double mean = sum / n, variance = std::max(0.0, sum2 / n - mean * mean);
    return {mean, std::sqrt(variance / (n - 1))};
}

// Inside a closed sphere of albedo rho emitting Le from its inner face: the camera at the centre.
SceneDesc inside_sphere(float rho, int max_depth, int rr_depth, int size, int spp,
                        PathSampling strategy = PathSampling::Mis) {
    SceneDesc d = camera_scene(size, size, 90, {0, 0, 0}, {0, 0, -1}, {0, 1, 0}, spp);
    d.settings.integrator = "path";
    d.settings.path_sampling = strategy;
    d.settings.max_depth = max_depth;
    d.settings.rr_depth = rr_depth;
    MaterialDesc wall = typed("wall", "diffuse", Color(rho));
    wall.emission = Color(1);
    wall.two_sided = true;
    wall.two_sided_set = true;
    d.materials.push_back(wall);
    d.shapes.push_back(sphere_shape({0, 0, 0}, 1, "wall"));
    return d;
}

TEST(PathImage, InsideAnEmittingSphereEachSegmentAddsOneTermOfTheSeries) {
    // Each segment ends on the wall, which emits Le; the cosine-sampled Lambert weight is
    // exactly rho, so with BSDF sampling alone and no roulette every path of n segments carries
    // Le (1 - rho^n) / (1 - rho), to rounding.
    for (float rho : {0.5f, 0.8f, 0.95f})
        for (int n : {1, 2, 3, 5, 10}) {
            Film film = render(inside_sphere(rho, n, 10000, 6, 4, PathSampling::Bsdf));
            double expected = (1 - std::pow(double(rho), n)) / (1 - rho);
            for (const Color& c : film.pixels())
                ASSERT_NEAR(c.r, expected, 2e-5 * expected * n) << "rho " << rho << ", depth " << n;
        }
}

TEST(PathImage, InsideAnEmittingSphereLightSamplingAndMisSumTheSameSeries) {
    // With light sampling (the wall's own points, by area) the paths are random, but the mean
    // of each truncated series is the same.
    for (PathSampling strategy : {PathSampling::Mis, PathSampling::Light})
        for (float rho : {0.5f, 0.8f, 0.95f})
            for (int n : {2, 3, 5}) {
                Film film = render(inside_sphere(rho, n, 10000, 16, 4, strategy), 2);
                MeanError m = mean_and_error(film);
                double expected = (1 - std::pow(double(rho), n)) / (1 - rho);
                EXPECT_LT(std::fabs(m.mean - expected), 3 * m.error + 1e-5 * expected)
                    << "strategy " << int(strategy) << ", rho " << rho << ", depth " << n
                    << ": mean " << m.mean << " +- " << m.error;
                EXPECT_LT(std::fabs(m.mean - expected), 0.01 * expected);
            }
}

TEST(PathImage, InsideAnEmittingSphereTheWholeSeriesIsLeOverOneMinusRho) {
    // With Russian roulette and no depth limit the paths have random length; the image's mean
    // must be Le / (1 - rho) within three standard errors (and within 2%).
    for (float rho : {0.5f, 0.8f, 0.95f}) {
        Film film = render(inside_sphere(rho, 100000, 3, 32, 4), 2);
        MeanError m = mean_and_error(film);
        double expected = 1 / (1 - rho);
        EXPECT_LT(std::fabs(m.mean - expected), 3 * m.error + 1e-6 * expected)
            << "rho " << rho << ": mean " << m.mean << " +- " << m.error;
        EXPECT_LT(std::fabs(m.mean - expected), 0.02 * expected);
        RecordProperty(fmt::format("rho_{}", rho),
                       fmt::format("{} +- {} (expected {})", m.mean, m.error, expected));
    }
}

// A sphere of the given material under a uniform environment of radiance 1, filling part of
// the view: a furnace in which nothing that conserves energy can be seen.
SceneDesc furnace(const MaterialDesc& material, int spp) {
    SceneDesc d = camera_scene(24, 24, 40, {0, 0, 4}, {0, 0, 0}, {0, 1, 0}, spp);
    d.background = Color(1);
    d.settings.integrator = "path";
    d.settings.max_depth = 10000;
    d.materials.push_back(material);
    d.shapes.push_back(sphere_shape({0, 0, 0}, 1, material.name));
    return d;
}

TEST(PathImage, WhiteFurnaceHidesALambertianSphereOfAlbedoOne) {
    Film film = render(furnace(typed("white", "diffuse", Color(1)), 16), 2);
    MeanError m = mean_and_error(film);
    EXPECT_NEAR(m.mean, 1.0, 3 * m.error + 1e-4) << m.mean << " +- " << m.error;
    for (const Color& c : film.pixels()) EXPECT_NEAR(c.r, 1.0, 0.15);
}

TEST(PathImage, WhiteFurnaceHidesASmoothGlassSphere) {
    // Every path that leaves the glass carries 1 exactly: the 1/eta^2 of entering and eta^2 of
    // leaving cancel; only paths caught by total internal reflection past the depth are lost.
    Film film = render(furnace(typed("glass", "dielectric", Color(1)), 16), 2);
    MeanError m = mean_and_error(film);
    EXPECT_NEAR(m.mean, 1.0, 3 * m.error + 1e-3) << m.mean << " +- " << m.error;
    for (const Color& c : film.pixels()) EXPECT_NEAR(c.r, 1.0, 0.05);
}

// A floor of albedo 0.5 under a one-sided 1 x 2 panel of radiance 2 at height 1, a visible
// emitter that rays can hit, seen from just below it: radiance 0.5 / pi times the irradiance
// 2 pi F of the panel's form factor F.
SceneDesc floor_under_panel(int spp, uint32_t seed, PathSampling strategy) {
    SceneDesc d = camera_scene(24, 24, 70, {0.3f, 0.2f, 0.9f}, {0.3f, 0.2f, 0}, {0, 1, 0}, spp);
    d.settings.integrator = "path";
    d.settings.seed = seed;
    d.settings.path_sampling = strategy;
    d.materials.push_back(typed("floor", "diffuse", Color(0.5f)));
    d.shapes.push_back(ground_plane("floor"));
    d.lights.push_back(testing::floor_panel(true));
    return d;
}

// The exact image of floor_under_panel.
Film panel_reference(const SceneDesc& d) {
    auto scene = build_scene(d);
    Film film(d.camera.width, d.camera.height);
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            double v = pixel_mean(x, y, [&](float fx, float fy) {
                Point3f p = ground_point(*scene, fx, fy);
                return 0.5 * 2 * rect_form_factor(-0.5 - p.x, 0.5 - p.x, -1 - p.y, 1 - p.y, 1);
            });
            film.at(x, y) = Color(float(v));
        }
    return film;
}

double rmse(const Film& a, const Film& b) {
    double sum = 0;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        double d = a.pixels()[i].r - b.pixels()[i].r;
        sum += d * d;
    }
    return std::sqrt(sum / a.pixels().size());
}

TEST(PathImage, FloorUnderAPanelShowsTheFormFactorByEveryStrategy) {
    const Film reference = panel_reference(floor_under_panel(1, 0, PathSampling::Mis));
    for (PathSampling strategy : {PathSampling::Mis, PathSampling::Light, PathSampling::Bsdf}) {
        Film film = render(floor_under_panel(256, 7, strategy), 2);
        // The difference from the exact image: its mean is zero within three standard errors.
        Film diff(film.width(), film.height());
        for (size_t i = 0; i < film.pixels().size(); ++i)
            diff.at(int(i % film.width()), int(i / film.width())) =
                Color(film.pixels()[i].r - reference.pixels()[i].r);
        MeanError m = mean_and_error(diff);
        EXPECT_LT(std::fabs(m.mean), 3 * m.error + 1e-4)
            << "strategy " << int(strategy) << ": mean difference " << m.mean << " +- " << m.error;
        EXPECT_LT(rmse(film, reference), strategy == PathSampling::Bsdf ? 0.05 : 0.01);
    }
}

TEST(PathImage, StrategiesAgreeOnAGlossyScene) {
    // A rough gold sphere and a plastic floor under the panel: light sampling alone, BSDF
    // sampling alone and their MIS combination estimate the same image.
    auto scene_for = [](PathSampling strategy, uint32_t seed) {
        SceneDesc d = floor_under_panel(64, seed, strategy);
        d.camera.from = Point3f(0, -3, 2);
        d.camera.at = Point3f(0, 0, 0.4f);
        d.camera.up = Vector3f(0, 0, 1);
        MaterialDesc gold = typed("gold", "conductor", Color(1));
        gold.metal = "gold";
        gold.roughness = 0.4f;
        d.materials.push_back(gold);
        MaterialDesc plastic = typed("plastic", "plastic", Color(0.3f, 0.5f, 0.7f));
        plastic.roughness = 0.2f;
        d.materials.push_back(plastic);
        d.materials[0] = plastic;
        d.materials[0].name = "floor";
        d.shapes.push_back(sphere_shape({0, 0, 0.3f}, 0.3f, "gold"));
        return d;
    };
    Film mis = render(scene_for(PathSampling::Mis, 1), 2);
    for (PathSampling strategy : {PathSampling::Light, PathSampling::Bsdf}) {
        Film other = render(scene_for(strategy, 2), 2);
        Film diff(mis.width(), mis.height());
        for (size_t i = 0; i < mis.pixels().size(); ++i)
            diff.at(int(i % mis.width()), int(i / mis.width())) =
                Color(other.pixels()[i].r - mis.pixels()[i].r);
        MeanError m = mean_and_error(diff);
        EXPECT_LT(std::fabs(m.mean), 3 * m.error + 1e-4)
            << "strategy " << int(strategy) << ": mean difference " << m.mean << " +- " << m.error;
    }
}

TEST(PathImage, ErrorHalvesWhenSamplesQuadruple) {
    // Monte Carlo error falls as 1/sqrt(spp): 4x the samples, half the RMSE (the independent
    // sampler, whose error follows that law exactly; Sobol does better).
    const Film reference = panel_reference(floor_under_panel(1, 0, PathSampling::Mis));
    double previous = 0;
    for (int spp : {4, 16, 64}) {
        SceneDesc d = floor_under_panel(spp, 3, PathSampling::Bsdf);
        d.settings.sampler = "independent";
        double e = rmse(render(d, 2), reference);
        if (previous > 0) {
            EXPECT_GT(previous / e, 1.6) << spp << " spp";
            EXPECT_LT(previous / e, 2.5) << spp << " spp";
        }
        previous = e;
    }
}

TEST(PathImage, WhittedWeightTexturesReachThePathTracer) {
    // A Whitted floor of colour 0.8 whose diffuse weight is a 1/0 checker, under a uniform
    // environment of radiance 1: an infinite Lambertian plane of albedo a shows a, so the cells
    // are 0.8 and 0 (MTL's map_Kd, map_Ks and map_Ns travel the same way).
    SceneDesc d = camera_scene(32, 32, 30, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 16);
    d.settings.integrator = "path";
    d.background = Color(1);
    TextureDesc checker;
    checker.name = "cells";
    checker.even = Color(1);
    checker.odd = Color(0);
    checker.size = 1;
    d.textures.push_back(checker);
    MaterialDesc floor = testing::white_diffuse();
    floor.name = "floor";
    floor.color = Color(0.8f);
    floor.diffuse_texture = "cells";
    d.materials.push_back(floor);
    d.shapes.push_back(ground_plane("floor"));
    Film film = render(d, 2);
    int dark = 0, lit = 0;
    for (const Color& c : film.pixels()) {
        if (c.r < 0.02f) ++dark;
        if (std::fabs(c.r - 0.8f) < 0.08f) ++lit;
    }
    int n = int(film.pixels().size());
    EXPECT_GT(dark, n / 3) << dark << " dark of " << n;
    EXPECT_GT(lit, n / 3) << lit << " lit of " << n;
}

TEST(PathImage, SameImageForAnyThreadCount) {
    SceneDesc d = floor_under_panel(8, 0, PathSampling::Mis);
    d.shapes.push_back(sphere_shape({0, 0, 0.3f}, 0.3f, "floor"));
    EXPECT_EQ(render(d, 1).hash(), render(d, 2).hash());
}

}  // namespace
}  // namespace lucent
