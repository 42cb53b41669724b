// SPDX-License-Identifier: MIT
// The BVH against a brute-force scan: same closest hit and same occlusion on many random rays.
#include "lucent/accel/bvh_accel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace lucent {
namespace {

ShapeSet random_shapes(std::mt19937& rng, int n) {
    std::uniform_real_distribution<float> pos(-10, 10), size(0.05f, 1.5f);
    ShapeSet s;
    s.meshes.resize(5);  // with spheres and other shapes: seven trees under the top level
    for (int i = 0; i < n; ++i) {
        Point3f c(pos(rng), pos(rng), pos(rng));
        switch (i % 4) {
            case 0:
                s.spheres.push_back(Sphere{c, size(rng), 0, false});
                break;
            case 1: {
                TriangleMesh& m = s.meshes[(i / 4) % 5];
                auto base = static_cast<uint32_t>(m.positions.size());
                for (int k = 0; k < 3; ++k)
                    m.positions.push_back(c + Vector3f(size(rng), size(rng), size(rng)));
                m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
                break;
            }
            case 2: {
                auto first = static_cast<uint32_t>(s.polygon_vertices.size());
                float r = size(rng);
                s.polygon_vertices.insert(s.polygon_vertices.end(),
                                          {c, c + Vector3f(r, 0, 0), c + Vector3f(r, r, 0),
                                           c + Vector3f(0.5f * r, 0.3f * r, 0), c + Vector3f(0, r, 0)});
                Polygon p;
                EXPECT_TRUE(make_polygon(s.polygon_vertices, first, 5, 0, &p));
                s.polygons.push_back(p);
                break;
            }
            default: {
                Cone cone;
                EXPECT_TRUE(make_cone(c, size(rng), c + Vector3f(size(rng), size(rng), 1), 0.1f,
                                      0, false, &cone));
                s.cones.push_back(cone);
            }
        }
    }
    // Disks in every orientation, a few of them rings, some axis-aligned (flat boxes).
    std::normal_distribution<float> g;
    for (int i = 0; i < n / 8; ++i) {
        Normal3f normal = i % 4 == 0 ? Normal3f(0, 1, 0) : Normal3f(g(rng), g(rng), g(rng));
        Disk d;
        EXPECT_TRUE(make_disk(Point3f(pos(rng), pos(rng), pos(rng)), normal, size(rng),
                              i % 3 == 0 ? 0.04f : 0.0f, 0, &d));
        s.disks.push_back(d);
    }
    // A degenerate (zero-area) triangle must never be hit and must not upset the build.
    TriangleMesh& m = s.meshes[0];
    auto base = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    s.planes.push_back(make_plane(0, 1, 0, 12, 0));
    for (uint32_t i = 0; i < s.meshes.size(); ++i) s.add_instance(i);
    // Mesh 1 placed twice more: rotated and non-uniformly scaled, and mirrored.
    Transform turned = Transform::translate({3, -2, 1}) * Transform::rotate(40, {1, 2, 0.5f}) *
                       Transform::scale(1.5f, 0.7f, 1.2f);
    Transform mirrored = Transform::scale(-1, 1, 1);
    s.add_instance(1, &turned);
    s.add_instance(1, &mirrored);
    return s;
}

Vector3f random_direction(std::mt19937& rng, bool axis_parallel) {
    std::normal_distribution<float> g;
    if (axis_parallel) {
        Vector3f d;
        d[static_cast<int>(rng() % 3)] = (rng() & 1) ? 1.0f : -1.0f;
        return d;
    }
    return normalize(Vector3f(g(rng), g(rng), g(rng)));
}

class BvhSplitsTest : public ::testing::TestWithParam<BvhSplits> {};

INSTANTIATE_TEST_SUITE_P(Splits, BvhSplitsTest,
                         ::testing::Values(BvhSplits::Object, BvhSplits::Spatial),
                         [](const auto& info) {
                             return info.param == BvhSplits::Object ? "Object" : "Spatial";
                         });

TEST_P(BvhSplitsTest, ClosestHitMatchesBruteForce) {
    std::mt19937 rng(12111);
    ShapeSet shapes = random_shapes(rng, 400);
    BvhAccel bvh(shapes, 0, GetParam());
    LinearAccel brute(shapes);
    std::uniform_real_distribution<float> pos(-14, 14);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        // Origins inside and outside the scene's box, a fifth of the rays axis-parallel.
        Ray ray{Point3f(pos(rng), pos(rng), pos(rng)), random_direction(rng, i % 5 == 0)};
        PrimHit a, b;
        bool ha = bvh.intersect(ray, &a), hb = brute.intersect(ray, &b);
        ASSERT_EQ(ha, hb) << "ray " << i;
        EXPECT_EQ(bvh.occluded(ray), hb);
        if (!ha) continue;
        ++hits;
        EXPECT_FLOAT_EQ(a.t, b.t);
        EXPECT_EQ(a.prim.kind, b.prim.kind);
        EXPECT_EQ(a.prim.index, b.prim.index);
        if (kind_of(a.prim) == PrimKind::Triangle) {
            EXPECT_EQ(a.instance, b.instance);
        }
    }
    EXPECT_GT(hits, 5000);
}

