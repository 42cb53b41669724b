// SPDX-License-Identifier: MIT
// The debug images against values worked out by hand: distances to a plane, sphere normals,
// colours and textures, ids, ray-tree counts of facing mirrors, BVH node counts and acne.
#include "lucent/render/aov.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "lucent/geometry/offset.h"
#include "lucent/scene/scene.h"
#include "test_helpers.h"
#include "test_scenes.h"

namespace lucent {
namespace {

using testing::flat_material;
using testing::polygon_shape;
using testing::sphere_shape;

// Camera at the origin looking down -z with a 60 degree field of view.
SceneDesc empty_scene(int width, int height) {
    SceneDesc d;
    d.source = "test";
    d.camera.from = Point3f(0, 0, 0);
    d.camera.at = Point3f(0, 0, -1);
    d.camera.up = Vector3f(0, 1, 0);
    d.camera.fov = 60;
    d.camera.width = width;
    d.camera.height = height;
    return d;
}

ShapeDesc plane_shape(Normal3f normal, float offset, const std::string& material) {
    ShapeDesc s;
    s.kind = ShapeDesc::Kind::Plane;
    s.normal = normal;
    s.offset = offset;
    s.material = material;
    return s;
}

// The unit direction of the ray through the centre of pixel (x, y), from the pinhole model:
// tan(fov / 2) spans half the shorter side.
Vector3f pixel_direction(int x, int y, int width, int height, float fov) {
    float half = std::tan(fov * 0.5f * kPi / 180);
    float shorter = float(std::min(width, height));
    float sx = (2 * (x + 0.5f) / width - 1) * half * width / shorter;
    float sy = (1 - 2 * (y + 0.5f) / height) * half * height / shorter;
    return normalize(Vector3f(sx, sy, -1));
}

TEST(Aov, DepthOfAPlaneIsTheDistanceAlongEachRay) {
    SceneDesc d = empty_scene(12, 8);
    d.materials.push_back(flat_material("grey", Color(0.5f)));
    const float distance = 3;
    d.shapes.push_back(plane_shape(Normal3f(0, 0, 1), distance, "grey"));  // z = -3
    auto scene = build_scene(d);
    AovBuffer aovs = render_aovs(*scene, false, 2);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 12; ++x) {
            const AovPixel& p = aovs.at(x, y);
            ASSERT_TRUE(p.hit);
            // The plane is `distance` away along -z: t = distance / cos = distance / -d.z.
            float expected = distance / -pixel_direction(x, y, 12, 8, 60).z;
            EXPECT_NEAR(p.depth, expected, 1e-5f * expected) << x << ", " << y;
            EXPECT_FLOAT_EQ(aov_values(aovs, AovKind::Depth).at(x, y).g, p.depth);
        }
}

TEST(Aov, SphereNormalsPointAwayFromTheCentre) {
    SceneDesc d = empty_scene(16, 16);
    d.materials.push_back(flat_material("grey", Color(0.5f)));
    const Point3f centre(0.2f, -0.1f, -5);
    const float radius = 1.5f;
    d.shapes.push_back(sphere_shape(centre, radius, "grey"));
    auto scene = build_scene(d);
    AovBuffer aovs = render_aovs(*scene, false, 1);
    int hits = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const AovPixel& p = aovs.at(x, y);
            if (!p.hit) {
                EXPECT_EQ(p.normal.x, 0);
                continue;
            }
            ++hits;
            Point3f hit = Point3f(0, 0, 0) + pixel_direction(x, y, 16, 16, 60) * p.depth;
            Vector3f expected = (hit - centre) / radius;
            EXPECT_NEAR(p.normal.x, expected.x, 1e-4f);
            EXPECT_NEAR(p.normal.y, expected.y, 1e-4f);
            EXPECT_NEAR(p.normal.z, expected.z, 1e-4f);
        }
    EXPECT_GT(hits, 20);
    EXPECT_LT(hits, 256);
}

