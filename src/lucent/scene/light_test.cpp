// SPDX-License-Identifier: MIT
// Light sampling against closed forms: the form factors of a rectangle, a disk and a sphere seen
// from a point, estimated from the sampled intensities.
#include "lucent/scene/light.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace lucent {
namespace {

// The Monte Carlo estimate of what a white diffuse surface at p with normal n shows under the
// light, sum_i I_i max(0, n.wi) / N: by the light's definition it is L times the form factor.
double estimate(const Light& light, const Point3f& p, const Vector3f& n, int count = 200000) {
    std::mt19937 rng(12111);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    double sum = 0;
    for (int i = 0; i < count; ++i) {
        LightSample s;
        Point2f u(u01(rng), u01(rng));
        if (!sample_light(light, p, u, u01(rng), &s)) continue;
        sum += s.intensity.r * std::max(0.0f, dot(n, s.wi));
    }
    return sum / count;
}

// Point-to-rectangle form factor for a rectangle parallel to the surface, with one corner
// straight above the point at height 1 and sides a and b (Howell's catalogue, C-11).
double corner_form_factor(double a, double b) {
    double A = a / std::sqrt(1 + a * a), B = b / std::sqrt(1 + b * b);
    return (A * std::atan(b / std::sqrt(1 + a * a)) + B * std::atan(a / std::sqrt(1 + b * b))) /
           (2 * M_PI);
}

TEST(Light, RectangleGivesItsFormFactorBySolidAngleSampling) {
    // Light facing down at height 1, corner above the origin, sides 2 and 0.5.
    RectLight rect = make_rect_light(Point3f(0, 0, 1), Vector3f(0, 0.5f, 0), Vector3f(2, 0, 0),
                                     Color(3), false);
    ASSERT_LT(rect.normal.z, 0);
    double expected = 3 * corner_form_factor(2, 0.5);
    EXPECT_NEAR(estimate(rect, Point3f(0, 0, 0), Vector3f(0, 0, 1)), expected, 0.002 * expected);
}

TEST(Light, RectangleSeenFromTheSideAndFromBehind) {
    RectLight rect = make_rect_light(Point3f(-1, -1, 2), Vector3f(0, 2, 0), Vector3f(2, 0, 0),
                                     Color(1), false);
    // Four corner rectangles of sides 1 x 1 at height 2 (sides 0.5 x 0.5 at height 1).
    double expected = 4 * corner_form_factor(0.5, 0.5);
    EXPECT_NEAR(estimate(rect, Point3f(0, 0, 0), Vector3f(0, 0, 1)), expected, 0.002 * expected);
    // From above, a one-sided light sends nothing; a two-sided one the same as below.
    EXPECT_EQ(estimate(rect, Point3f(0, 0, 4), Vector3f(0, 0, -1), 1000), 0);
    rect.two_sided = true;
    EXPECT_NEAR(estimate(rect, Point3f(0, 0, 4), Vector3f(0, 0, -1)), expected, 0.002 * expected);
}

TEST(Light, TrianglesOfARectangleGiveItsFormFactorByAreaSampling) {
    TriangleLight tris;
    tris.radiance = Color(2);
    tris.two_sided = false;
    Point3f a(0, 0, 1), b(0, 1, 1), c(1.5f, 1, 1), d(1.5f, 0, 1);  // winding faces down
    add_light_triangle(tris, a, b, c);
    add_light_triangle(tris, a, c, d);
    ASSERT_TRUE(finish_triangle_light(tris));
    EXPECT_NEAR(tris.area, 1.5f, 1e-6f);
    double expected = 2 * corner_form_factor(1.5, 1);
    EXPECT_NEAR(estimate(tris, Point3f(0, 0, 0), Vector3f(0, 0, 1)), expected, 0.01 * expected);
}

TEST(Light, DiskGivesItsFormFactorOnItsAxis) {
    // Coaxial disk of radius R at height h: F = R^2 / (h^2 + R^2).
    for (float inner : {0.0f, 0.4f}) {
        DiskLight disk = make_disk_light(Point3f(0, 0, 1.5f), Vector3f(0, 0, -1), 1, Color(1),
                                         false);
        disk.inner_radius = inner;
        double outer = 1 / (1.5 * 1.5 + 1);
        double hole = inner * inner / (1.5 * 1.5 + inner * inner);
        double expected = outer - hole;
        EXPECT_NEAR(estimate(disk, Point3f(0, 0, 0), Vector3f(0, 0, 1)), expected,
                    0.01 * expected)
            << inner;
    }
}

TEST(Light, SphereGivesItsFormFactorBySolidAngleSampling) {
    // A sphere of radius R at distance d straight above a surface: F = (R / d)^2.
    SphereLight sphere{Point3f(0, 0, 3), 1, Color(1)};
    double expected = 1.0 / 9;
    EXPECT_NEAR(estimate(sphere, Point3f(0, 0, 0), Vector3f(0, 0, 1)), expected, 0.002 * expected);
    // Samples land on the sphere's near side.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        LightSample s;
        ASSERT_TRUE(sample_light(sphere, Point3f(0, 0, 0), Point2f(u01(rng), u01(rng)), 0, &s));
        EXPECT_NEAR(length(s.target - sphere.center), 1, 1e-4f);
        EXPECT_LT(s.target.z, 3);
    }
}

TEST(Light, BlurredPointLightKeepsItsIntensityAndSpreadsItsDirections) {
    SphericalPointLight light{Point3f(0, 0, 10), 1, Color(0.5f)};
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    float cos_max = std::sqrt(1 - 0.01f);
    float widest = 1;
    for (int i = 0; i < 2000; ++i) {
        LightSample s;
        ASSERT_TRUE(sample_light(light, Point3f(0, 0, 0), Point2f(u01(rng), u01(rng)), 0, &s));
        EXPECT_EQ(s.intensity, Color(0.5f));
        EXPECT_GE(s.wi.z, cos_max - 1e-5f);
        widest = std::min(widest, s.wi.z);
    }
    EXPECT_LT(widest, cos_max + 1e-3f);  // the samples reach the rim of the cone
}

}  // namespace
}  // namespace lucent
