// SPDX-License-Identifier: MIT
// The Cone4 packet against the scalar cone test, lane by lane and bit for bit: random cones,
// cylinders and cones that close to a point, rays from everywhere, rays along a cylinder's
// surface (the scalar test's linear case) and packets with unused lanes.
#include "lucent/accel/cone4.h"

#include <gtest/gtest.h>

#include <bit>
#include <limits>
#include <random>
#include <vector>

namespace lucent {
namespace {

Cone4 pack(const std::vector<Cone>& cones) {
    Cone4 p;
    for (int lane = 0; lane < 4; ++lane) {
        bool used = lane < int(cones.size());
        set_lane(p, lane, used ? &cones[lane] : nullptr);
        p.prim[lane] = used ? uint32_t(lane) : kInvalidPrim;
    }
    return p;
}

// The closest hit by the scalar test, lane after lane as a leaf would run it.
bool scalar(const std::vector<Cone>& cones, const Ray& ray, float& t_far, uint32_t* prim) {
    bool found = false;
    for (size_t i = 0; i < cones.size(); ++i) {
        float t;
        if (intersect(cones[i], ray, t_far, &t)) {
            t_far = t;
            *prim = uint32_t(i);
            found = true;
        }
    }
    return found;
}

void expect_same(const std::vector<Cone>& cones, const Ray& ray, int* hits) {
    Cone4 packet = pack(cones);
    float ta = ray.t_max, tb = ray.t_max;
    uint32_t pa = 99, pb = 99;
    bool a = intersect(packet, ray, ta, &pa), b = scalar(cones, ray, tb, &pb);
    ASSERT_EQ(a, b);
    if (!a) return;
    ++*hits;
    EXPECT_EQ(std::bit_cast<uint32_t>(ta), std::bit_cast<uint32_t>(tb)) << ta << " vs " << tb;
    EXPECT_EQ(pa, pb);
}

TEST(Cone4, AgreesWithTheScalarTestBitForBit) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<float> pos(-3, 3), radius(0.05f, 1.2f);
    std::normal_distribution<float> g;
    int hits = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<Cone> cones;
        int n = 1 + trial % 4;  // packets of 1 to 4 cones: unused lanes too
        for (int i = 0; i < n; ++i) {
            Point3f base(pos(rng), pos(rng), pos(rng));
            Point3f apex = base + Vector3f(g(rng), g(rng), g(rng));
            float r0 = radius(rng);
            // Cylinders, cones, and cones that close to a point at either end.
            float r1 = i % 3 == 0 ? r0 : (i % 3 == 1 ? 0.0f : radius(rng));
            Cone c;
            ASSERT_TRUE(make_cone(base, r0, apex, r1, 0, false, &c));
            cones.push_back(c);
        }
        for (int r = 0; r < 8; ++r) {
            Ray ray{Point3f(pos(rng), pos(rng), pos(rng)),
                    normalize(Vector3f(g(rng), g(rng), g(rng)))};
            if (r == 7) ray.t_min = 0.5f;
            expect_same(cones, ray, &hits);
        }
    }
    EXPECT_GT(hits, 1000);  // about 1250 of the 24000 rays hit
}

TEST(Cone4, RaysAlongACylinderGoThroughTheScalarLinearCase) {
    // A cylinder along z, and rays parallel to its axis: a = 0, the linear case. Inside the
    // tube they never meet the wall; a cone beside it in the packet is still found.
    Cone tube, cone;
    ASSERT_TRUE(make_cone(Point3f(0, 0, 0), 1, Point3f(0, 0, 4), 1, 0, false, &tube));
    ASSERT_TRUE(make_cone(Point3f(0.5f, 0, 6), 1, Point3f(0.5f, 0, 8), 0, 0, false, &cone));
    int hits = 0;
    for (float x : {0.0f, 0.5f, 0.99f, 1.0f, 2.0f}) {
        Ray ray{Point3f(x, 0, -1), Vector3f(0, 0, 1)};
        expect_same({tube}, ray, &hits);
        expect_same({tube, cone}, ray, &hits);
        expect_same({cone, tube, tube}, ray, &hits);
    }
    EXPECT_GT(hits, 0);
    // And a hand-worked hit: from (3, 0, 2) along -x the tube is met at x = 1, t = 2.
    Cone4 p = pack({tube});
    float t = kInfinity;
    uint32_t prim = 9;
    ASSERT_TRUE(intersect(p, Ray{Point3f(3, 0, 2), Vector3f(-1, 0, 0)}, t, &prim));
    EXPECT_FLOAT_EQ(t, 2);
    EXPECT_EQ(prim, 0u);
}

}  // namespace
}  // namespace lucent