TEST(Aov, NormalsOfAPlaneSeenFromBehindFaceTheViewer) {
    SceneDesc d = empty_scene(4, 4);
    d.materials.push_back(flat_material("grey", Color(0.5f)));
    d.shapes.push_back(plane_shape(Normal3f(0, 0, -1), -2, "grey"));  // z = -2, facing away
    auto scene = build_scene(d);
    AovBuffer aovs = render_aovs(*scene, false, 1);
    for (const AovPixel& p : aovs.pixels) EXPECT_FLOAT_EQ(p.normal.z, 1);
}

TEST(Aov, AlbedoIsTheMaterialColourOrItsTexture) {
    SceneDesc d = empty_scene(16, 16);
    d.materials.push_back(flat_material("red", Color(0.8f, 0.1f, 0.2f)));
    MaterialDesc floor = flat_material("checker", Color(1));
    floor.texture = "cells";
    d.materials.push_back(floor);
    TextureDesc cells;
    cells.name = "cells";
    cells.even = Color(0.9f, 0.6f, 0.3f);
    cells.odd = Color(0.1f, 0.2f, 0.4f);
    cells.size = 0.25f;
    d.textures.push_back(cells);
    d.shapes.push_back(sphere_shape(Point3f(0, 0, -4), 0.8f, "red"));
    d.shapes.push_back(plane_shape(Normal3f(0, 0, 1), 6, "checker"));  // z = -6, behind
    auto scene = build_scene(d);
    AovBuffer aovs = render_aovs(*scene, false, 1);
    std::set<float> texture_reds;
    for (const AovPixel& p : aovs.pixels) {
        ASSERT_TRUE(p.hit);
        if (p.material == 0) {
            testing::expect_color(p.albedo, 0.8f, 0.1f, 0.2f);
        } else {
            bool even = p.albedo == cells.even, odd = p.albedo == cells.odd;
            EXPECT_TRUE(even || odd) << p.albedo.r << " " << p.albedo.g << " " << p.albedo.b;
            texture_reds.insert(p.albedo.r);
        }
    }
    EXPECT_EQ(texture_reds.size(), 2u);  // both cells show: the texture, not the colour
}

TEST(Aov, ObjectAndMaterialIdsTellTwoSpheresApart) {
    SceneDesc d = empty_scene(16, 8);
    d.materials.push_back(flat_material("a", Color(1, 0, 0)));
    d.materials.push_back(flat_material("b", Color(0, 1, 0)));
    d.shapes.push_back(sphere_shape(Point3f(-1.2f, 0, -4), 1, "a"));
    d.shapes.push_back(sphere_shape(Point3f(1.2f, 0, -4), 1, "b"));
    d.shapes.push_back(sphere_shape(Point3f(0, 10, -4), 1, "b"));  // out of view
    auto scene = build_scene(d);
    AovBuffer aovs = render_aovs(*scene, false, 1);
    const AovPixel& left = aovs.at(5, 4);
    const AovPixel& right = aovs.at(10, 4);
    ASSERT_TRUE(left.hit && right.hit);
    EXPECT_EQ(left.object, 0);  // the shapes' order in the scene
    EXPECT_EQ(right.object, 1);
    EXPECT_EQ(left.material, 0);
    EXPECT_EQ(right.material, 1);
    EXPECT_FALSE(aovs.at(0, 0).hit);
    EXPECT_EQ(aovs.at(0, 0).object, -1);
    EXPECT_EQ(aovs.at(0, 0).material, -1);
    // The preview gives each id its own colour and the background black.
    Film objects = aov_preview(aovs, AovKind::Object);
    EXPECT_FALSE(objects.at(5, 4) == objects.at(10, 4));
    EXPECT_TRUE(objects.at(0, 0) == Color(0));
    EXPECT_FLOAT_EQ(aov_values(aovs, AovKind::Object).at(0, 0).r, -1);
}

