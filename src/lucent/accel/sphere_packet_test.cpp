// SPDX-License-Identifier: MIT
// Sphere4 and Sphere8, still and moving, against the scalar sphere test, bit for bit: the same t
// and the same sphere for rays from outside, from inside, grazing and missing, with unused lanes.
#include "lucent/accel/sphere_packet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace lucent {
namespace {

// The packet's answer against the scalar lanes': same hit, same t to the bit, same sphere.
// Returns whether there was a hit.
bool same_answer(bool hp, bool hs, float t_packet, float t_scalar, uint32_t p_packet,
                 uint32_t p_scalar, int n, int k) {
    EXPECT_EQ(hp, hs) << n << " " << k;
    if (!hs || hp != hs) return false;
    uint32_t a, b;
    std::memcpy(&a, &t_packet, 4);
    std::memcpy(&b, &t_scalar, 4);
    EXPECT_EQ(a, b) << n << " " << k;
    EXPECT_EQ(p_packet, p_scalar) << n << " " << k;
    return true;
}

// Round n's packet of random spheres, still or moving from c0 to c0 + 0.5 g; the lanes where
// (n + i) % 7 == 3 are unused, as in a leaf's last packet.
template <typename Packet>
Packet random_packet(std::mt19937& rng, std::uniform_real_distribution<float>& pos,
                     std::uniform_real_distribution<float>& radius,
                     std::normal_distribution<float>& g, int n) {
    Packet s{};
    for (int i = 0; i < Packet::kLanes; ++i) {
        const bool used = (n + i) % 7 != 3;
        for (int k = 0; k < 3; ++k) {
            const float c = used ? pos(rng) : std::numeric_limits<float>::quiet_NaN();
            if constexpr (requires { s.c[k][i]; }) {
                s.c[k][i] = c;
            } else {
                s.c0[k][i] = c;
                s.c1[k][i] = used ? c + 0.5f * g(rng) : c;
            }
        }
        s.r[i] = used ? radius(rng) : 0;
        s.prim[i] = used ? uint32_t(100 + i) : kInvalidPrim;
    }
    return s;
}

template <typename Packet>
void check_against_scalar(uint32_t seed) {
    constexpr int W = Packet::kLanes;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-3, 3), radius(0.05f, 1.5f), u(0, 1);
    std::normal_distribution<float> g;
    int hits = 0, inside = 0;
    for (int n = 0; n < 3000; ++n) {
        const Packet s = random_packet<Packet>(rng, pos, radius, g, n);
        for (int k = 0; k < 8; ++k) {
            Vector3f d = normalize(Vector3f(g(rng), g(rng), g(rng)));
            Point3f o(pos(rng), pos(rng), pos(rng));
            if (k == 0 && s.prim[0] != kInvalidPrim)  // from inside the first sphere
                o = Point3f(s.c[0][0], s.c[1][0], s.c[2][0]) + d * (0.5f * s.r[0]);
            float t_max = k == 1 ? 2.0f * u(rng) : 100.0f;  // short rays end before some hits
            Ray ray{o, d, 0.001f, t_max};
            float t_packet = t_max, t_scalar = t_max;
            uint32_t p_packet = 0, p_scalar = 0;
            bool hp = intersect(s, ray, t_packet, &p_packet);
            bool hs = false;
            for (int i = 0; i < W; ++i) hs |= intersect_sphere_lane(s, i, ray, t_scalar, &p_scalar);
            if (!same_answer(hp, hs, t_packet, t_scalar, p_packet, p_scalar, n, k)) continue;
            ++hits;
            inside += k == 0;
        }
    }
    EXPECT_GT(hits, 3000);
    EXPECT_GT(inside, 1000);
}

TEST(SpherePacket, FourLanesMatchTheScalarTestBitForBit) { check_against_scalar<Sphere4>(1); }

TEST(SpherePacket, EightLanesMatchTheScalarTestBitForBit) { check_against_scalar<Sphere8>(2); }

// AVX-512's lanes, with their masks in mask registers (the tree's packets where the build has
// it; elsewhere the scalar test runs lane by lane).
TEST(SpherePacket, SixteenLanesMatchTheScalarTestBitForBit) {
    check_against_scalar<Sphere16>(9);
}

