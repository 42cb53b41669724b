// SPDX-License-Identifier: MIT
// Splitting a triangle's reference at a plane: a hand-worked case, the clip to the reference's
// box, and on random triangles that every point of the triangle lies in the box of its side.
#include "lucent/accel/bvh_spatial.h"

#include <gtest/gtest.h>

#include <random>

namespace lucent {
namespace {

Bounds3f box_of(std::initializer_list<Point3f> points) {
    Bounds3f b;
    for (const Point3f& p : points) b.extend(p);
    return b;
}

TEST(SplitTriangleBounds, HandWorkedRightTriangle) {
    // (0,0,0), (4,0,0), (0,4,0) cut at x = 1: the plane meets the edges at (1,0,0) and (1,3,0).
    Point3f a(0, 0, 0), b(4, 0, 0), c(0, 4, 0);
    Bounds3f left, right;
    split_triangle_bounds(a, b, c, box_of({a, b, c}), 0, 1.0f, &left, &right);
    EXPECT_EQ(left.min, Point3f(0, 0, 0));
    EXPECT_EQ(left.max.x, 1.0f);
    EXPECT_EQ(left.max.y, 4.0f);
    EXPECT_EQ(right.min.x, 1.0f);
    EXPECT_EQ(right.max.x, 4.0f);
    EXPECT_EQ(right.min.y, 0.0f);
    // The crossing at y = 3 is widened by a few ulps, never narrowed.
    EXPECT_GE(right.max.y, 3.0f);
    EXPECT_NEAR(right.max.y, 3.0f, 1e-5f);
    EXPECT_EQ(left.min.z, 0.0f);
    EXPECT_EQ(right.max.z, 0.0f);
}

TEST(SplitTriangleBounds, ClippedToTheReferenceBoxAndEmptyOnAnUntouchedSide) {
    Point3f a(0, 0, 0), b(4, 0, 0), c(0, 4, 0);
    // A reference already cut to y <= 2 (an earlier split): its parts stay below y = 2.
    Bounds3f box = box_of({a, b, c});
    box.max.y = 2;
    Bounds3f left, right;
    split_triangle_bounds(a, b, c, box, 0, 1.0f, &left, &right);
    EXPECT_EQ(left.max.y, 2.0f);
    EXPECT_EQ(right.max.y, 2.0f);
    // A plane beyond the triangle: everything on one side, nothing on the other.
    split_triangle_bounds(a, b, c, box_of({a, b, c}), 0, 5.0f, &left, &right);
    EXPECT_FALSE(left.empty());
    EXPECT_TRUE(right.empty());
}

TEST(SplitTriangleBounds, EveryPointLiesInTheBoxOfItsSide) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> pos(-50, 50), u(0, 1);
    int on_both = 0;
    for (int n = 0; n < 2000; ++n) {
        Point3f v[3];
        for (Point3f& p : v) p = Point3f(pos(rng), pos(rng), pos(rng));
        Bounds3f box = box_of({v[0], v[1], v[2]});
        int axis = int(rng() % 3);
        float plane = box.min[axis] + u(rng) * (box.max[axis] - box.min[axis]);
        Bounds3f left, right;
        split_triangle_bounds(v[0], v[1], v[2], box, axis, plane, &left, &right);
        on_both += !left.empty() && !right.empty();
        auto inside = [](const Bounds3f& b, const Point3f& p) {
            return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y &&
                   p.z >= b.min.z && p.z <= b.max.z;
        };
        for (int k = 0; k < 200; ++k) {
            // A uniform point of the triangle, in double and rounded once.
            double s = u(rng), t = u(rng);
            if (s + t > 1) {
                s = 1 - s;
                t = 1 - t;
            }
            Point3f p;
            for (int i = 0; i < 3; ++i)
                p[i] = float(v[0][i] + s * (double(v[1][i]) - v[0][i]) +
                             t * (double(v[2][i]) - v[0][i]));
            if (p[axis] <= plane) {
                EXPECT_TRUE(inside(left, p)) << n << " " << k;
            }
            if (p[axis] >= plane) {
                EXPECT_TRUE(inside(right, p)) << n << " " << k;
            }
        }
        // And the boxes are tight: within the triangle's box, on their side of the plane.
        if (!left.empty()) {
            EXPECT_LE(left.max[axis], plane);
        }
        if (!right.empty()) {
            EXPECT_GE(right.min[axis], plane);
        }
    }
    EXPECT_GT(on_both, 1900);
}

}  // namespace
}  // namespace lucent