// Up to four trees are tested one after the other, without the top level (SPD's balls: the
// spheres and the floor polygon): the same hits as the scan, closest and any.
TEST(BvhAccel, FewTreesWithoutATopLevelMatchBruteForce) {
    std::mt19937 rng(4242);
    ShapeSet all = random_shapes(rng, 400);
    for (int trees = 1; trees <= 4; ++trees) {
        ShapeSet s;
        s.spheres = all.spheres;  // tree 1
        if (trees >= 2) {
            s.polygon_vertices = all.polygon_vertices;
            s.polygons = all.polygons;
        }
        if (trees >= 3) s.cones = all.cones;
        if (trees >= 4) {
            s.meshes.push_back(all.meshes[1]);
            s.add_instance(0);
        }
        s.planes = all.planes;  // unbounded: outside every tree
        BvhAccel bvh(s);
        LinearAccel brute(s);
        std::uniform_real_distribution<float> pos(-14, 14);
        for (int i = 0; i < 4000; ++i) {
            Ray ray{Point3f(pos(rng), pos(rng), pos(rng)), random_direction(rng, i % 5 == 0)};
            PrimHit a, b;
            bool ha = bvh.intersect(ray, &a), hb = brute.intersect(ray, &b);
            ASSERT_EQ(ha, hb) << trees << " trees, ray " << i;
            EXPECT_EQ(bvh.occluded(ray), hb);
            if (!ha) continue;
            EXPECT_EQ(a.t, b.t);
            EXPECT_EQ(a.prim.kind, b.prim.kind);
            EXPECT_EQ(a.prim.index, b.prim.index);
        }
    }
}

