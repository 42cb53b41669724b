// SPDX-License-Identifier: MIT
// Unit tests of the disk and annulus: construction, hand-worked hits, faces, uv and bounds.
#include "lucent/geometry/disk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lucent/geometry/offset.h"
#include "lucent/geometry/shape_set.h"

namespace lucent {
namespace {

Ray make_ray(Point3f o, Vector3f d) { return Ray{o, normalize(d)}; }

// Radius 2 about the origin, facing +z; with a hole of radius `inner`.
Disk flat_disk(float inner = 0) {
    Disk disk;
    EXPECT_TRUE(make_disk({0, 0, 0}, Normal3f(0, 0, 1), 2, inner, 0, &disk));
    return disk;
}

}  // namespace

TEST(Disk, MakeDiskValidatesItsInput) {
    Disk disk;
    EXPECT_FALSE(make_disk({0, 0, 0}, Normal3f(0, 0, 0), 1, 0, 0, &disk)) << "zero normal";
    EXPECT_FALSE(make_disk({0, 0, 0}, Normal3f(0, 0, 1), 0, 0, 0, &disk)) << "zero radius";
    EXPECT_FALSE(make_disk({0, 0, 0}, Normal3f(0, 0, 1), -1, 0, 0, &disk)) << "negative radius";
    EXPECT_FALSE(make_disk({0, 0, 0}, Normal3f(0, 0, 1), 1, -0.1f, 0, &disk)) << "negative hole";
    EXPECT_FALSE(make_disk({0, 0, 0}, Normal3f(0, 0, 1), 1, 1, 0, &disk)) << "hole as large";
    EXPECT_FALSE(make_disk({0, NAN, 0}, Normal3f(0, 0, 1), 1, 0, 0, &disk)) << "NaN centre";
    EXPECT_FALSE(make_disk({0, 0, 0}, Normal3f(0, 0, 1), INFINITY, 0, 0, &disk)) << "inf radius";
    ASSERT_TRUE(make_disk({1, 2, 3}, Normal3f(0, 3, 4), 2, 0.5f, 7, &disk));
    EXPECT_FLOAT_EQ(disk.normal.y, 0.6f);
    EXPECT_FLOAT_EQ(disk.normal.z, 0.8f);
    EXPECT_FLOAT_EQ(disk.radius, 2);
    EXPECT_FLOAT_EQ(disk.inner_radius, 0.5f);
    EXPECT_EQ(disk.material, 7);
    // u, v, normal: orthonormal and right-handed.
    Vector3f n = to_vector(disk.normal);
    EXPECT_NEAR(length(disk.u), 1, 1e-6f);
    EXPECT_NEAR(length(disk.v), 1, 1e-6f);
    EXPECT_NEAR(dot(disk.u, disk.v), 0, 1e-6f);
    EXPECT_NEAR(dot(disk.u, n), 0, 1e-6f);
    EXPECT_NEAR(dot(cross(disk.u, disk.v), n), 1, 1e-6f);
}

TEST(Disk, HitAtTheCentre) {
    Disk disk;
    ASSERT_TRUE(make_disk({1, 2, 3}, Normal3f(0, 0, 1), 2, 0, 4, &disk));
    Ray ray = make_ray({1, 2, 10}, {0, 0, -1});
    float t = 0;
    ASSERT_TRUE(intersect(disk, ray, kInfinity, &t));
    EXPECT_FLOAT_EQ(t, 7);
    SurfaceHit hit;
    surface(disk, ray, t, &hit);
    EXPECT_FLOAT_EQ(hit.p.x, 1);
    EXPECT_FLOAT_EQ(hit.p.y, 2);
    EXPECT_FLOAT_EQ(hit.p.z, 3);
    EXPECT_FLOAT_EQ(hit.ng.z, 1);
    EXPECT_FLOAT_EQ(hit.ns.z, 1);
    EXPECT_EQ(hit.material, 4);
    EXPECT_GT(hit.p_error, 0);
    EXPECT_LT(hit.p_error, 1e-4f);
}

TEST(Disk, HitJustInsideTheRimMissJustOutside) {
    Disk disk = flat_disk();
    float t = 0;
    EXPECT_TRUE(intersect(disk, make_ray({1.999f, 0, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_FALSE(intersect(disk, make_ray({2.001f, 0, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_TRUE(intersect(disk, make_ray({0, -1.999f, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_FALSE(intersect(disk, make_ray({1.42f, 1.42f, 5}, {0, 0, -1}), kInfinity, &t))
        << "radius 2.008 on the diagonal";
    // A tilted disk, rays along the normal at in-plane distances 0.999 r and 1.001 r.
    Disk tilted;
    ASSERT_TRUE(make_disk({3, -1, 2}, Normal3f(1, 2, -2), 1.5f, 0, 0, &tilted));
    Vector3f n = to_vector(tilted.normal), dir = normalize(tilted.u * 0.6f + tilted.v * 0.8f);
    for (float f : {0.999f, 1.001f}) {
        Point3f o = tilted.center + dir * (1.5f * f) + n * 4.0f;
        bool hit = intersect(tilted, Ray{o, -n}, kInfinity, &t);
        EXPECT_EQ(hit, f < 1) << f;
        if (hit) {
            EXPECT_NEAR(t, 4, 1e-5f);
        }
    }
}

TEST(Disk, AnnulusHoleLetsRaysThrough) {
    Disk ring = flat_disk(0.5f);
    float t = 0;
    EXPECT_FALSE(intersect(ring, make_ray({0, 0, 5}, {0, 0, -1}), kInfinity, &t)) << "centre";
    EXPECT_FALSE(intersect(ring, make_ray({0.499f, 0, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_TRUE(intersect(ring, make_ray({0.501f, 0, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_TRUE(intersect(ring, make_ray({0, 1.999f, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_FALSE(intersect(ring, make_ray({0, 2.001f, 5}, {0, 0, -1}), kInfinity, &t));
    // Through the hole, the shape behind is the closest hit.
    ShapeSet shapes;
    shapes.disks.push_back(ring);
    Disk behind;
    ASSERT_TRUE(make_disk({0, 0, -1}, Normal3f(0, 0, 1), 1, 0, 0, &behind));
    shapes.disks.push_back(behind);
    PrimHit hit;
    hit.t = kInfinity;
    Ray ray = make_ray({0.1f, 0, 5}, {0, 0, -1});
    EXPECT_FALSE(shapes.intersect(make_prim_ref(PrimKind::Disk, 0), ray, &hit));
    EXPECT_TRUE(shapes.intersect(make_prim_ref(PrimKind::Disk, 1), ray, &hit));
    EXPECT_FLOAT_EQ(hit.t, 6);
    EXPECT_EQ(hit.prim.index, 1u);
}

TEST(Disk, ParallelRayMisses) {
    Disk disk = flat_disk();
    float t = 0;
    EXPECT_FALSE(intersect(disk, make_ray({-5, 0, 1}, {1, 0, 0}), kInfinity, &t)) << "above";
    EXPECT_FALSE(intersect(disk, make_ray({-5, 0, 0}, {1, 0, 0}), kInfinity, &t)) << "in plane";
}

TEST(Disk, DiskBehindTheOriginMisses) {
    Disk disk = flat_disk();
    float t = 0;
    EXPECT_FALSE(intersect(disk, make_ray({0, 0, 5}, {0, 0, 1}), kInfinity, &t));
}

TEST(Disk, RayFromBehindHitsTheBackFace) {
    ShapeSet shapes;
    shapes.disks.push_back(flat_disk());
    PrimHit ph;
    Ray ray = make_ray({0.5f, 0.5f, -5}, {0, 0, 1});
    ph.t = kInfinity;
    ASSERT_TRUE(shapes.intersect(make_prim_ref(PrimKind::Disk, 0), ray, &ph));
    EXPECT_FLOAT_EQ(ph.t, 5);
    SurfaceHit hit = shapes.surface(ray, ph);
    EXPECT_FALSE(hit.front_face);
    EXPECT_FLOAT_EQ(hit.ng.z, 1) << "the normal keeps the disk's orientation";
    EXPECT_EQ(kind_of(hit.prim), PrimKind::Disk);
    Ray front = make_ray({0.5f, 0.5f, 5}, {0, 0, -1});
    ph.t = kInfinity;
    ASSERT_TRUE(shapes.intersect(make_prim_ref(PrimKind::Disk, 0), front, &ph));
    EXPECT_TRUE(shapes.surface(front, ph).front_face);
}

TEST(Disk, RespectsOpenIntervalTMinTMax) {
    Disk disk = flat_disk();
    Ray ray = make_ray({0, 0, 5}, {0, 0, -1});  // hits at t = 5
    float t = 0;
    EXPECT_FALSE(intersect(disk, ray, 5.0f, &t)) << "t_max is open";
    EXPECT_FALSE(intersect(disk, ray, 4.9f, &t));
    EXPECT_TRUE(intersect(disk, ray, 5.01f, &t));
    ray.t_min = 5;
    EXPECT_FALSE(intersect(disk, ray, kInfinity, &t)) << "t_min is open";
    ray.t_min = 4.99f;
    EXPECT_TRUE(intersect(disk, ray, kInfinity, &t));
}

TEST(Disk, UvIsTheRadiusFractionAndTheAngle) {
    Disk disk = flat_disk();  // u axis +x, v axis +y for a +z normal
    ASSERT_NEAR(disk.u.x, 1, 1e-6f);
    ASSERT_NEAR(disk.v.y, 1, 1e-6f);
    float u = -1, v = -1;
    disk_uv(disk, {1, 0, 0}, &u, &v);
    EXPECT_FLOAT_EQ(u, 0.5f);
    EXPECT_FLOAT_EQ(v, 0);
    disk_uv(disk, {0, 2, 0}, &u, &v);
    EXPECT_FLOAT_EQ(u, 1);
    EXPECT_FLOAT_EQ(v, 0.25f);
    disk_uv(disk, {-0.5f, 0, 0}, &u, &v);
    EXPECT_FLOAT_EQ(u, 0.25f);
    EXPECT_FLOAT_EQ(v, 0.5f);
    disk_uv(disk, {0, -1, 0}, &u, &v);
    EXPECT_FLOAT_EQ(v, 0.75f);
}

TEST(Disk, BoundsAreTightAroundATiltedDisk) {
    Disk disk;
    ASSERT_TRUE(make_disk({1, -2, 0.5f}, Normal3f(0.3f, -1, 2), 1.7f, 0.2f, 0, &disk));
    Bounds3f b = bounds(disk);
    Bounds3f rim;
    for (int i = 0; i < 3600; ++i) {
        float a = 2 * kPi * i / 3600;
        Point3f p = disk.center + (disk.u * std::cos(a) + disk.v * std::sin(a)) * disk.radius;
        rim.extend(p);
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(p[k], b.min[k] - 1e-5f);
            EXPECT_LE(p[k], b.max[k] + 1e-5f);
        }
    }
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(rim.min[k], b.min[k], 1e-3f);
        EXPECT_NEAR(rim.max[k], b.max[k], 1e-3f);
    }
}

TEST(Disk, SpawnedRayDoesNotRehitADistantDisk) {
    Disk disk;
    ASSERT_TRUE(make_disk({1000, -2000, 500}, Normal3f(1, 1, 1), 50, 0, 0, &disk));
    ShapeSet shapes;
    shapes.disks.push_back(disk);
    std::mt19937 rng(12111);
    std::normal_distribution<float> g;
    std::uniform_real_distribution<float> u(-30, 30);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        Point3f target = disk.center + disk.u * u(rng) + disk.v * u(rng);
        Vector3f d = normalize(Vector3f(g(rng), g(rng), g(rng)));
        Ray ray{target - d * 300.0f, d};
        PrimHit ph;
        ph.t = kInfinity;
        if (!shapes.intersect(make_prim_ref(PrimKind::Disk, 0), ray, &ph)) continue;
        ++hits;
        SurfaceHit hit = shapes.surface(ray, ph);
        // Reflected and continued rays, both sides of the surface.
        for (Vector3f w : {reflect(ray.d, hit.ng), ray.d}) {
            PrimHit again;
            again.t = kInfinity;
            EXPECT_FALSE(
                shapes.intersect(make_prim_ref(PrimKind::Disk, 0), spawn_ray(hit, w), &again));
        }
    }
    EXPECT_GT(hits, 1000);
}

TEST(Disk, ShapeSetCountsDisks) {
    ShapeSet shapes;
    shapes.disks.push_back(flat_disk());
    shapes.disks.push_back(flat_disk(1));
    EXPECT_EQ(shapes.size(), 2u);
}

}  // namespace lucent
