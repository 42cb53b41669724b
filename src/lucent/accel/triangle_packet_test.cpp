// SPDX-License-Identifier: MIT
// The four-, eight- and sixteen-lane triangle packets (in SIMD where the build has the
// instructions, else lane by lane) against the scalar watertight test, bit for bit: random
// triangles, rays from everywhere, rays through shared edges and vertices of a grid (the
// zero-edge case that recomputes in double precision), degenerate triangles and unused lanes;
// and ties, which go to the lower prim in any order of lanes and packets.
#include "lucent/accel/triangle_packet.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <random>
#include <vector>

namespace lucent {
namespace {

using Tri = std::array<Point3f, 3>;

template <int W>
TrianglePacket<W> pack(const std::vector<Tri>& tris) {
    TrianglePacket<W> p{};
    for (int lane = 0; lane < W; ++lane) {
        bool used = lane < int(tris.size());
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) p.v[k][a][lane] = used ? tris[lane][k][a] : 0.0f;
        p.prim[lane] = used ? uint32_t(lane) : kInvalidPrim;
    }
    return p;
}

// The closest hit by the scalar test, lane after lane as a leaf would run it: up to t_far
// inclusive, then the t it returns decides, ties going to the lowest index.
bool scalar(const std::vector<Tri>& tris, const Ray& ray, float& t_far, uint32_t* prim, float* b1,
            float* b2) {
    bool found = false;
    for (size_t i = 0; i < tris.size(); ++i) {
        float t, c1, c2;
        if (intersect_triangle(tris[i][0], tris[i][1], tris[i][2], ray, triangle_t_bound(t_far),
                               &t, &c1, &c2) &&
            (t < t_far || (t == t_far && i < *prim))) {
            t_far = t;
            *prim = uint32_t(i);
            *b1 = c1;
            *b2 = c2;
            found = true;
        }
    }
    return found;
}

template <int W>
void expect_same(const std::vector<Tri>& tris, const Ray& ray, int* hits) {
    TrianglePacket<W> packet = pack<W>(tris);
    float ta = ray.t_max, tb = ray.t_max, a1 = 0, a2 = 0, s1 = 0, s2 = 0;
    uint32_t pa = 0, pb = 0;  // no tie may win at the ray's end
    bool a = intersect(packet, ShearedRay(ray), ray, ta, &pa, &a1, &a2);
    bool b = scalar(tris, ray, tb, &pb, &s1, &s2);
    ASSERT_EQ(a, b) << W << " lanes";
    if (!a) return;
    ++*hits;
    EXPECT_EQ(std::bit_cast<uint32_t>(ta), std::bit_cast<uint32_t>(tb)) << ta << " vs " << tb;
    EXPECT_EQ(std::bit_cast<uint32_t>(a1), std::bit_cast<uint32_t>(s1));
    EXPECT_EQ(std::bit_cast<uint32_t>(a2), std::bit_cast<uint32_t>(s2));
    EXPECT_EQ(pa, pb);
}

template <int W>
void random_triangles() {
    std::mt19937 rng(9000 + W);
    std::uniform_real_distribution<float> pos(-3, 3), size(0.05f, 2.0f);
    std::normal_distribution<float> g;
    int hits = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<Tri> tris;
        int n = 1 + trial % W;  // 1 to W triangles: unused lanes too
        for (int i = 0; i < n; ++i) {
            Point3f c(pos(rng), pos(rng), pos(rng));
            Tri t = {c, c + Vector3f(g(rng), g(rng), g(rng)) * size(rng),
                     c + Vector3f(g(rng), g(rng), g(rng)) * size(rng)};
            if (i == 2) t[2] = t[1] + (t[1] - t[0]);  // degenerate: a line, never hit
            tris.push_back(t);
        }
        for (int r = 0; r < 8; ++r) {
            Point3f o(pos(rng), pos(rng), pos(rng));
            Vector3f d = normalize(Vector3f(g(rng), g(rng), g(rng)));
            if (r % 2 == 0) {  // half the rays aimed at a point of one of the triangles
                const Tri& t = tris[r / 2 % n];
                std::uniform_real_distribution<float> u(0, 1);
                float a = u(rng), b = u(rng) * (1 - a);
                d = normalize(t[0] + (t[1] - t[0]) * a + (t[2] - t[0]) * b - o);
            }
            Ray ray{o, d};
            if (r == 7) ray.t_min = 0.5f;
            if (r == 6) ray.t_max = 1.5f;
            expect_same<W>(tris, ray, &hits);
        }
    }
    EXPECT_GT(hits, 6000);  // about 7500 to 8000 of the 24000 rays hit
}

TEST(TrianglePacket, FourLanesAgreeWithTheScalarTestBitForBit) { random_triangles<4>(); }
TEST(TrianglePacket, EightLanesAgreeWithTheScalarTestBitForBit) { random_triangles<8>(); }
TEST(TrianglePacket, SixteenLanesAgreeWithTheScalarTestBitForBit) { random_triangles<16>(); }