TEST(Aov, ObjectIdsWithoutShapeOriginsStayDistinct) {
    SceneDesc d = empty_scene(16, 8);
    d.materials.push_back(flat_material("a", Color(1, 0, 0)));
    d.shapes.push_back(sphere_shape(Point3f(-1.2f, 0, -4), 1, "a"));
    d.shapes.push_back(sphere_shape(Point3f(1.2f, 0, -4), 1, "a"));
    auto scene = build_scene(d);
    scene->origins = ShapeOrigins{};  // as a scene put together by hand
    SurfaceHit a, b;
    a.prim = make_prim_ref(PrimKind::Sphere, 0);
    b.prim = make_prim_ref(PrimKind::Sphere, 1);
    EXPECT_EQ(scene->shape_of(a), -1);
    EXPECT_NE(object_id(*scene, a), object_id(*scene, b));
    EXPECT_GE(object_id(*scene, a), 2);  // past the described shapes' ids
}

// Mirrors at z = 0 and z = 10 facing each other; the 1x1 camera at z = 5 looks at the first.
// With max depth 4 the eye ray bounces A, B, A, B: four hits, depth 4.
SceneDesc mirror_pair() {
    SceneDesc d = empty_scene(1, 1);
    d.camera.from = Point3f(0, 0, 5);
    d.camera.at = Point3f(0, 0, 0);
    d.settings.max_depth = 4;
    MaterialDesc mirror = flat_material("mirror", Color(1));
    mirror.ambient = 0;
    mirror.reflection = Color(1);
    d.materials.push_back(mirror);
    auto square = [&](float z) {
        return polygon_shape(
            {Point3f(-10, -10, z), Point3f(10, -10, z), Point3f(10, 10, z), Point3f(-10, 10, z)},
            "mirror");
    };
    d.shapes.push_back(square(0));
    d.shapes.push_back(square(10));
    return d;
}

TEST(Aov, MirrorPairCountsEveryBounce) {
    SceneDesc d = mirror_pair();
    auto scene = build_scene(d);
    AovPixel p = trace_aov_pixel(*scene, 0, 0, scene_size(*scene), false);
    EXPECT_EQ(p.hits, 4);
    EXPECT_EQ(p.ray_depth, 4);
    EXPECT_EQ(p.object, 0);
    EXPECT_FLOAT_EQ(p.depth, 5);
    EXPECT_FALSE(p.acne);
}

TEST(Aov, MirrorPairCountsBlockedShadowRays) {
    SceneDesc d = mirror_pair();
    // Behind mirror A: A's hits face away from it (no shadow ray), B's see it through A, which
    // blocks them: two more hits, at depths 2 and 4.
    LightDesc light;
    light.position = Point3f(1, 0, -5);
    d.lights.push_back(light);
    auto scene = build_scene(d);
    AovPixel p = trace_aov_pixel(*scene, 0, 0, scene_size(*scene), false);
    EXPECT_EQ(p.hits, 6);
    EXPECT_EQ(p.ray_depth, 4);
    // One level less: A, B, A.
    d.settings.max_depth = 3;
    scene = build_scene(d);
    p = trace_aov_pixel(*scene, 0, 0, scene_size(*scene), false);
    EXPECT_EQ(p.hits, 4);
    EXPECT_EQ(p.ray_depth, 3);
}

TEST(Aov, MissedEyeRayHasNoTree) {
    SceneDesc d = mirror_pair();
    d.shapes.clear();
    auto scene = build_scene(d);
    AovPixel p = trace_aov_pixel(*scene, 0, 0, scene_size(*scene), false);
    EXPECT_FALSE(p.hit);
    EXPECT_EQ(p.hits, 0);
    EXPECT_EQ(p.ray_depth, 0);
    EXPECT_EQ(p.depth, 0);
}

TEST(Aov, ReflectionIntoTheSkyStillReachesTheSecondLevel) {
    SceneDesc d = mirror_pair();
    d.shapes.pop_back();  // only mirror A: the reflected ray leaves the scene
    auto scene = build_scene(d);
    AovPixel p = trace_aov_pixel(*scene, 0, 0, scene_size(*scene), false);
    EXPECT_EQ(p.hits, 1);
    EXPECT_EQ(p.ray_depth, 2);
}

