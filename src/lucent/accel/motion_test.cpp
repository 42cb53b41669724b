// SPDX-License-Identifier: MIT
// Motion blur geometry: moving spheres and mesh instances at a ray's time, in the BVH against
// brute force and Embree, and motion bounds that hold the object at every time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lucent/accel/bvh_accel.h"
#include "lucent/geometry/offset.h"
#if defined(LUCENT_WITH_EMBREE)
#include "lucent/accel/embree_accel.h"
#endif

namespace lucent {
namespace {

bool contains(const Bounds3f& b, const Point3f& p, float slack) {
    for (int k = 0; k < 3; ++k)
        if (p[k] < b.min[k] - slack || p[k] > b.max[k] + slack) return false;
    return true;
}

// A closed box mesh of 12 triangles, outward-facing, from lo to hi.
TriangleMesh box_mesh(const Point3f& lo, const Point3f& hi) {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    static const uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads)
        m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    return m;
}

// Static spheres, disks, polygons, cones and meshes, with moving spheres and moving mesh
// instances (translated, rotated, scaled) among them.
ShapeSet moving_shapes(std::mt19937& rng, int n) {
    std::uniform_real_distribution<float> pos(-8, 8), size(0.1f, 1.2f), step(-3, 3);
    std::normal_distribution<float> g;
    ShapeSet s;
    s.meshes.push_back(box_mesh({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}));
    TriangleMesh scattered;
    for (int i = 0; i < n; ++i) {
        Point3f c(pos(rng), pos(rng), pos(rng));
        switch (i % 6) {
            case 0:
                s.spheres.push_back(Sphere{c, size(rng), 0, false});
                break;
            case 1:
                s.moving_spheres.push_back(MovingSphere{
                    c, c + Vector3f(step(rng), step(rng), step(rng)), size(rng), 0, false});
                break;
            case 2: {
                Disk d;
                EXPECT_TRUE(make_disk(c, Normal3f(g(rng), g(rng), g(rng)), size(rng) + 0.2f,
                                      i % 12 == 2 ? 0.1f : 0.0f, 0, &d));
                s.disks.push_back(d);
                break;
            }
            case 3: {
                auto base = static_cast<uint32_t>(scattered.positions.size());
                for (int k = 0; k < 3; ++k)
                    scattered.positions.push_back(c + Vector3f(size(rng), size(rng), size(rng)));
                scattered.indices.insert(scattered.indices.end(), {base, base + 1, base + 2});
                break;
            }
            case 4: {
                auto first = static_cast<uint32_t>(s.polygon_vertices.size());
                float r = size(rng);
                s.polygon_vertices.insert(
                    s.polygon_vertices.end(),
                    {c, c + Vector3f(r, 0, 0), c + Vector3f(r, r, 0), c + Vector3f(0, r, 0)});
                Polygon p;
                EXPECT_TRUE(make_polygon(s.polygon_vertices, first, 4, 0, &p));
                s.polygons.push_back(p);
                break;
            }
            default: {
                Cone cone;
                EXPECT_TRUE(make_cone(c, size(rng), c + Vector3f(0, 0, 1), 0.2f, 0, false, &cone));
                s.cones.push_back(cone);
            }
        }
    }
    s.meshes.push_back(std::move(scattered));
    s.add_instance(1);  // static, identity
    Transform placed = Transform::translate({2, 1, -3}) * Transform::rotate(25, {1, 1, 0});
    s.add_instance(0, &placed);  // static, transformed
    // Moving: a slide, a quarter turn with a slide, a growth, and a whole moving copy of the
    // scattered triangles.
    s.add_moving_instance(0, Transform::translate({-6, 0, 0}), Transform::translate({6, 0.5f, 0}));
    s.add_moving_instance(0, Transform::translate({0, 4, 0}),
                          Transform::translate({1, 4, 2}) * Transform::rotate(90, {0, 1, 0.3f}));
    s.add_moving_instance(0, Transform::translate({0, -4, 2}) * Transform::scale(0.5f, 1, 1),
                          Transform::translate({0, -4, 2}) * Transform::scale(3, 2, 1.5f));
    // (Starting off the static copy's place, so that no two hits tie.)
    s.add_moving_instance(
        1, Transform::translate({0.3f, 0, 0}),
        Transform::translate({0.7f, -1.1f, 0.4f}) * Transform::rotate(15, {0, 0, 1}));
    s.planes.push_back(make_plane(0, 1, 0, 11, 0));
    return s;
}

Vector3f random_direction(std::mt19937& rng) {
    std::normal_distribution<float> g;
    return normalize(Vector3f(g(rng), g(rng), g(rng)));
}

}  // namespace

