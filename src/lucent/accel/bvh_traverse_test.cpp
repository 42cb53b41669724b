// SPDX-License-Identifier: MIT
// Closest-hit traversal against testing every leaf, on a tree built by hand where hits come
// within an ulp of each other and of a box's face.
#include "lucent/accel/bvh_traverse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lucent/geometry/triangle.h"

namespace lucent {
namespace {

// One wide node over the triangles' boxes, each triangle a leaf of its own.
WideBvh one_node(const Point3f (*tris)[3], int count) {
    WideBvh bvh;
    bvh.nodes.push_back(empty_wide_node());
    for (int c = 0; c < count; ++c) {
        Bounds3f b;
        for (int k = 0; k < 3; ++k) b.extend(tris[c][k]);
        set_slot(bvh.nodes[0], c, b, make_leaf_ref(uint32_t(c), 1));
    }
    bvh.root = 0;
    return bvh;
}

// Triangle 0 lies in the plane y = 0, so its box is flat and the ray enters it where it hits
// the triangle; the computed entry may round an ulp past the triangle's computed t. Triangle 1,
// just below and tilted, has a box that the ray enters first, and is hit at the same t or an ulp
// or two later. Once triangle 1's hit is found, triangle 0's box must still be tested: it holds
// the closer hit, or the tie that the lower index wins. (Before the traversal gave the check at
// the stack's pop the box test's slack, 837 of 1.9 million such rays got triangle 1.)
TEST(BvhTraverse, ClosestHitKeepsABoxEnteredWhereItsPrimitiveIsHit) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    int rays = 0, wrong = 0;
    for (int i = 0; i < 400000; ++i) {
        const float delta = std::ldexp(u(rng), -22), tilt = std::ldexp(u(rng), -12);
        const Point3f tris[2][3] = {
            {{0, 0, 0}, {4, 0, 0}, {0, 0, 4}},
            {{-1, -delta - tilt, -1}, {6, -delta + tilt, -1}, {-1, -delta + tilt, 6}}};
        const Point3f o(0.5f + u(rng), 1.0f + u(rng), 0.5f + u(rng));
        const Point3f target(0.3f + 2 * u(rng), 0.0f, 0.3f + 2 * u(rng));
        const Ray ray{o, normalize(target - o), 0.0f, kInfinity, 0.0f};
        float t[2], b1, b2;
        if (!intersect_triangle(tris[0][0], tris[0][1], tris[0][2], ray, kInfinity, &t[0], &b1,
                                &b2) ||
            !intersect_triangle(tris[1][0], tris[1][1], tris[1][2], ray, kInfinity, &t[1], &b1,
                                &b2))
            continue;
        ++rays;
        const int expected = t[0] <= t[1] ? 0 : 1;  // a tie goes to the lower index
        const WideBvh bvh = one_node(tris, 2);
        float t_far = kInfinity;
        int found = -1;
        traverse_closest(bvh, ray, t_far, [&](uint32_t offset, uint32_t, float& far) {
            const Point3f* p = tris[offset];
            float hit;
            if (intersect_triangle(p[0], p[1], p[2], ray, triangle_t_bound(far), &hit, &b1,
                                   &b2) &&
                (hit < far || (hit == far && int(offset) < found))) {
                far = hit;
                found = int(offset);
            }
        });
        wrong += found != expected;
    }
    EXPECT_GT(rays, 300000);
    EXPECT_EQ(wrong, 0) << "of " << rays << " rays";
}

}  // namespace
}  // namespace lucent