// A dense block of small triangles on the left half of the view, nothing on the right.
SceneDesc dense_mesh_scene() {
    SceneDesc d = empty_scene(16, 8);
    d.materials.push_back(flat_material("grey", Color(0.5f)));
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j)
            for (int k = 0; k < 3; ++k) {
                float x = -2.2f + i * 0.05f, y = -1 + j * 0.05f, z = -4 - k * 0.3f;
                ShapeDesc t;
                t.kind = ShapeDesc::Kind::Triangle;
                t.points = {Point3f(x, y, z), Point3f(x + 0.04f, y, z), Point3f(x, y + 0.04f, z)};
                t.material = "grey";
                d.shapes.push_back(t);
            }
    d.shapes.push_back(sphere_shape(Point3f(2, 0, -4), 0.3f, "grey"));  // a second instance
    return d;
}

TEST(Aov, BvhNodesGrowOverADenseMesh) {
    auto scene = build_scene(dense_mesh_scene());
    AovBuffer aovs = render_aovs(*scene, true, 2);
    double dense = 0, empty = 0;
    int dense_count = 0, empty_count = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            const AovPixel& p = aovs.at(x, y);
            if (p.hit) {
                EXPECT_GE(p.bvh_nodes, 1);
            }
            if (x >= 4 && x < 7 && y >= 3 && y < 5) {
                dense += p.bvh_nodes;
                ++dense_count;
            } else if (x >= 12 && (y < 2 || y >= 6)) {
                empty += p.bvh_nodes;
                ++empty_count;
            }
        }
    EXPECT_GT(dense / dense_count, 2 * std::max(1.0, empty / empty_count));
    EXPECT_FLOAT_EQ(aov_values(aovs, AovKind::BvhNodes).at(5, 4).r, float(aovs.at(5, 4).bvh_nodes));
    // Without counting, the field stays 0.
    EXPECT_EQ(render_aovs(*scene, false, 1).at(5, 4).bvh_nodes, 0);
}

TEST(Aov, BvhNodesNeedLucentsBvh) {
    auto scene = build_scene(dense_mesh_scene(), AccelKind::Linear);
    EXPECT_THROW(render_aovs(*scene, true, 1), std::invalid_argument);
    EXPECT_NO_THROW(render_aovs(*scene, false, 1));
}

TEST(Aov, SelfHitOfAConstructedSpawnIsFlagged) {
    SceneDesc d = empty_scene(1, 1);
    d.materials.push_back(flat_material("grey", Color(0.5f)));
    d.shapes.push_back(sphere_shape(Point3f(0, 0, -5), 1, "grey"));
    auto scene = build_scene(d);
    SurfaceHit hit;
    ASSERT_TRUE(scene->intersect(Ray{Point3f(0, 0, 0), Vector3f(0, 0, -1)}, &hit));
    EXPECT_NEAR(hit.t, 4, 1e-5f);
    float bound = acne_distance_bound(hit, scene_size(*scene));
    EXPECT_GE(bound, 8 * hit.p_error);

    // A spawn with no error bound, its origin a little under the surface as rounding can leave
    // it: the outgoing ray meets its own sphere again right away.
    SurfaceHit careless = hit;
    careless.p = hit.p - to_vector(hit.ng) * 1e-5f;
    careless.p_error = 0;
    SurfaceHit next;
    ASSERT_TRUE(scene->intersect(spawn_ray(careless, Vector3f(0, 0.6f, 0.8f)), &next));
    EXPECT_TRUE(is_self_hit(hit, next, bound));

    // The ray spawned as the renderer does leaves the sphere for good.
    EXPECT_FALSE(scene->intersect(spawn_ray(hit, Vector3f(0, 0.6f, 0.8f)), &next));

    // Through the sphere, the far side is a real second hit of the same sphere, 2 away.
    ASSERT_TRUE(scene->intersect(spawn_ray(hit, Vector3f(0, 0, -1)), &next));
    EXPECT_NEAR(next.t, 2, 1e-4f);
    EXPECT_FALSE(is_self_hit(hit, next, bound));

    // Another primitive close by is no self-hit either.
    SurfaceHit other = next;
    other.prim = make_prim_ref(PrimKind::Sphere, 1);
    other.t = 0;
    EXPECT_FALSE(is_self_hit(hit, other, bound));
}