TEST(Motion, InterpolatedTransformIsTheEntrywiseLerpWithItsInverse) {
    Transform a = Transform::translate({0, 0, 0}), b = Transform::translate({2, -4, 8});
    Point3f p = interpolate(a, b, 0.25f)(Point3f(1, 1, 1));
    EXPECT_FLOAT_EQ(p.x, 1.5f);
    EXPECT_FLOAT_EQ(p.y, 0);
    EXPECT_FLOAT_EQ(p.z, 3);
    // Outside [0, 1] the ends hold.
    EXPECT_FLOAT_EQ(interpolate(a, b, -1)(Point3f(0, 0, 0)).x, 0);
    EXPECT_FLOAT_EQ(interpolate(a, b, 7)(Point3f(0, 0, 0)).x, 2);
    // Rotations follow the chord: halfway through a quarter turn, (1, 0, 0) is at (0.5, 0.5, 0).
    Point3f q = interpolate(Transform(), Transform::rotate(90, {0, 0, 1}), 0.5f)(Point3f(1, 0, 0));
    EXPECT_NEAR(q.x, 0.5f, 1e-6f);
    EXPECT_NEAR(q.y, 0.5f, 1e-6f);
    // The inverse undoes the matrix, for general affine ends.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-2, 2), t01(0, 1);
    for (int i = 0; i < 200; ++i) {
        Transform e0 = Transform::translate({u(rng), u(rng), u(rng)}) *
                       Transform::rotate(40 * u(rng), {u(rng), u(rng), 1}) *
                       Transform::scale(1.5f + u(rng) * 0.5f, 1, 1.2f);
        Transform e1 = Transform::translate({u(rng), u(rng), u(rng)}) *
                       Transform::rotate(20 * u(rng), {1, u(rng), u(rng)});
        Transform m = interpolate(e0, e1, t01(rng));
        Point3f x(u(rng), u(rng), u(rng));
        Point3f back = m.apply_inverse(m(x));
        EXPECT_NEAR(back.x, x.x, 1e-4f);
        EXPECT_NEAR(back.y, x.y, 1e-4f);
        EXPECT_NEAR(back.z, x.z, 1e-4f);
    }
}

TEST(Motion, MovingSphereHitsExactlyWhereAStaticSphereAtTheLerpedCentreWould) {
    MovingSphere moving{Point3f(0, 0, 0), Point3f(4, -2, 8), 1, 3, false};
    // Times whose lerped centres are exact in float: 4t, -2t, 8t.
    for (float time : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        Sphere fixed{Point3f(4 * time, -2 * time, 8 * time), 1, 3, false};
        std::mt19937 rng(static_cast<unsigned>(time * 100));
        std::uniform_real_distribution<float> u(-1.2f, 1.2f);
        int hits = 0;
        for (int i = 0; i < 500; ++i) {
            Point3f o = fixed.center + Vector3f(u(rng), u(rng), -6);
            Ray ray{o, normalize(fixed.center + Vector3f(u(rng), u(rng), 0) - o)};
            ray.time = time;
            float t_moving = 0, t_fixed = 0;
            bool hm = intersect(moving, ray, kInfinity, &t_moving);
            ASSERT_EQ(hm, intersect(fixed, ray, kInfinity, &t_fixed)) << time;
            if (!hm) continue;
            ++hits;
            EXPECT_EQ(t_moving, t_fixed);
        }
        EXPECT_GT(hits, 100);
    }
    // Before the shutter's start and after its end the sphere rests at its ends.
    Ray early{Point3f(0, 0, -5), Vector3f(0, 0, 1)};
    early.time = -3;
    float t = 0;
    ASSERT_TRUE(intersect(moving, early, kInfinity, &t));
    EXPECT_FLOAT_EQ(t, 4);
    Ray late{Point3f(4, -2, 0), Vector3f(0, 0, 1)};
    late.time = 2.5f;
    ASSERT_TRUE(intersect(moving, late, kInfinity, &t));
    EXPECT_FLOAT_EQ(t, 7);
    late.time = 0;
    EXPECT_FALSE(intersect(moving, late, kInfinity, &t));
}

