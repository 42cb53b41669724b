// SPDX-License-Identifier: MIT
// The Polygon4 packet against the scalar polygon test, lane by lane and bit for bit: random
// convex and star-shaped outlines of 3 to 12 vertices in every orientation, both outline tests,
// rays from everywhere (some parallel to a plane), packets with unused lanes and lanes in any
// order; ties between coplanar polygons; and hits worked by hand.
#include "lucent/accel/polygon4.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <vector>

#include "lucent/core/frame.h"

namespace lucent {
namespace {

// Polygons over one vertex array; `order` says which polygon goes in which lane.
struct Polygons {
    std::vector<Point3f> vertices;
    std::vector<Polygon> polygons;

    void add(const std::vector<Point3f>& outline, PolygonTest test = PolygonTest::Crossings) {
        auto first = static_cast<uint32_t>(vertices.size());
        vertices.insert(vertices.end(), outline.begin(), outline.end());
        Polygon p;
        ASSERT_TRUE(make_polygon(vertices, first, uint32_t(outline.size()), 0, &p));
        p.test = test;
        polygons.push_back(p);
    }

    std::vector<float> outlines;

    // With `outline`, the outlines as a tree packs them (the SIMD crossings test where every
    // lane allows it); without, the scalar outline test of each lane.
    Polygon4 pack(const std::vector<int>& order, bool outline = true) {
        Polygon4 p;
        for (int lane = 0; lane < 4; ++lane) {
            bool used = lane < int(order.size());
            set_lane(p, lane, used ? &polygons[order[lane]] : nullptr,
                     used ? uint32_t(order[lane]) : 0);
        }
        p.polygons = polygons.data();
        p.vertices = vertices.data();
        if (outline) {
            size_t offset = add_outline(p, outlines);
            p.outline = outlines.data() + offset;
        }
        return p;
    }