// Spheres hit at the same t: pairs mirrored in a plane x = a, rays in that plane. The two
// spheres of a pair give bit-identical t (mirrored arithmetic), so which wins is a tie, and ties
// go to the lower index whatever the tree: the BVH must give the linear scan's sphere, which
// tests spheres in index order. Indices are shuffled, so the tree meets pairs both ways round.
TEST(BvhAccel, SpheresHitAtTheSameTGoToTheLowerIndexAsInTheScan) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> pos(-20, 20), gap(0.2f, 0.9f), size(1.0f, 2.0f);
    struct Pair {
        float a, y, z, r;
    };
    std::vector<Pair> pairs;
    std::vector<Sphere> spheres;
    for (int i = 0; i < 300; ++i) {
        // Whole-number planes and centres: the mirrored centres are exact.
        Pair p{std::round(pos(rng)), std::round(pos(rng)), std::round(pos(rng)), size(rng)};
        float d = gap(rng) * p.r;
        pairs.push_back(p);
        spheres.push_back(Sphere{Point3f(p.a - d, p.y, p.z), p.r, 0, false});
        spheres.push_back(Sphere{Point3f(p.a + d, p.y, p.z), p.r, 0, false});
    }
    std::vector<uint32_t> order(spheres.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    ShapeSet s;
    for (uint32_t i : order) s.spheres.push_back(spheres[i]);
    BvhAccel bvh(s, 1);
    LinearAccel brute(s);
    int ties = 0;
    std::normal_distribution<float> g;
    for (const Pair& p : pairs) {
        for (int k = 0; k < 8; ++k) {
            // From outside the pair, in the plane x = a, towards the pair's axis.
            Vector3f d = normalize(Vector3f(0, g(rng), g(rng)));
            Point3f o = Point3f(p.a, p.y, p.z) - d * (3 * p.r) +
                        Vector3f(0, -d.z, d.y) * (0.3f * p.r * g(rng));
            Ray ray{o, d, 0, kInfinity, 0};
            PrimHit a, b;
            bool ha = bvh.intersect(ray, &a), hb = brute.intersect(ray, &b);
            ASSERT_EQ(ha, hb);
            if (!ha) continue;
            EXPECT_EQ(a.t, b.t);
            EXPECT_EQ(a.prim.index, b.prim.index) << "at t " << a.t;
            // A tie: the other sphere of the pair gives the same t.
            for (uint32_t j = 0; j < s.spheres.size(); ++j) {
                PrimHit h;
                h.t = kInfinity;
                if (j != b.prim.index && s.intersect(make_prim_ref(PrimKind::Sphere, j), ray, &h) &&
                    h.t == b.t)
                    ++ties;
            }
        }
    }
    EXPECT_GT(ties, 500);  // most of the rays that hit meet a tie
}

// Triangles hit at the same t: every triangle twice in one mesh (the same corners, as a mesh
// with a doubled face has them), at shuffled indices, so that the tree meets the two copies in
// either order, in one leaf or in two. Ties go to the lower index, as in the linear scan.
TEST_P(BvhSplitsTest, TrianglesHitAtTheSameTGoToTheLowerIndexAsInTheScan) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> pos(-10, 10), size(0.1f, 1.5f);
    std::vector<std::array<Point3f, 3>> tris;
    auto twice = [&](const std::array<Point3f, 3>& t) {
        tris.push_back(t);
        tris.push_back(t);
    };
    for (int i = 0; i < 3000; ++i) {
        Point3f c(pos(rng), pos(rng), pos(rng));
        twice({c, c + Vector3f(size(rng), size(rng), 0), c + Vector3f(0, size(rng), size(rng))});
    }
    // A few large ones, so that spatial splits cut some of the pairs' references apart.
    for (int i = 0; i < 20; ++i)
        twice({Point3f(pos(rng), pos(rng), pos(rng)), Point3f(pos(rng), pos(rng), pos(rng)),
               Point3f(pos(rng), pos(rng), pos(rng))});
    // Shuffled; copy[i] is the index of triangle i's copy.
    std::vector<uint32_t> order(tris.size()), copy(tris.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<uint32_t> at(tris.size());
    for (uint32_t i = 0; i < order.size(); ++i) at[order[i]] = i;
    for (uint32_t i = 0; i < order.size(); ++i) copy[i] = at[order[i] ^ 1];
    std::vector<std::array<Point3f, 3>> shuffled(tris.size());
    for (uint32_t i = 0; i < order.size(); ++i) shuffled[i] = tris[order[i]];
    tris = std::move(shuffled);
    TriangleMesh m;
    for (const auto& t : tris) {
        auto base = static_cast<uint32_t>(m.positions.size());
        m.positions.insert(m.positions.end(), t.begin(), t.end());
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
    ShapeSet shapes;
    shapes.add_mesh(std::move(m));
    BvhAccel bvh(shapes, 2, GetParam());
    LinearAccel brute(shapes);
    std::uniform_real_distribution<float> u(0, 1), origin(-14, 14);
    int hits = 0, ties = 0;
    for (int i = 0; i < 3000; ++i) {
        // Towards a point of one of the triangles.
        const auto& t = tris[rng() % tris.size()];
        float a = u(rng), b = u(rng) * (1 - a);
        Point3f o(origin(rng), origin(rng), origin(rng));
        Ray ray{o, normalize(t[0] + (t[1] - t[0]) * a + (t[2] - t[0]) * b - o)};
        PrimHit x, y;
        bool hx = bvh.intersect(ray, &x), hy = brute.intersect(ray, &y);
        ASSERT_EQ(hx, hy) << "ray " << i;
        if (!hx) continue;
        ++hits;
        EXPECT_EQ(x.t, y.t);
        EXPECT_EQ(x.prim.index, y.prim.index) << "ray " << i << " at t " << x.t;
        // A tie: the other copy gives the same t.
        const auto& c = tris[copy[y.prim.index]];
        float tc, b1, b2;
        ties += intersect_triangle(c[0], c[1], c[2], ray, kInfinity, &tc, &b1, &b2) && tc == y.t;
    }
    EXPECT_GT(hits, 2200);
    EXPECT_GT(ties, hits * 9 / 10);  // nearly every hit is a tie (a closer triangle aside)
}

// An n x n grid of quads over [-1, 1]^2, two triangles each, at z = height(x, y); vertex
// (i, j) is positions[j * (n + 1) + i].
template <typename Height>
TriangleMesh grid_mesh(int n, Height height) {
    TriangleMesh grid;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            float x = -1 + 2.0f * i / n, y = -1 + 2.0f * j / n;
            grid.positions.emplace_back(x, y, height(x, y));
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            grid.indices.insert(grid.indices.end(), {a, b, c, a, c, d});
        }
    return grid;
}

