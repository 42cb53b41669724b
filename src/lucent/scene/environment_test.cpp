// SPDX-License-Identifier: MIT
// Environment maps: the documented orientation, rotation, bilinear lookups, and importance
// sampling checked by chi-square against the map's own distribution and by its integral.
#include "lucent/scene/environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lucent/core/math.h"
#include "lucent/io/image_io.h"
#include "statistics.h"

namespace lucent {
namespace {

void expect_direction(const Vector3f& d, float x, float y, float z) {
    EXPECT_NEAR(d.x, x, 1e-5f);
    EXPECT_NEAR(d.y, y, 1e-5f);
    EXPECT_NEAR(d.z, z, 1e-5f);
}

TEST(LatLong, TopRowIsUpAndTheCentreLooksDownMinusZ) {
    Point2f c = latlong_coordinates(Vector3f(0, 0, -1));
    EXPECT_NEAR(c.x, 0.5f, 1e-6f);
    EXPECT_NEAR(c.y, 0.5f, 1e-6f);
    EXPECT_NEAR(latlong_coordinates(Vector3f(0, 1, 0)).y, 0, 1e-6f);
    EXPECT_NEAR(latlong_coordinates(Vector3f(0, -1, 0)).y, 1, 1e-6f);
    EXPECT_NEAR(latlong_coordinates(Vector3f(1, 0, 0)).x, 0.75f, 1e-6f);  // right of centre
    EXPECT_NEAR(latlong_coordinates(Vector3f(-1, 0, 0)).x, 0.25f, 1e-6f);
    expect_direction(latlong_direction(Point2f(0.5f, 0.5f)), 0, 0, -1);
    expect_direction(latlong_direction(Point2f(0.75f, 0.25f)), std::sqrt(0.5f), std::sqrt(0.5f), 0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.01f, 0.99f);
    for (int i = 0; i < 100; ++i) {
        Point2f p(u(rng), u(rng));
        Point2f q = latlong_coordinates(latlong_direction(p));
        EXPECT_NEAR(q.x, p.x, 1e-5f);
        EXPECT_NEAR(q.y, p.y, 1e-5f);
    }
}

// A map that is black but for one texel.
Film one_bright_texel(int w, int h, int x, int y, const Color& c) {
    Film map(w, h);
    map.at(x, y) = c;
    return map;
}

TEST(Environment, RotationTurnsTheMapAboutUp) {
    // The texel at the map's centre (looking along -Z); 90 degrees brings it to -X.
    Film map = one_bright_texel(64, 32, 32, 16, Color(1));
    Environment still(map, 0, 1), turned(map, 90, 1);
    Vector3f centre = latlong_direction(Point2f(32.5f / 64, 16.5f / 32));
    EXPECT_NEAR(still.radiance(centre).r, 1, 1e-5f);
    Vector3f turned_centre(centre.z, centre.y, -centre.x);  // -Z -> -X about +Y
    EXPECT_NEAR(turned.radiance(turned_centre).r, 1, 1e-4f);
    EXPECT_NEAR(turned.radiance(centre).r, 0, 1e-6f);
}

TEST(Environment, LookupsAreBilinearBetweenTexelCentresAndScaledByIntensity) {
    Film map(4, 2);
    for (int x = 0; x < 4; ++x) map.at(x, 0) = map.at(x, 1) = Color(float(x));
    Environment env(map, 0, 2);
    // Halfway between the centres of columns 1 and 2, in the upper row's centre.
    Vector3f d = latlong_direction(Point2f(2.0f / 4, 0.25f));
    EXPECT_NEAR(env.radiance(d).r, 2 * 1.5f, 1e-5f);
    // Across the seam, between column 3 and column 0.
    EXPECT_NEAR(env.radiance(latlong_direction(Point2f(0.0f, 0.25f))).r, 2 * 1.5f, 1e-5f);
}

// The probability of each texel under sample(): its weight, the brightest luminance of its 3 x 3
// neighbourhood times the sin theta of its row, over the sum (environment.h's contract).
std::vector<double> texel_probabilities(const Film& map) {
    const int w = map.width(), h = map.height();
    std::vector<double> p(size_t(w) * h);
    double total = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double most = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int yy = std::clamp(y + dy, 0, h - 1), xx = (x + dx + w) % w;
                    most = std::max(most, double(luminance(map.at(xx, yy))));
                }
            p[size_t(y) * w + x] = most * std::sin(M_PI * (y + 0.5) / h);
            total += p[size_t(y) * w + x];
        }
    for (double& v : p) v /= total;
    return p;
}

