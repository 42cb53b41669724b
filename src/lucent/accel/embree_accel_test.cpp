// SPDX-License-Identifier: MIT
// Embree, the reference backend, and Lucent's BVH agree on hits and on whole images.
#include "lucent/accel/embree_accel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "lucent/accel/bvh_accel.h"
#include "lucent/app/compare.h"
#include "lucent/core/math.h"
#include "lucent/io/mesh_reader.h"
#include "lucent/io/nff_reader.h"
#include "lucent/io/yaml_reader.h"
#include "test_scenes.h"

namespace lucent {
namespace {

std::string repo_path(const std::string& rel) {
    return std::string(LUCENT_SOURCE_DIR) + "/" + rel;
}

TEST(EmbreeAccel, SameClosestHitsAsTheBvhOnAMesh) {
    std::string path = repo_path("scenes/meshes/bunny-npm-lowres.obj");
    ShapeSet shapes;
    shapes.add_mesh(read_mesh(path));
    shapes.spheres.push_back(Sphere{Point3f(0, 0, 0), 2, 0, false});
    Bounds3f b = shapes.meshes[0].bounds();
    // A few disks through the mesh's box, one a ring: user geometry in Embree.
    float r = 0.2f * length(b.diagonal());
    for (int i = 0; i < 6; ++i) {
        Disk d;
        Point3f c = b.min + b.diagonal() * (0.15f * (i + 1));
        EXPECT_TRUE(make_disk(c, Normal3f(float(i % 3 == 0), 1, float(i % 2)), r,
                              i == 4 ? 0.5f * r : 0.0f, 0, &d));
        shapes.disks.push_back(d);
    }
    BvhAccel bvh(shapes);
    EmbreeAccel embree(shapes);
    std::mt19937 rng(12111);
    std::normal_distribution<float> g;
    std::uniform_real_distribution<float> u(0, 1);
    int agree = 0, hits = 0, n = 20000;
    for (int i = 0; i < n; ++i) {
        Point3f target(b.min.x + u(rng) * (b.max.x - b.min.x), b.min.y + u(rng) * (b.max.y - b.min.y),
                       b.min.z + u(rng) * (b.max.z - b.min.z));
        Vector3f d = normalize(Vector3f(g(rng), g(rng), g(rng)));
        Ray ray{target - d * 30.0f, d};
        PrimHit a, e;
        bool ha = bvh.intersect(ray, &a), he = embree.intersect(ray, &e);
        EXPECT_EQ(bvh.occluded(ray), ha);
        EXPECT_EQ(embree.occluded(ray), he);
        if (ha != he) continue;  // counted as disagreement below
        if (!ha) {
            ++agree;
            continue;
        }
        ++hits;
        // Embree's triangle test is not Lucent's watertight one: t agrees to rounding.
        if (std::fabs(a.t - e.t) <= 1e-4f * a.t && a.prim.kind == e.prim.kind) ++agree;
    }
    EXPECT_GT(hits, n / 4);
    EXPECT_GE(agree, n - n / 1000) << "rays on which the two disagree: " << n - agree;
}

TEST(EmbreeAccel, RendersTheSameImagesAsTheBvh) {
    std::vector<SceneDesc> scenes;
    scenes.push_back(read_yaml_scene(std::string(LUCENT_SOURCE_DIR) + "/scenes/whitted.yaml"));
    for (const char* name : {"scenes/spd/balls-s2.nff", "scenes/spd/teapot-s2.nff", "scenes/spd/mount-s2.nff",
                             "scenes/spd/extra/jacks-s1.nff"})
        scenes.push_back(read_nff(repo_path(name)));
    for (SceneDesc& d : scenes) {
        d.camera.width = 128;
        d.camera.height = 96;
        Film a = testing::render(d, 2, nullptr, AccelKind::Bvh);
        Film e = testing::render(d, 2, nullptr, AccelKind::Embree);
        int differ = 0;
        for (size_t i = 0; i < a.pixels().size(); ++i)
            differ += std::fabs(a.pixels()[i].r - e.pixels()[i].r) > 1e-3f;
        EXPECT_LT(compare_images(a, e).rmse, 0.01) << d.source;  // what `lucent compare` says
        EXPECT_LE(differ, int(a.pixels().size() / 200)) << d.source;
    }
}

// A closed mesh seen from inside, each ray aimed at a vertex or a point of an edge, where two or
// more triangles meet: a watertight test hits something for every ray, and Lucent's does.
// Embree with RTC_SCENE_FLAG_ROBUST (what lucent-bench --embree-robust measures against) does on
// edges, and misses a few vertices; with its default flags it misses thousands of these rays.
TEST(EmbreeAccel, RobustModeIsWatertightOnAClosedMesh) {
    // A jittered latitude-longitude sphere: vertices shared, edges in no axis plane.
    const int rings = 24, segments = 40;
    TriangleMesh mesh;
    std::mt19937 rng(2211);
    std::uniform_real_distribution<float> jitter(0.9f, 1.1f);
    mesh.positions.push_back(Point3f(0.1f, 0.2f, 3.0f));
    for (int i = 1; i < rings; ++i) {
        float theta = kPi * float(i) / float(rings);
        for (int j = 0; j < segments; ++j) {
            float phi = 2 * kPi * (float(j) + 0.37f * float(i % 3)) / float(segments);
            float r = 3.0f * jitter(rng);
            float sin_theta = std::sin(theta);
            mesh.positions.push_back(Point3f(r * sin_theta * std::cos(phi),
                                             r * sin_theta * std::sin(phi), r * std::cos(theta)));
        }
    }
    mesh.positions.push_back(Point3f(-0.2f, 0.1f, -3.0f));
    auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * segments + (j % segments)); };
    auto tri = [&](uint32_t a, uint32_t b, uint32_t c) {
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    const uint32_t south = uint32_t(mesh.positions.size() - 1);
    for (int j = 0; j < segments; ++j) {
        tri(0, ring(1, j), ring(1, j + 1));
        for (int i = 1; i + 1 < rings; ++i) {
            tri(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
            tri(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
        }
        tri(south, ring(rings - 1, j + 1), ring(rings - 1, j));
    }
    ShapeSet shapes;
    shapes.add_mesh(std::move(mesh));
    const TriangleMesh& m = shapes.meshes[0];
    BvhAccel bvh(shapes);
    EmbreeAccel robust(shapes, 1, true), fast(shapes, 1, false);
    std::uniform_real_distribution<float> u(-0.5f, 0.5f);
    int rays = 0, bvh_missed = 0, fast_missed = 0;
    int robust_missed[2] = {0, 0};  // [at a vertex, on an edge]
    for (int origin = 0; origin < 8; ++origin) {
        Point3f o(u(rng), u(rng), u(rng));
        for (size_t t = 0; t < m.triangle_count(); ++t)
            for (int k = 0; k < 3; ++k) {
                const Point3f& a = m.vertex(t, k);
                const Point3f& b = m.vertex(t, (k + 1) % 3);
                for (float s : {0.0f, 0.25f, 0.5f, 0.8125f}) {
                    Ray ray{o, normalize((a + (b - a) * s) - o)};
                    PrimHit h;
                    ++rays;
                    bvh_missed += !bvh.intersect(ray, &h);
                    robust_missed[s > 0] += !robust.intersect(ray, &h);
                    fast_missed += !fast.intersect(ray, &h);
                }
            }
    }
    EXPECT_EQ(bvh_missed, 0) << "of " << rays;
    EXPECT_EQ(robust_missed[1], 0) << "of " << 3 * rays / 4 << " rays through edges";
    EXPECT_LE(robust_missed[0], rays / 4 / 1000) << "of " << rays / 4 << " rays through vertices";
    std::printf("Embree, robust: %d of %d rays through vertices missed; default flags: %d of %d "
                "rays through edges and vertices\n", robust_missed[0], rays / 4, fast_missed, rays);
}

}  // namespace
}  // namespace lucent