// A flat grid in the plane z = 0: every leaf's box is flat, so a ray enters it where it hits
// its triangles, and rays aimed at the grid's vertices and edges hit neighbours at the same t or
// an ulp apart. The scan's answer (the closest t, the lower index at a tie) whatever the tree.
// Before the traversal's pop took the box test's slack, 505 of 6,627 of these rays got another
// triangle.
TEST_P(BvhSplitsTest, TrianglesInAnAxisPlaneGiveTheScansHits) {
    const int n = 48;
    TriangleMesh grid = grid_mesh(n, [](float, float) { return 0.0f; });
    ShapeSet shapes;
    shapes.add_mesh(grid);
    BvhAccel bvh(shapes, 0, GetParam());
    LinearAccel brute(shapes);
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> spread(-3, 3), height(0.5f, 4);
    int rays = 0, wrong = 0;
    for (int j = 1; j < n; ++j)
        for (int i = 1; i < n; ++i) {
            const Point3f& v = grid.positions[j * (n + 1) + i];
            const Point3f& w = grid.positions[j * (n + 1) + i + 1];
            const Point3f& up = grid.positions[(j + 1) * (n + 1) + i];
            for (const Point3f& target :
                 {v, Point3f(0.5f * (v.x + w.x), v.y, 0), Point3f(v.x, 0.5f * (v.y + up.y), 0)}) {
                Point3f o(spread(rng), spread(rng), height(rng));
                Ray ray{o, normalize(target - o)};
                PrimHit x, y;
                bool hx = bvh.intersect(ray, &x), hy = brute.intersect(ray, &y);
                ++rays;
                wrong += hx != hy || (hx && (x.t != y.t || x.prim.index != y.prim.index));
            }
        }
    EXPECT_EQ(wrong, 0) << "of " << rays << " rays";
}