void check_sampling(const Environment& env, const Film& map, int n) {
    const int w = map.width(), h = map.height();
    std::vector<double> expected = texel_probabilities(map), observed(expected.size(), 0.0);
    for (double& e : expected) e *= n;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0, 1);
    double estimate = 0;
    for (int i = 0; i < n; ++i) {
        Vector3f wi;
        Color L;
        float pdf = 0;
        ASSERT_TRUE(env.sample(Point2f(u(rng), u(rng)), &wi, &L, &pdf));
        ASSERT_NEAR(length(wi), 1, 1e-5f);
        Point2f c = latlong_coordinates(wi);
        // pdf() of the direction is the sample's density, but for directions so near a texel's
        // edge that rounding on the way to a direction and back puts them in the neighbour.
        float fx = c.x * w, fy = c.y * h;
        bool near_edge = std::fabs(fx - std::round(fx)) < 1e-3f || std::fabs(fy - std::round(fy)) < 1e-3f;
        if (!near_edge) {
            ASSERT_NEAR(env.pdf(wi), pdf, 2e-3f * pdf);
        }
        observed[size_t(std::min(int(c.y * h), h - 1)) * w + std::min(int(c.x * w), w - 1)] += 1;
        estimate += luminance(L) / pdf;
    }
    EXPECT_GT(testing::chi_square_p_value(observed, expected), 0.001);
    // The importance-sampled estimate of the integral of L over the sphere.
    EXPECT_NEAR(estimate / n, env.luminance_integral(), 0.01 * env.luminance_integral());
}

TEST(Environment, SamplingFollowsTheMapsOwnDistribution) {
    // A constructed map: a smooth gradient, a bright spot and a black band.
    Film map(32, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x)
            map.at(x, y) = y == 10 ? Color(0) : Color(0.1f + 0.05f * x, 0.2f, 0.02f * y);
    map.at(5, 3) = Color(40, 30, 20);
    check_sampling(Environment(map, 0, 1), map, 400000);
}

TEST(Environment, SamplingFollowsARealHdrMap) {
    // Poly Haven's studio (CC0, scenes/hdri): a few bright lamps over a dark room.
    Film map = read_image(std::string(LUCENT_SOURCE_DIR) + "/scenes/hdri/studio.exr");
    ASSERT_EQ(map.width(), 2 * map.height());
    for (int y = 0; y < map.height(); ++y)  // as the scene builder does: no negative light
        for (int x = 0; x < map.width(); ++x) {
            Color& c = map.at(x, y);
            c = Color(std::max(0.0f, c.r), std::max(0.0f, c.g), std::max(0.0f, c.b));
        }
    Environment env(map, 0, 1);
    check_sampling(env, map, 1000000);
}

TEST(Environment, ConstantIsUniformOverTheSphere) {
    Environment env(Color(0.5f));
    EXPECT_FALSE(env.has_map());
    EXPECT_NEAR(env.luminance_integral(), 4 * kPi * 0.5f, 1e-5f);
    EXPECT_NEAR(env.pdf(Vector3f(0, 0, 1)), 1 / (4 * kPi), 1e-7f);
    EXPECT_TRUE(Environment().is_black());
}

TEST(Environment, IntegralOfAConstantMapIsFourPi) {
    Film map(16, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) map.at(x, y) = Color(2);
    Environment env(map, 30, 1);
    EXPECT_NEAR(env.luminance_integral(), 8 * kPi, 1e-4f);
}

}  // namespace
}  // namespace lucent