// Moving spheres at random times, some outside [0, 1] (clamped) and at its ends exactly.
template <typename Packet>
void check_moving_against_scalar(uint32_t seed) {
    constexpr int W = Packet::kLanes;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-3, 3), radius(0.05f, 1.5f), u(0, 1);
    std::uniform_real_distribution<float> time(-0.5f, 1.5f);
    std::normal_distribution<float> g;
    int hits = 0;
    for (int n = 0; n < 3000; ++n) {
        const Packet s = random_packet<Packet>(rng, pos, radius, g, n);
        for (int k = 0; k < 8; ++k) {
            Vector3f d = normalize(Vector3f(g(rng), g(rng), g(rng)));
            Point3f o(pos(rng), pos(rng), pos(rng));
            float t_max = k == 1 ? 2.0f * u(rng) : 100.0f;
            Ray ray{o, d, 0.001f, t_max, k == 2 ? 0.0f : k == 3 ? 1.0f : time(rng)};
            float t_packet = t_max, t_scalar = t_max;
            uint32_t p_packet = 0, p_scalar = 0;
            bool hp = intersect(s, ray, t_packet, &p_packet);
            bool hs = false;
            for (int i = 0; i < W; ++i)
                hs |= intersect_sphere_lane(s, i, ray, t_scalar, &p_scalar);
            if (!same_answer(hp, hs, t_packet, t_scalar, p_packet, p_scalar, n, k)) continue;
            ++hits;
        }
    }
    EXPECT_GT(hits, 2000);
}

TEST(SpherePacket, MovingSpheresMatchTheScalarTestBitForBit) {
    check_moving_against_scalar<MovingSpherePacket<4>>(3);
    check_moving_against_scalar<MovingSpherePacket<8>>(4);
    check_moving_against_scalar<MovingSpherePacket<16>>(10);
}

// occludes() against the closest test asked from a prim of 0, as the any-hit traversal asked it
// before: the same answer on random rays, and where the ray ends exactly at a root (no hit:
// the tie rule takes no root at t_far from prim 0) or one float past it (a hit).
template <typename Packet>
void check_occludes_against_closest(uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-3, 3), radius(0.05f, 1.5f), u(0, 1);
    std::normal_distribution<float> g;
    int blocked = 0, ends_on_root = 0;
    auto closest_from_prim_0 = [](const Packet& s, const Ray& ray, float t_far) {
        uint32_t prim = 0;
        return intersect(s, ray, t_far, &prim);
    };
    for (int n = 0; n < 3000; ++n) {
        const Packet s = random_packet<Packet>(rng, pos, radius, g, n);
        for (int k = 0; k < 8; ++k) {
            Vector3f d = normalize(Vector3f(g(rng), g(rng), g(rng)));
            Ray ray{Point3f(pos(rng), pos(rng), pos(rng)), d, 0.001f, 100.0f, u(rng)};
            float t_far = k == 1 ? 2.0f * u(rng) : 100.0f;
            bool expected = closest_from_prim_0(s, ray, t_far);
            ASSERT_EQ(occludes(s, ray, t_far), expected) << n << " " << k;
            blocked += expected;
            // The ray ending exactly at its first root, then one float past it.
            float t_hit = 100.0f;
            uint32_t prim = 0;
            if (!intersect(s, ray, t_hit, &prim)) continue;
            ASSERT_EQ(occludes(s, ray, t_hit), closest_from_prim_0(s, ray, t_hit)) << n;
            float past = std::nextafter(t_hit, 200.0f);
            ASSERT_EQ(occludes(s, ray, past), closest_from_prim_0(s, ray, past)) << n;
            EXPECT_TRUE(occludes(s, ray, past)) << n;
            ++ends_on_root;
        }
    }
    EXPECT_GT(blocked, 2000);
    EXPECT_GT(ends_on_root, 2000);
}

TEST(SpherePacket, AnyHitGivesTheClosestTestsAnswer) {
    check_occludes_against_closest<Sphere4>(5);
    check_occludes_against_closest<Sphere8>(6);
    check_occludes_against_closest<MovingSpherePacket<4>>(7);
    check_occludes_against_closest<MovingSpherePacket<8>>(8);
    check_occludes_against_closest<Sphere16>(11);
    check_occludes_against_closest<MovingSpherePacket<16>>(12);
}

}  // namespace
}  // namespace lucent
