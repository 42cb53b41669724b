// SPDX-License-Identifier: MIT
// Framing a bare mesh: projected through the pinhole camera it places, the points' silhouette is
// centred and fills the asked share of the limiting image side, for a few points or for many
// (framed on all cores, which must not change the camera).
#include "lucent/app/commands.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace lucent {
namespace {

// The points' extent on the image plane, in [-1, 1] units of each side, from the camera alone.
struct Silhouette {
    float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f;
};

Silhouette project(const std::vector<Point3f>& points, const CameraDesc& c) {
    Vector3f w = normalize(c.from - c.at), right = normalize(cross(c.up, w)), up = cross(w, right);
    float aspect = float(c.width) / float(c.height);
    float t = std::tan(radians(c.fov) / 2);
    float tan_x = aspect >= 1 ? t * aspect : t, tan_y = aspect >= 1 ? t : t / aspect;
    Silhouette s;
    for (const Point3f& p : points) {
        Vector3f q = p - c.from;
        float depth = -dot(q, w);
        EXPECT_GT(depth, 0);
        float x = dot(q, right) / (depth * tan_x), y = dot(q, up) / (depth * tan_y);
        s.lo_x = std::min(s.lo_x, x), s.hi_x = std::max(s.hi_x, x);
        s.lo_y = std::min(s.lo_y, y), s.hi_y = std::max(s.hi_y, y);
    }
    return s;
}

CameraDesc framed(const std::vector<Point3f>& points, int width, int height) {
    CameraDesc c;
    c.fov = 40;
    c.width = width;
    c.height = height;
    c.up = Vector3f(0, 1, 0);
    frame_all(points, normalize(Vector3f(0.4f, 0.35f, 1.0f)), c, kQuickLookFill);
    return c;
}

TEST(FrameAll, CentresTheSilhouetteAndFillsTheLimitingSide) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1, 1);
    // An elongated cloud: few points, and more than one block of points (65,536).
    for (size_t n : {size_t(50), size_t(200000)}) {
        std::vector<Point3f> points;
        for (size_t i = 0; i < n; ++i) points.emplace_back(3 * u(rng) + 5, u(rng), 0.5f * u(rng));
        for (auto [width, height] : {std::pair{800, 600}, std::pair{400, 900}}) {
            Silhouette s = project(points, framed(points, width, height));
            float half = std::max(s.hi_x - s.lo_x, s.hi_y - s.lo_y) / 2;
            EXPECT_NEAR(half, kQuickLookFill, 2e-3f) << n << " " << width;
            EXPECT_NEAR(s.lo_x + s.hi_x, 0, 4e-3f) << n << " " << width;
            EXPECT_NEAR(s.lo_y + s.hi_y, 0, 4e-3f) << n << " " << width;
        }
    }
}

TEST(FrameAll, GivesOneCameraWhateverTheOrderOfThePoints) {
    // The extent is a minimum and a maximum over blocks: reversing the points, which changes
    // every block, must give the very same camera.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1, 1);
    std::vector<Point3f> points;
    for (int i = 0; i < 150000; ++i) points.emplace_back(u(rng), 2 * u(rng), u(rng));
    CameraDesc a = framed(points, 800, 600);
    std::reverse(points.begin(), points.end());
    CameraDesc b = framed(points, 800, 600);
    EXPECT_EQ(a.from.x, b.from.x);
    EXPECT_EQ(a.from.y, b.from.y);
    EXPECT_EQ(a.from.z, b.from.z);
    EXPECT_EQ(a.at.x, b.at.x);
    EXPECT_EQ(a.at.z, b.at.z);
}

}  // namespace
}  // namespace lucent