TEST(Motion, SurfaceOfAMovingSphereIsAtTheRayTimeAndSpawnedRaysKeepIt) {
    ShapeSet shapes;
    shapes.moving_spheres.push_back(MovingSphere{Point3f(0, 0, 0), Point3f(0, 0, 4), 1, 2, false});
    Ray ray{Point3f(0, 0, 10), Vector3f(0, 0, -1)};
    ray.time = 0.5f;  // centre at z = 2, top at z = 3
    PrimHit ph;
    ph.t = kInfinity;
    ASSERT_TRUE(shapes.intersect(make_prim_ref(PrimKind::MovingSphere, 0), ray, &ph));
    EXPECT_FLOAT_EQ(ph.t, 7);
    SurfaceHit hit = shapes.surface(ray, ph);
    EXPECT_FLOAT_EQ(hit.p.z, 3);
    EXPECT_FLOAT_EQ(hit.ng.z, 1);
    EXPECT_EQ(hit.material, 2);
    EXPECT_TRUE(hit.front_face);
    EXPECT_EQ(hit.time, 0.5f);
    EXPECT_EQ(spawn_ray(hit, Vector3f(0, 0, 1)).time, 0.5f);
    EXPECT_EQ(spawn_ray_to(hit, Point3f(0, 5, 9)).time, 0.5f);
    EXPECT_EQ(shapes.size(), 1u);
}

TEST(Motion, MovingMeshSurfaceIsWhereTheMeshIsAtTheRayTime) {
    ShapeSet shapes;
    TriangleMesh quad;  // z = 0, [-1, 1]^2, facing +z
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    shapes.meshes.push_back(quad);
    // Rises from z = 0 to z = 4 while turning a third of a turn about x.
    Transform end = Transform::translate({0, 0, 4}) * Transform::rotate(60, {1, 0, 0});
    shapes.add_moving_instance(0, Transform(), end);
    BvhAccel bvh(shapes);
    LinearAccel brute(shapes);
    for (float time : {0.0f, 0.25f, 0.5f, 1.0f}) {
        Ray ray{Point3f(0.2f, 0.1f, 10), Vector3f(0, 0, -1)};
        ray.time = time;
        PrimHit a, b;
        ASSERT_TRUE(bvh.intersect(ray, &a)) << time;
        ASSERT_TRUE(brute.intersect(ray, &b)) << time;
        EXPECT_FLOAT_EQ(a.t, b.t);
        SurfaceHit hit = shapes.surface(ray, a);
        EXPECT_EQ(hit.time, time);
        // The interpolated placement: the plane through (0, 0, 4t) with the turned normal.
        Transform at = interpolate(Transform(), end, time);
        Normal3f n = normalize(at(Normal3f(0, 0, 1)));
        EXPECT_NEAR(dot(n, hit.p - Point3f(0, 0, 4 * time)), 0, 1e-5f) << time;
        EXPECT_NEAR(hit.ng.x, n.x, 1e-5f);
        EXPECT_NEAR(hit.ng.y, n.y, 1e-5f);
        EXPECT_NEAR(hit.ng.z, n.z, 1e-5f);
        EXPECT_NEAR(hit.p.x, 0.2f, 1e-5f);
        EXPECT_NEAR(hit.p.y, 0.1f, 1e-5f);
        EXPECT_NEAR(hit.t, 10 - hit.p.z, 1e-5f);
    }
    // At time 0 the quad lies at z = 0 exactly.
    Ray ray{Point3f(0.2f, 0.1f, 10), Vector3f(0, 0, -1)};
    PrimHit h;
    ASSERT_TRUE(bvh.intersect(ray, &h));
    EXPECT_FLOAT_EQ(h.t, 10);
}

