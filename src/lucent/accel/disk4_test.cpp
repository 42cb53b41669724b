// SPDX-License-Identifier: MIT
// The Disk4 packet against the scalar disk test, lane by lane and bit for bit: random disks and
// rings in every orientation, rays from everywhere (some parallel to a disk's plane), and
// packets with unused lanes; and a hit worked by hand.
#include "lucent/accel/disk4.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

namespace lucent {
namespace {

Disk4 pack(const std::vector<Disk>& disks) {
    Disk4 p;
    for (int lane = 0; lane < 4; ++lane) {
        bool used = lane < int(disks.size());
        set_lane(p, lane, used ? &disks[lane] : nullptr);
        p.prim[lane] = used ? uint32_t(lane) : kInvalidPrim;
    }
    return p;
}

TEST(Disk4, AgreesWithTheScalarTestBitForBit) {
    std::mt19937 rng(777);
    std::uniform_real_distribution<float> pos(-3, 3), radius(0.1f, 2.0f);
    std::normal_distribution<float> g;
    int hits = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<Disk> disks;
        for (int i = 0; i < 1 + trial % 4; ++i) {
            // Every fourth axis-aligned (rays parallel to it below), every third a ring.
            Normal3f n = i % 4 == 0 ? Normal3f(0, 0, 1) : Normal3f(g(rng), g(rng), g(rng));
            float r = radius(rng);
            Disk d;
            ASSERT_TRUE(make_disk(Point3f(pos(rng), pos(rng), pos(rng)), n, r,
                                  i % 3 == 0 ? 0.4f * r : 0.0f, 0, &d));
            disks.push_back(d);
        }
        Disk4 packet = pack(disks);
        for (int r = 0; r < 8; ++r) {
            Vector3f d = r == 0 ? Vector3f(1, 0, 0) : normalize(Vector3f(g(rng), g(rng), g(rng)));
            Ray ray{Point3f(pos(rng), pos(rng), pos(rng)), d};
            float ta = ray.t_max, tb = ray.t_max;
            uint32_t pa = 99, pb = 99;
            bool a = intersect(packet, ray, ta, &pa), b = false;
            for (size_t i = 0; i < disks.size(); ++i) {
                float t;
                if (intersect(disks[i], ray, tb, &t)) {
                    tb = t;
                    pb = uint32_t(i);
                    b = true;
                }
            }
            ASSERT_EQ(a, b);
            if (!a) continue;
            ++hits;
            EXPECT_EQ(std::bit_cast<uint32_t>(ta), std::bit_cast<uint32_t>(tb));
            EXPECT_EQ(pa, pb);
        }
    }
    EXPECT_GT(hits, 1000);
}

TEST(Disk4, ARingIsMissedInItsHoleAndHitOnItsBand) {
    Disk ring;
    ASSERT_TRUE(make_disk(Point3f(0, 0, 5), Normal3f(0, 0, -1), 2, 1, 0, &ring));
    Disk4 p = pack({ring});
    float t = kInfinity;
    uint32_t prim = 9;
    EXPECT_FALSE(intersect(p, Ray{Point3f(0.5f, 0, 0), Vector3f(0, 0, 1)}, t, &prim));  // hole
    EXPECT_FALSE(intersect(p, Ray{Point3f(2.5f, 0, 0), Vector3f(0, 0, 1)}, t, &prim));  // outside
    ASSERT_TRUE(intersect(p, Ray{Point3f(1.5f, 0, 0), Vector3f(0, 0, 1)}, t, &prim));   // band
    EXPECT_FLOAT_EQ(t, 5);
    EXPECT_EQ(prim, 0u);
}

}  // namespace
}  // namespace lucent