// Copies of one mesh placed as it is: every hit is a tie between the copies, which the scan
// gives to the first instance. So must the BVH, whether it tests the few trees one after the
// other or through its top level, whose order of trees follows the ray (before the tie rule
// between trees, every hit of six copies went to another instance than the scan's).
TEST(BvhAccel, MeshCopiesHitAtTheSameTGoToTheFirstInstanceAsInTheScan) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1, 1);
    TriangleMesh mesh;
    for (uint32_t t = 0; t < 200; ++t) {
        Point3f c(4 * u(rng), 4 * u(rng), 4 * u(rng));
        mesh.positions.insert(mesh.positions.end(), {c, c + Vector3f(u(rng), u(rng), 0.2f),
                                                     c + Vector3f(0.1f, u(rng), u(rng))});
        mesh.indices.insert(mesh.indices.end(), {3 * t, 3 * t + 1, 3 * t + 2});
    }
    for (int copies : {2, 3, 6, 9}) {
        ShapeSet shapes;
        const uint32_t first = shapes.add_mesh(mesh);
        for (int k = 1; k < copies; ++k) shapes.add_instance(first);
        // A sphere and a disk too, so that other trees come between the copies.
        shapes.spheres.push_back(Sphere{Point3f(0, 0, 0), 0.5f, 0, false});
        Disk disk;
        ASSERT_TRUE(make_disk(Point3f(2, 2, 2), Normal3f(0, 0, 1), 0.5f, 0.0f, 0, &disk));
        shapes.disks.push_back(disk);
        BvhAccel bvh(shapes);
        LinearAccel brute(shapes);
        int hits = 0, wrong = 0;
        for (int i = 0; i < 5000; ++i) {
            Ray ray{Point3f(8 * u(rng), 8 * u(rng), 8 * u(rng)),
                    normalize(Vector3f(u(rng), u(rng), u(rng)))};
            PrimHit a, b;
            bool ha = bvh.intersect(ray, &a), hb = brute.intersect(ray, &b);
            ASSERT_EQ(ha, hb) << copies << " copies, ray " << i;
            if (!ha) continue;
            ++hits;
            wrong += a.t != b.t || a.prim.index != b.prim.index ||
                     kind_of(a.prim) != kind_of(b.prim) ||
                     (kind_of(a.prim) == PrimKind::Triangle && a.instance != b.instance);
        }
        EXPECT_GT(hits, 200) << copies << " copies";
        EXPECT_EQ(wrong, 0) << "of " << hits << " hits, " << copies << " copies";
    }
}

TEST(BvhAccel, RespectsTheRayInterval) {
    std::mt19937 rng(7);
    ShapeSet shapes = random_shapes(rng, 200);
    BvhAccel bvh(shapes);
    LinearAccel brute(shapes);
    std::uniform_real_distribution<float> pos(-12, 12), len(0.1f, 8);
    for (int i = 0; i < 5000; ++i) {
        Ray ray{Point3f(pos(rng), pos(rng), pos(rng)), random_direction(rng, false), 0, len(rng)};
        PrimHit a, b;
        ASSERT_EQ(bvh.intersect(ray, &a), brute.intersect(ray, &b));
        EXPECT_EQ(bvh.occluded(ray), brute.occluded(ray));
    }
}

TEST_P(BvhSplitsTest, NoRayFallsThroughASharedEdgeOfAMesh) {
    // A 64 x 64 grid of quads, two triangles each, bent into a bowl so that edges are not
    // axis-aligned; rays aimed exactly at vertices and edge midpoints must all hit.
    const int n = 64;
    TriangleMesh grid = grid_mesh(n, [](float x, float y) { return 0.3f * (x * x + y * y); });
    ShapeSet shapes;
    shapes.add_mesh(grid);
    BvhAccel bvh(shapes, 0, GetParam());
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> spread(-3, 3);
    int misses = 0, rays = 0;
    for (int j = 1; j < n; ++j)
        for (int i = 1; i < n; ++i) {
            const Point3f& v = grid.positions[j * (n + 1) + i];
            const Point3f& w = grid.positions[j * (n + 1) + i + 1];
            Point3f mid(0.5f * (v.x + w.x), 0.5f * (v.y + w.y), 0.5f * (v.z + w.z));
            for (const Point3f& target : {v, mid}) {
                Point3f o(spread(rng), spread(rng), 5);
                Ray ray{o, normalize(target - o)};
                PrimHit hit;
                misses += !bvh.intersect(ray, &hit);
                misses += !bvh.occluded(ray);
                ++rays;
            }
        }
    EXPECT_EQ(misses, 0) << "of " << rays << " rays";
}