TEST(Motion, BvhMatchesBruteForceAtRandomTimes) {
    std::mt19937 rng(12111);
    ShapeSet shapes = moving_shapes(rng, 360);
    BvhAccel bvh(shapes);
    LinearAccel brute(shapes);
    std::uniform_real_distribution<float> pos(-11, 11), time(-0.25f, 1.25f), len(0.5f, 12);
    int hits = 0, moving_hits = 0;
    for (int i = 0; i < 20000; ++i) {
        Ray ray{Point3f(pos(rng), pos(rng), pos(rng)), random_direction(rng)};
        ray.time = time(rng);  // a sixth of the rays outside [0, 1]: the ends hold there
        if (i % 7 == 0) ray.t_max = len(rng);
        PrimHit a, b;
        bool ha = bvh.intersect(ray, &a), hb = brute.intersect(ray, &b);
        ASSERT_EQ(ha, hb) << "ray " << i << " at time " << ray.time;
        EXPECT_EQ(bvh.occluded(ray), hb) << "ray " << i;
        if (!ha) continue;
        ++hits;
        EXPECT_FLOAT_EQ(a.t, b.t);
        EXPECT_EQ(a.prim.kind, b.prim.kind);
        EXPECT_EQ(a.prim.index, b.prim.index);
        if (kind_of(a.prim) == PrimKind::Triangle) {
            EXPECT_EQ(a.instance, b.instance);
            moving_hits += shapes.instances[a.instance].moving;
        }
        moving_hits += kind_of(a.prim) == PrimKind::MovingSphere;
    }
    EXPECT_GT(hits, 6000);
    EXPECT_GT(moving_hits, 1000);
}

TEST(Motion, MotionBoundsHoldTheObjectAtEveryTime) {
    std::mt19937 rng(99);
    ShapeSet shapes = moving_shapes(rng, 60);
    for (uint32_t i = 0; i < shapes.moving_spheres.size(); ++i) {
        Bounds3f b = shape_bounds(shapes, make_prim_ref(PrimKind::MovingSphere, i));
        for (int k = 0; k <= 40; ++k) {
            Sphere s = sphere_at(shapes.moving_spheres[i], k / 40.0f);
            Vector3f r(s.radius, s.radius, s.radius);
            EXPECT_TRUE(contains(b, s.center - r, 1e-5f) && contains(b, s.center + r, 1e-5f));
        }
    }
    int moving = 0;
    for (const MeshInstance& inst : shapes.instances) {
        if (!inst.moving) continue;
        ++moving;
        const TriangleMesh& mesh = shapes.meshes[inst.mesh];
        Bounds3f b = instance_bounds(inst, mesh.bounds());
        float slack = 1e-5f * (1 + max_abs(b.min) + max_abs(b.max));
        for (int k = 0; k <= 40; ++k) {
            Transform at = world_from_object_at(inst, k / 40.0f);
            for (const Point3f& p : mesh.positions) EXPECT_TRUE(contains(b, at(p), slack)) << k;
        }
    }
    EXPECT_EQ(moving, 4);
}

#if defined(LUCENT_WITH_EMBREE)
TEST(Motion, EmbreeAgreesWithTheBvhAtRandomTimes) {
    std::mt19937 rng(4242);
    ShapeSet shapes = moving_shapes(rng, 360);
    BvhAccel bvh(shapes);
    EmbreeAccel embree(shapes, 1);
    std::uniform_real_distribution<float> pos(-11, 11), time(-0.25f, 1.25f);
    int agree = 0, hits = 0, n = 20000;
    for (int i = 0; i < n; ++i) {
        Ray ray{Point3f(pos(rng), pos(rng), pos(rng)), random_direction(rng)};
        ray.time = time(rng);
        PrimHit a, e;
        bool ha = bvh.intersect(ray, &a), he = embree.intersect(ray, &e);
        EXPECT_EQ(embree.occluded(ray), he);
        if (ha != he) continue;  // counted as a disagreement
        if (!ha) {
            ++agree;
            continue;
        }
        ++hits;
        // Embree's triangle test and its inverse of the interpolated matrix are its own: t
        // agrees to rounding.
        if (std::fabs(a.t - e.t) <= 1e-4f * std::max(1.0f, a.t) && a.prim.kind == e.prim.kind)
            ++agree;
    }
    EXPECT_GT(hits, 6000);
    EXPECT_GE(agree, n - n / 1000) << "rays on which the two disagree: " << n - agree;
}
#endif

}  // namespace lucent