// A grid of unit squares split into triangles, and rays down the grid lines and through its
// vertices: edge functions are exactly zero there, so the packets take the scalar test's
// double-precision path. Each shared edge is hit by exactly one of its two triangles' tests in
// the scalar code; the packets must pick the same one.
template <int W>
void grid_edges() {
    std::vector<Tri> tris;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            Point3f p00(x, y, 0), p10(x + 1, y, 0), p01(x, y + 1, 0), p11(x + 1, y + 1, 0);
            tris.push_back({p00, p10, p11});
            tris.push_back({p00, p11, p01});
        }
    int hits = 0;
    for (int pass = 0; pass < (W >= 8 ? 1 : 2); ++pass) {
        std::vector<Tri> part(tris.begin() + pass * W,
                              tris.begin() + std::min<size_t>(tris.size(), (pass + 1) * W));
        for (float x : {0.0f, 0.5f, 1.0f, 1.25f, 2.0f})
            for (float y : {0.0f, 0.5f, 1.0f, 1.5f, 2.0f})
                for (Vector3f d : {Vector3f(0, 0, -1), normalize(Vector3f(0.3f, 0.0f, -1)),
                                   normalize(Vector3f(1, 1, -1))}) {
                    Ray ray{Point3f(x, y, 0) - d * 3.0f, d};
                    expect_same<W>(part, ray, &hits);
                }
    }
    EXPECT_GT(hits, 20);
}

TEST(TrianglePacket, FourLanesTakeTheScalarPathOnSharedEdges) { grid_edges<4>(); }
TEST(TrianglePacket, EightLanesTakeTheScalarPathOnSharedEdges) { grid_edges<8>(); }
TEST(TrianglePacket, SixteenLanesTakeTheScalarPathOnSharedEdges) { grid_edges<16>(); }

// A triangle twice (the same corners), under prims whose order is not the lanes' or the
// packets': the lower prim wins in one packet and across two tested either way round, also
// where the ray passes through an edge (the zero-edge lanes, tested one by one).
template <int W>
void ties_go_to_the_lower_prim() {
    std::mt19937 rng(31 + W);
    std::uniform_real_distribution<float> pos(-3, 3), u(0, 1);
    std::normal_distribution<float> g;
    int ties = 0;
    for (int trial = 0; trial < 400; ++trial) {
        bool on_grid = trial % 4 == 0;  // whole-number corners, rays through an edge midpoint
        Point3f c = on_grid ? Point3f(std::round(pos(rng)), std::round(pos(rng)), 0)
                            : Point3f(pos(rng), pos(rng), pos(rng));
        Tri t = on_grid ? Tri{c, c + Vector3f(2, 0, 0), c + Vector3f(0, 2, 0)}
                        : Tri{c, c + Vector3f(g(rng), g(rng), g(rng)),
                              c + Vector3f(g(rng), g(rng), g(rng))};
        float a = on_grid ? 0.5f : u(rng), b = on_grid ? 0.0f : u(rng) * (1 - a);
        Point3f target = t[0] + (t[1] - t[0]) * a + (t[2] - t[0]) * b;
        // On the grid, straight down: the edge function is exactly zero.
        Point3f o = on_grid ? target + Vector3f(0, 0, 3) : Point3f(pos(rng), pos(rng), 5);
        Ray ray{o, normalize(target - o)};
        // One packet: the copy of prim 2 in a later lane than the copy of prim 5.
        TrianglePacket<W> one = pack<W>({t, t});
        one.prim[0] = 5;
        one.prim[1] = 2;
        float t_one = kInfinity, b1, b2;
        uint32_t prim_one = 0;
        if (!intersect(one, ShearedRay(ray), ray, t_one, &prim_one, &b1, &b2)) continue;
        ++ties;
        EXPECT_EQ(prim_one, 2u);
        // Two packets, one copy each, in both orders.
        TrianglePacket<W> high = pack<W>({t}), low = pack<W>({t});
        high.prim[0] = 5;
        low.prim[0] = 2;
        for (bool low_first : {false, true}) {
            float t_far = kInfinity;
            uint32_t prim = 0;
            const TrianglePacket<W>& first = low_first ? low : high;
            const TrianglePacket<W>& second = low_first ? high : low;
            intersect(first, ShearedRay(ray), ray, t_far, &prim, &b1, &b2);
            intersect(second, ShearedRay(ray), ray, t_far, &prim, &b1, &b2);
            EXPECT_EQ(prim, 2u) << "low packet first: " << low_first;
            EXPECT_EQ(t_far, t_one);
        }
    }
    EXPECT_GT(ties, 200);
}

TEST(TrianglePacket, FourLanesGiveTiesToTheLowerPrim) { ties_go_to_the_lower_prim<4>(); }
TEST(TrianglePacket, EightLanesGiveTiesToTheLowerPrim) { ties_go_to_the_lower_prim<8>(); }
TEST(TrianglePacket, SixteenLanesGiveTiesToTheLowerPrim) { ties_go_to_the_lower_prim<16>(); }

}  // namespace
}  // namespace lucent