// Small triangles with large ones across them (a room's walls around its furniture): the case
// spatial splits are for. They must split references there, and still find exactly the hits
// of the scan, on one thread or two (the tree must not depend on the threads either).
TEST(BvhAccel, SpatialSplitsOfLargeTrianglesMatchBruteForce) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> pos(-10, 10), small(0.02f, 0.3f);
    TriangleMesh m;
    auto add = [&m](const Point3f& a, const Point3f& b, const Point3f& c) {
        auto base = static_cast<uint32_t>(m.positions.size());
        m.positions.insert(m.positions.end(), {a, b, c});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    };
    for (int i = 0; i < 20000; ++i) {  // over the 16384 that a second thread takes on
        Point3f c(pos(rng), pos(rng), pos(rng));
        add(c, c + Vector3f(small(rng), small(rng), 0), c + Vector3f(0, small(rng), small(rng)));
    }
    for (int i = 0; i < 40; ++i)
        add(Point3f(pos(rng), pos(rng), pos(rng)), Point3f(pos(rng), pos(rng), pos(rng)),
            Point3f(pos(rng), pos(rng), pos(rng)));
    EXPECT_TRUE(has_large_triangles(m));  // so the default build splits space here
    ShapeSet shapes;
    shapes.add_mesh(m);
    BvhAccel object(shapes, 2, BvhSplits::Object), spatial(shapes, 2, BvhSplits::Spatial);
    BvhAccel automatic(shapes, 2);
    EXPECT_EQ(automatic.triangle_references(), spatial.triangle_references());
    BvhAccel spatial_one_thread(shapes, 1, BvhSplits::Spatial);
    EXPECT_EQ(object.triangle_references(), m.triangle_count());
    EXPECT_GT(spatial.triangle_references(), m.triangle_count() + m.triangle_count() / 100);
    // The budget: a quarter more, give or take the binning's rounding at bin edges.
    EXPECT_LE(spatial.triangle_references(), m.triangle_count() * 13 / 10);
    EXPECT_EQ(spatial_one_thread.triangle_references(), spatial.triangle_references());
    EXPECT_EQ(spatial_one_thread.node_count(), spatial.node_count());
    LinearAccel brute(shapes);
    std::uniform_real_distribution<float> origin(-14, 14);
    int hits = 0;
    for (int i = 0; i < 6000; ++i) {
        Ray ray{Point3f(origin(rng), origin(rng), origin(rng)), random_direction(rng, i % 5 == 0)};
        PrimHit a, b, c;
        bool hb = brute.intersect(ray, &b);
        ASSERT_EQ(spatial.intersect(ray, &a), hb) << "ray " << i;
        ASSERT_EQ(spatial_one_thread.intersect(ray, &c), hb) << "ray " << i;
        EXPECT_EQ(spatial.occluded(ray), hb);
        if (!hb) continue;
        ++hits;
        EXPECT_EQ(a.t, b.t);
        EXPECT_EQ(a.prim.index, b.prim.index);
        EXPECT_EQ(c.t, b.t);
        EXPECT_EQ(c.prim.index, b.prim.index);
    }
    EXPECT_GT(hits, 1000);
}

