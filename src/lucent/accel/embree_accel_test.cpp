// SPDX-License-Identifier: MIT
// Embree, the reference backend, and Lucent's BVH agree on hits and on whole images.
#include "lucent/accel/embree_accel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "lucent/accel/bvh_accel.h"
#include "lucent/app/compare.h"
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

}  // namespace
}  // namespace lucent