TEST(Aov, SelfHitComparesMeshInstances) {
    SurfaceHit a, b;
    a.prim = b.prim = make_prim_ref(PrimKind::Triangle, 7);
    a.instance = 0;
    b.instance = 1;
    b.t = 0;
    EXPECT_FALSE(is_self_hit(a, b, 1));
    b.instance = 0;
    EXPECT_TRUE(is_self_hit(a, b, 1));
}

TEST(Aov, AnOrdinarySceneHasNoAcne) {
    SceneDesc d = dense_mesh_scene();
    d.camera.from = Point3f(0.5f, 1.5f, 1);
    d.camera.width = 48;
    d.camera.height = 32;
    MaterialDesc glass = flat_material("glass", Color(1));
    glass.transmission = Color(0.8f);
    glass.reflection = Color(0.2f);
    glass.ior = 1.5f;
    d.materials.push_back(glass);
    d.shapes.push_back(sphere_shape(Point3f(0.5f, 0, -3), 0.7f, "glass"));
    d.shapes.push_back(plane_shape(Normal3f(0, 1, 0), 1.2f, "grey"));  // y = -1.2
    LightDesc light;
    light.position = Point3f(3, 5, 2);
    d.lights.push_back(light);
    auto scene = build_scene(d);
    AovBuffer aovs = render_aovs(*scene, false, 2);
    int hits = 0;
    for (const AovPixel& p : aovs.pixels) {
        EXPECT_FALSE(p.acne);
        hits += p.hit;
    }
    EXPECT_GT(hits, 500);
    Film acne = aov_preview(aovs, AovKind::Acne);
    for (const Color& c : acne.pixels()) EXPECT_EQ(c.r, c.g);  // grey everywhere, no red
}

TEST(Aov, ParsesNamesAndCommaLists) {
    std::vector<AovKind> kinds = parse_aov_list({"depth,normal", "hits", "depth"});
    ASSERT_EQ(kinds.size(), 3u);
    EXPECT_EQ(kinds[0], AovKind::Depth);
    EXPECT_EQ(kinds[1], AovKind::Normal);
    EXPECT_EQ(kinds[2], AovKind::Hits);
    for (AovKind k : kAllAovKinds) {
        AovKind parsed;
        ASSERT_TRUE(parse_aov_kind(aov_name(k), &parsed));
        EXPECT_EQ(parsed, k);
    }
    EXPECT_THROW(parse_aov_list({"depth,nromal"}), std::invalid_argument);
    EXPECT_THROW(parse_aov_list({"depth,"}), std::invalid_argument);
}

TEST(Aov, PathsGoBesideTheImage) {
    EXPECT_EQ(aov_path("img.png", AovKind::Depth), "img.depth.png");
    EXPECT_EQ(aov_path("out/a.b.pfm", AovKind::RayDepth), "out/a.b.ray_depth.pfm");
    EXPECT_EQ(aov_path("/tmp/x.exr", AovKind::BvhNodes), "/tmp/x.bvh_nodes.exr");
}

TEST(Aov, HeatMapsCarryALegendStrip) {
    auto scene = build_scene(mirror_pair());
    AovBuffer aovs = render_aovs(*scene, true, 1);
    Film heat = aov_preview(aovs, AovKind::Hits);
    EXPECT_EQ(heat.width(), 1);
    EXPECT_GT(heat.height(), 1);  // the legend below the image
    Film normals = aov_preview(aovs, AovKind::Normal);
    EXPECT_EQ(normals.height(), 1);
}

}  // namespace
}  // namespace lucent