// Shadow rays from a slowly moving point towards a light, as from neighbouring pixels: the
// cache must give exactly the scan's answers, be reused along runs of blocked rays, and be
// harmless when it is stale, forged or another accelerator's.
TEST(BvhAccel, ShadowCacheKeepsTheAnswersAndIsReused) {
    std::mt19937 rng(2024);
    ShapeSet shapes = random_shapes(rng, 400);
    BvhAccel bvh(shapes), other(shapes);
    LinearAccel brute(shapes);
    std::uniform_real_distribution<float> pos(-12, 12), step(-0.05f, 0.05f);
    const Point3f light(0, 30, 0);
    ShadowCache cache;
    int blocked = 0, reused = 0;
    for (int walk = 0; walk < 40; ++walk) {
        Point3f p(pos(rng), pos(rng), pos(rng));
        for (int i = 0; i < 200; ++i) {
            p = p + Vector3f(step(rng), step(rng), step(rng));
            Vector3f d = light - p;
            float len = length(d);
            Ray ray{p, d / len, 0, len};
            ShadowCache before = cache;
            bool expected = brute.occluded(ray);
            ASSERT_EQ(bvh.occluded_cached(ray, &cache), expected) << walk << " " << i;
            if (expected) {
                ++blocked;
                EXPECT_EQ(cache.owner, &bvh);
                reused += before.owner == &bvh && before.tree == cache.tree &&
                          before.offset == cache.offset;
            }
            // Another accelerator's cache is ignored, and a forged one reads nothing out of range.
            ShadowCache foreign = cache;
            EXPECT_EQ(other.occluded_cached(ray, &foreign), expected);
            ShadowCache forged{&bvh, uint32_t(rng() % 8) + 0xFFFFFFF8u, 0xFFFFFF00u, 15};
            EXPECT_EQ(bvh.occluded_cached(ray, &forged), expected);
            forged = ShadowCache{&bvh, uint32_t(rng() % 16), 0, 15};
            EXPECT_EQ(bvh.occluded_cached(ray, &forged), expected);
        }
    }
    EXPECT_GT(blocked, 1000);
    EXPECT_GT(reused, blocked / 2);
}

TEST(BvhAccel, LargeTrianglesAreThoseWithMoreThanTheirShareOfArea) {
    // A grid of 20,000 equal triangles: the largest thousandth hold a thousandth of the area.
    TriangleMesh grid;
    for (int j = 0; j <= 100; ++j)
        for (int i = 0; i <= 100; ++i)
            grid.positions.emplace_back(float(i), float(j), 0.1f * float(i % 3));
    for (uint32_t j = 0; j < 100; ++j)
        for (uint32_t i = 0; i < 100; ++i) {
            uint32_t a = j * 101 + i, b = a + 1, c = a + 102, d = a + 101;
            grid.indices.insert(grid.indices.end(), {a, b, c, a, c, d});
        }
    EXPECT_FALSE(has_large_triangles(grid));
    // Twenty triangles across the whole grid: the largest twenty hold far more than 5%.
    TriangleMesh walls = grid;
    for (int k = 0; k < 20; ++k) {
        auto base = static_cast<uint32_t>(walls.positions.size());
        walls.positions.insert(walls.positions.end(),
                               {{0, 0, float(k)}, {100, 0, float(k)}, {0, 100, 5.0f}});
        walls.indices.insert(walls.indices.end(), {base, base + 1, base + 2});
    }
    EXPECT_TRUE(has_large_triangles(walls));
    EXPECT_FALSE(has_large_triangles(TriangleMesh{}));
}

TEST(BvhAccel, EmptySceneHasNoHits) {
    ShapeSet empty;
    BvhAccel bvh(empty);
    PrimHit hit;
    Ray ray{Point3f(0, 0, 0), Vector3f(0, 0, 1)};
    EXPECT_FALSE(bvh.intersect(ray, &hit));
    EXPECT_FALSE(bvh.occluded(ray));
}

TEST(BvhAccel, ManyCoincidentShapesBuildAndTrace) {
    // Identical centroids defeat the SAH binning; the build must still terminate and work.
    ShapeSet s;
    for (int i = 0; i < 1000; ++i) s.spheres.push_back(Sphere{Point3f(0, 0, 0), 1.0f + i * 1e-3f, 0, false});
    BvhAccel bvh(s);
    LinearAccel brute(s);
    PrimHit a, b;
    Ray ray{Point3f(0, 0, -5), Vector3f(0, 0, 1)};
    ASSERT_TRUE(bvh.intersect(ray, &a));
    ASSERT_TRUE(brute.intersect(ray, &b));
    EXPECT_EQ(a.prim.index, b.prim.index);
    EXPECT_EQ(a.prim.index, 999u);
}

}  // namespace
}  // namespace lucent