    // The scalar reference: every polygon in index order, the first of equal hits kept.
    bool scan(const Ray& ray, float* t_hit, uint32_t* prim) const {
        float t_far = ray.t_max;
        bool found = false;
        for (size_t i = 0; i < polygons.size(); ++i) {
            float t;
            if (intersect(polygons[i], vertices.data(), ray, t_far, &t)) {
                t_far = t;
                *prim = uint32_t(i);
                found = true;
            }
        }
        *t_hit = t_far;
        return found;
    }
};

// A star (or, with inner == outer, a regular polygon) of `points` tips around c in the plane
// spanned by u and v.
std::vector<Point3f> star(const Point3f& c, const Vector3f& u, const Vector3f& v, int points,
                          float outer, float inner) {
    std::vector<Point3f> outline;
    for (int k = 0; k < 2 * points; ++k) {
        float a = float(k) * kPi / float(points);
        float r = k % 2 == 0 ? outer : inner;
        outline.push_back(c + u * (r * std::cos(a)) + v * (r * std::sin(a)));
    }
    return outline;
}

class Polygon4Test : public testing::TestWithParam<bool> {};

TEST_P(Polygon4Test, AgreesWithTheScalarTestBitForBit) {
    const bool outline = GetParam();
    std::mt19937 rng(4242);
    std::uniform_real_distribution<float> pos(-3, 3), size(0.3f, 2.0f), unit(0, 1);
    std::normal_distribution<float> g;
    int hits = 0, parallel = 0, simd = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        Polygons set;
        int n = 1 + trial % 4;
        for (int i = 0; i < n; ++i) {
            // Every fourth in the plane z = const (rays along x below are parallel to it).
            Normal3f normal = i % 4 == 0 ? Normal3f(0, 0, 1) : Normal3f(g(rng), g(rng), g(rng));
            Frame frame = Frame::from_z(normalize(to_vector(normal)));
            float outer = size(rng);
            float inner = trial % 3 == 0 ? outer : outer * (0.3f + 0.6f * unit(rng));
            set.add(star(Point3f(pos(rng), pos(rng), pos(rng)), frame.s, frame.t,
                         outline && trial % 7 == 3 && i == n - 1 ? 9 : 2 + int(rng() % 5),
                         outer, inner),
                    // With outlines in SIMD, every tenth trial has an angle sum (the packet
                    // then tests each lane alone), and every seventh an outline too long for
                    // the SIMD test; else, half the polygons have angle sums.
                    (outline ? trial % 10 == 9 && i == 0 : i % 2 == 1)
                        ? PolygonTest::AngleSum
                        : PolygonTest::Crossings);
        }
        // The lanes in a shuffled order: the packet's answer must not depend on it.
        std::vector<int> order(n);
        for (int i = 0; i < n; ++i) order[i] = i;
        std::shuffle(order.begin(), order.end(), rng);
        Polygon4 packet = set.pack(order, outline);
        simd += packet.corners != 0;
        for (int r = 0; r < 8; ++r) {
            Vector3f d = r == 0 ? Vector3f(1, 0, 0) : normalize(Vector3f(g(rng), g(rng), g(rng)));
            Point3f o(pos(rng), pos(rng), pos(rng));
            // Half the rays aimed at a polygon's centre of vertices, so that most hit.
            if (r % 2 == 1) {
                const Polygon& target = set.polygons[rng() % n];
                Point3f c(0, 0, 0);
                for (uint32_t k = 0; k < target.count; ++k)
                    c = c + to_vector(set.vertices[target.first + k]) * (1.0f / target.count);
                d = normalize(c - o);
            }
            Ray ray{o, d};
            float ta = ray.t_max, tb;
            uint32_t pa = 0, pb = 99;
            bool a = intersect(packet, ray, ta, &pa);
            bool b = set.scan(ray, &tb, &pb);
            parallel += r == 0;
            ASSERT_EQ(a, b) << "trial " << trial << " ray " << r;
            if (!a) continue;
            ++hits;
            EXPECT_EQ(std::bit_cast<uint32_t>(ta), std::bit_cast<uint32_t>(tb));
            EXPECT_EQ(pa, pb);
        }
    }
    EXPECT_GT(hits, 4000);
    EXPECT_GT(parallel, 0);
    if (outline)
        EXPECT_GT(simd, 1400);  // the rest: an angle sum or an outline of 18 corners
    else
        EXPECT_EQ(simd, 0);
}

TEST_P(Polygon4Test, ASquareIsHitWhereItsPlaneIsAndAStarMissedBetweenItsTips) {
    Polygons set;
    // A square 2 x 2 at z = 5 facing the origin, and a five-pointed star at z = 3.
    set.add({Point3f(-1, -1, 5), Point3f(-1, 1, 5), Point3f(1, 1, 5), Point3f(1, -1, 5)});
    set.add(star(Point3f(0, 0, 3), Vector3f(1, 0, 0), Vector3f(0, 1, 0), 5, 2.0f, 0.5f));
    Polygon4 p = set.pack({0, 1}, GetParam());
    // Through the star's centre: the star, at t = 3.
    float t = kInfinity;
    uint32_t prim = 0;
    ASSERT_TRUE(intersect(p, Ray{Point3f(0, 0, 0), Vector3f(0, 0, 1)}, t, &prim));
    EXPECT_FLOAT_EQ(t, 3);
    EXPECT_EQ(prim, 1u);
    // Between two tips (at 36 degrees, radius 0.9 > the inner 0.5): past the star, the square.
    t = kInfinity;
    float a = kPi / 5;
    ASSERT_TRUE(intersect(p, Ray{Point3f(0.9f * std::cos(a), 0.9f * std::sin(a), 0),
                                 Vector3f(0, 0, 1)},
                          t, &prim));
    EXPECT_FLOAT_EQ(t, 5);
    EXPECT_EQ(prim, 0u);
    // Outside both; and parallel to both planes.
    t = kInfinity;
    EXPECT_FALSE(intersect(p, Ray{Point3f(3, 0, 0), Vector3f(0, 0, 1)}, t, &prim));
    EXPECT_FALSE(intersect(p, Ray{Point3f(-5, 0, 4), Vector3f(1, 0, 0)}, t, &prim));
    // Behind the ray's start, and beyond t_far.
    t = kInfinity;
    EXPECT_FALSE(intersect(p, Ray{Point3f(0, 0, 6), Vector3f(0, 0, 1)}, t, &prim));
    t = 2.5f;
    EXPECT_FALSE(intersect(p, Ray{Point3f(0, 0, 0), Vector3f(0, 0, 1)}, t, &prim));
    EXPECT_EQ(t, 2.5f);
}

TEST_P(Polygon4Test, OfCoplanarPolygonsHitAtOneTTheLowestIndexWinsInAnyLaneOrder) {
    Polygons set;
    for (int i = 0; i < 4; ++i)
        set.add({Point3f(-1, -1, 2), Point3f(1, -1, 2), Point3f(1, 1, 2), Point3f(-1, 1, 2)});
    for (const std::vector<int>& order :
         {std::vector<int>{3, 2, 1, 0}, {2, 0, 3, 1}, {1, 3}, {3}}) {
        Polygon4 p = set.pack(order, GetParam());
        float t = kInfinity;
        uint32_t prim = 0;
        ASSERT_TRUE(intersect(p, Ray{Point3f(0.2f, 0.3f, 0), Vector3f(0, 0, 1)}, t, &prim));
        EXPECT_FLOAT_EQ(t, 2);
        EXPECT_EQ(prim, *std::min_element(order.begin(), order.end()));
        // A hit already at t = 2 from prim 2 (another packet): only a lower prim may take it.
        t = 2;
        prim = 2;
        bool lower = *std::min_element(order.begin(), order.end()) < 2;
        EXPECT_EQ(intersect(p, Ray{Point3f(0.2f, 0.3f, 0), Vector3f(0, 0, 1)}, t, &prim), lower);
        EXPECT_EQ(prim, lower ? uint32_t(*std::min_element(order.begin(), order.end())) : 2u);
    }
}

TEST_P(Polygon4Test, OnAnEdgeTwoPolygonsShareItClaimsWhatTheScalarTestClaims) {
    // A hexagon cut along a diagonal into two quads, tilted so that the points of the cut do
    // not fall on round numbers; rays down onto points of the cut, where the half-open rule
    // and the rounding of the crossing (from the edge's lower end) decide.
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> unit(0, 1);
    int claims = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Polygons set;
        float tilt = 0.1f + unit(rng);
        auto at = [&](float x, float y) { return Point3f(x, y, 4 + tilt * x - 0.3f * y); };
        std::vector<Point3f> hex;
        for (int k = 0; k < 6; ++k)
            hex.push_back(at(std::cos(float(k) * kPi / 3), std::sin(float(k) * kPi / 3)));
        set.add({hex[0], hex[1], hex[2], hex[3]});
        set.add({hex[3], hex[4], hex[5], hex[0]});
        Polygon4 p = set.pack({0, 1}, GetParam());
        for (int r = 0; r < 20; ++r) {
            float s = unit(rng);
            Point3f on = hex[0] + (hex[3] - hex[0]) * s;
            Ray ray{Point3f(on.x, on.y, 0), Vector3f(0, 0, 1)};
            float ta = ray.t_max, tb;
            uint32_t pa = 0, pb = 99;
            bool a = intersect(p, ray, ta, &pa);
            bool b = set.scan(ray, &tb, &pb);
            ASSERT_EQ(a, b);
            if (!a) continue;
            ++claims;
            EXPECT_EQ(pa, pb);
            EXPECT_EQ(std::bit_cast<uint32_t>(ta), std::bit_cast<uint32_t>(tb));
        }
    }
    // Nearly all are claimed (a ray may meet the plane a rounding outside both quads).
    EXPECT_GT(claims, 3600);
}

INSTANTIATE_TEST_SUITE_P(OutlinesInSimdOrLaneByLane, Polygon4Test, testing::Bool());

}  // namespace
}  // namespace lucent
