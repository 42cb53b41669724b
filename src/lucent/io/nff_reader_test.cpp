// SPDX-License-Identifier: MIT
// Unit tests of the NFF reader: every command on good input, SPD's shading rules, and bad input
// that must fail with the right line and a message that says what is wrong.
#include "lucent/io/nff_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "lucent/io/image_io.h"
#include "lucent/scene/build_scene.h"
#include "test_helpers.h"

namespace lucent {
namespace {

// A complete view block on lines 1 to 7; the command under test starts on line 8.
const std::string kView =
    "v\n"
    "from 0 0 5\n"
    "at 0 0 0\n"
    "up 0 1 0\n"
    "angle 45\n"
    "hither 0.01\n"
    "resolution 8 8\n";

using testing::contains;
using testing::line_of;

// The Error that parsing `text` throws.
Error parse_error(const std::string& text) {
    return testing::error_from([&] { parse_nff(text, "t.nff"); }, text);
}

// The Error that building `text` throws (parsing itself must succeed).
Error build_error(const std::string& text) {
    SceneDesc desc = parse_nff(text, "t.nff");
    return testing::error_from([&] { build_scene(desc); }, text);
}

using testing::expect_color;
using testing::expect_point;

// The shapes a file describes, in its order, as ShapeDescs: desc.shapes with the spheres of the
// compact list put back in their places (polygons and patches stay in the list).
std::vector<ShapeDesc> shapes_of(const SceneDesc& d) {
    std::vector<ShapeDesc> out;
    size_t next = 0;
    for (const PolygonListDesc::Entry& e : d.polygons.entries) {
        if (!e.sphere) continue;
        while (next < e.shapes_before) out.push_back(d.shapes[next++]);
        ShapeDesc s;
        s.kind = ShapeDesc::Kind::Sphere;
        s.center = d.polygons.spheres[e.first].center;
        s.radius = d.polygons.spheres[e.first].radius;
        s.material = d.materials[e.material].name;
        s.loc = SourceLoc{d.source, e.line, 0};
        out.push_back(s);
    }
    while (next < d.shapes.size()) out.push_back(d.shapes[next++]);
    return out;
}

TEST(NffReader, ViewBlockSetsTheCamera) {
    SceneDesc d = parse_nff(
        "v\nfrom 2.1 1.3 1.7\nat 0.5 -0.25 0\nup 0 0 1\nangle 45\nhither 0.01\n"
        "resolution 640 480\n",
        "t.nff");
    expect_point(d.camera.from, 2.1f, 1.3f, 1.7f);
    expect_point(d.camera.at, 0.5f, -0.25f, 0);
    EXPECT_FLOAT_EQ(d.camera.up.x, 0);
    EXPECT_FLOAT_EQ(d.camera.up.y, 0);
    EXPECT_FLOAT_EQ(d.camera.up.z, 1);
    EXPECT_FLOAT_EQ(d.camera.fov, 45);
    EXPECT_FLOAT_EQ(d.camera.hither, 0.01f);
    EXPECT_EQ(d.camera.width, 640);
    EXPECT_EQ(d.camera.height, 480);
    EXPECT_EQ(d.camera.loc.line, 1);
    EXPECT_EQ(d.camera.loc.file, "t.nff");
    EXPECT_EQ(d.source, "t.nff");
}

TEST(NffReader, ViewBlockMayBeWrittenOnOneLine) {
    SceneDesc d =
        parse_nff("v from 1 2 3 at 4 5 6 up 0 0 1 angle 30 hither 0 resolution 16 9\n", "t.nff");
    expect_point(d.camera.from, 1, 2, 3);
    expect_point(d.camera.at, 4, 5, 6);
    EXPECT_FLOAT_EQ(d.camera.fov, 30);
    EXPECT_EQ(d.camera.width, 16);
    EXPECT_EQ(d.camera.height, 9);
}

TEST(NffReader, SettingsFollowSpdRules) {
    SceneDesc d = parse_nff(kView, "t.nff");
    EXPECT_EQ(d.settings.max_depth, 5);
    EXPECT_EQ(d.settings.min_weight, 0);
    EXPECT_TRUE(d.settings.spd_rules);
}

TEST(NffReader, BackgroundColour) {
    EXPECT_TRUE(parse_nff(kView, "t.nff").background.is_black());
    // SPD writes 'b' before 'v'.
    SceneDesc d = parse_nff("b 0.078 0.361 0.753\n" + kView, "t.nff", NffColors::Linear);
    expect_color(d.background, 0.078f, 0.361f, 0.753f);
}

// SPD's published pictures show this background as the pixel (20, 92, 192): read as display
// values, the colour comes out of an 8-bit sRGB image as the file wrote it.
TEST(NffReader, ColoursAreDisplayValuesDecodedFromSrgb) {
    SceneDesc d = parse_nff("b 0.078 0.361 0.753\n" + kView + "f 0.5 0.2 1 0.6 0.3 20 0 1.5\n",
                            "t.nff");
    auto byte = [](float linear) { return std::lround(linear_to_srgb(linear) * 255); };
    EXPECT_EQ(byte(d.background.r), 20);
    EXPECT_EQ(byte(d.background.g), 92);
    EXPECT_EQ(byte(d.background.b), 192);
    // IEC 61966-2-1: ((0.5 + 0.055) / 1.055)^2.4 = 0.21404, and 0.2 -> 0.033105; 1 stays 1.
    const MaterialDesc& m = d.materials[0];
    EXPECT_NEAR(m.color.r, 0.21404f, 1e-5f);
    EXPECT_NEAR(m.color.g, 0.033105f, 1e-5f);
    EXPECT_FLOAT_EQ(m.color.b, 1.0f);
    // The weights are not colours: they stay as written.
    EXPECT_FLOAT_EQ(m.diffuse, 0.6f);
    expect_color(m.specular, 0.3f, 0.3f, 0.3f);
}

TEST(NffReader, ColouredLightKeepsItsColour) {
    SceneDesc d = parse_nff(kView + "l 1 2 3 0.5 0.25 1\n", "t.nff");
    ASSERT_EQ(d.lights.size(), 1u);
    EXPECT_EQ(d.lights[0].kind, LightDesc::Kind::Point);
    expect_point(d.lights[0].position, 1, 2, 3);
    expect_color(d.lights[0].color, 0.5f, 0.25f, 1);
    EXPECT_EQ(d.lights[0].loc.line, 8);
}

TEST(NffReader, UncolouredLightsShareOneOverSqrtN) {
    SceneDesc d = parse_nff(kView + "l 1 0 0\nl 0 1 0\nl 0 0 1\nl 1 1 1\n", "t.nff");
    ASSERT_EQ(d.lights.size(), 4u);
    for (const LightDesc& l : d.lights) expect_color(l.color, 0.5f, 0.5f, 0.5f);
    expect_point(d.lights[3].position, 1, 1, 1);
    EXPECT_EQ(d.lights[3].loc.line, 11);
}

TEST(NffReader, MixedLightsScaleOnlyTheUncoloured) {
    SceneDesc d = parse_nff(kView + "l 1 0 0 0.2 0.3 0.4\nl 0 1 0\n", "t.nff");
    ASSERT_EQ(d.lights.size(), 2u);
    expect_color(d.lights[0].color, 0.2f, 0.3f, 0.4f);
    float share = 1 / std::sqrt(2.0f);
    expect_color(d.lights[1].color, share, share, share);
}

TEST(NffReader, UncolouredLightBeforeAShapeLeavesTheShapeIntact) {
    // The optional colour must not swallow the next command.
    SceneDesc d = parse_nff(kView + "l 1 2 3\ns 4 5 6 7\n", "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(d.lights.size(), 1u);
    expect_point(d.lights[0].position, 1, 2, 3);
    ASSERT_EQ(shapes.size(), 1u);
    expect_point(shapes[0].center, 4, 5, 6);
    EXPECT_FLOAT_EQ(shapes[0].radius, 7);
}

TEST(NffReader, OpaqueMaterialMapsToWhittedWeights) {
    SceneDesc d = parse_nff(kView + "f 0.9 0.8 0.7 0.6 0.3 20 0 1.5\ns 0 0 0 1\n", "t.nff",
                            NffColors::Linear);
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(d.materials.size(), 1u);
    const MaterialDesc& m = d.materials[0];
    expect_color(m.color, 0.9f, 0.8f, 0.7f);
    EXPECT_FLOAT_EQ(m.diffuse, 0.6f);
    expect_color(m.specular, 0.3f, 0.3f, 0.3f);
    expect_color(m.reflection, 0.3f, 0.3f, 0.3f);
    EXPECT_FLOAT_EQ(m.shininess, 20);
    EXPECT_TRUE(m.transmission.is_black());
    EXPECT_FLOAT_EQ(m.ior, 1.5f);
    EXPECT_FLOAT_EQ(m.ambient, 0.1f);
    EXPECT_FALSE(m.two_sided);
    EXPECT_TRUE(m.texture.empty());
    EXPECT_EQ(m.loc.line, 8);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_EQ(shapes[0].material, m.name);
}

TEST(NffReader, TransmittingMaterialIsTwoSided) {
    SceneDesc d = parse_nff(kView + "f 1 1 1 0.1 0.1 101.148 0.9 1.5\n", "t.nff");
    ASSERT_EQ(d.materials.size(), 1u);
    const MaterialDesc& m = d.materials[0];
    expect_color(m.transmission, 0.9f, 0.9f, 0.9f);
    expect_color(m.reflection, 0.1f, 0.1f, 0.1f);
    EXPECT_FLOAT_EQ(m.shininess, 101.148f);
    EXPECT_FLOAT_EQ(m.ior, 1.5f);
    EXPECT_TRUE(m.two_sided);
}

TEST(NffReader, ShininessBelowOneIsClampedToOne) {
    SceneDesc d = parse_nff(kView + "f 1 1 1 1 0.5 0.25 0 1\nf 1 1 1 1 0.5 -3 0 1\n", "t.nff");
    ASSERT_EQ(d.materials.size(), 2u);
    EXPECT_FLOAT_EQ(d.materials[0].shininess, 1);
    EXPECT_FLOAT_EQ(d.materials[1].shininess, 1);
}

TEST(NffReader, OpaqueMaterialMayHaveIndexZero) {
    // SPD writes ior 0 for many opaque materials, e.g. balls' floor.
    std::string text = kView + "f 1 1 1 1 0 100000 0 0\ns 0 0 0 1\n";
    SceneDesc d = parse_nff(text, "t.nff");
    ASSERT_EQ(d.materials.size(), 1u);
    EXPECT_FLOAT_EQ(d.materials[0].ior, 0);
    EXPECT_FLOAT_EQ(d.materials[0].shininess, 100000);
    EXPECT_NO_THROW(build_scene(d));
}

TEST(NffReader, EachShapeTakesTheLatestMaterial) {
    std::string text = kView +
                       "f 1 0 0 1 0 1 0 1\n"
                       "s 0 0 0 1\n"
                       "f 0 1 0 1 0 1 0 1\n"
                       "s 3 0 0 1\n"
                       "s 6 0 0 1\n";
    SceneDesc d = parse_nff(text, "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(d.materials.size(), 2u);
    ASSERT_EQ(shapes.size(), 3u);
    EXPECT_NE(d.materials[0].name, d.materials[1].name);
    EXPECT_EQ(shapes[0].material, d.materials[0].name);
    EXPECT_EQ(shapes[1].material, d.materials[1].name);
    EXPECT_EQ(shapes[2].material, d.materials[1].name);
    auto scene = build_scene(d);
    ASSERT_EQ(scene->shapes.spheres.size(), 3u);
    EXPECT_EQ(scene->shapes.spheres[0].material, 0);
    EXPECT_EQ(scene->shapes.spheres[2].material, 1);
}

TEST(NffReader, ShapeBeforeAnyMaterialGetsWhiteDiffuse) {
    SceneDesc d = parse_nff(kView + "s 0 0 0 1\n", "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(d.materials.size(), 1u);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_EQ(shapes[0].material, d.materials[0].name);
    expect_color(d.materials[0].color, 1, 1, 1);
    EXPECT_TRUE(d.materials[0].transmission.is_black());
    EXPECT_NO_THROW(build_scene(d));
}

TEST(NffReader, Sphere) {
    SceneDesc d = parse_nff(kView + "s 1 -2 3.5 0.25\ns 0 0 0 -2\n", "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0].kind, ShapeDesc::Kind::Sphere);
    expect_point(shapes[0].center, 1, -2, 3.5f);
    EXPECT_FLOAT_EQ(shapes[0].radius, 0.25f);
    EXPECT_EQ(shapes[0].loc.line, 8);
    // A negative radius (seen from inside only) is kept for build_scene.
    EXPECT_FLOAT_EQ(shapes[1].radius, -2);
    EXPECT_EQ(shapes[1].loc.line, 9);
}

TEST(NffReader, Cone) {
    SceneDesc d = parse_nff(kView + "c 0 0 0 1 0 0 2 0.5\n", "t.nff");
    ASSERT_EQ(d.shapes.size(), 1u);
    const ShapeDesc& s = d.shapes[0];
    EXPECT_EQ(s.kind, ShapeDesc::Kind::Cone);
    expect_point(s.base, 0, 0, 0);
    EXPECT_FLOAT_EQ(s.base_radius, 1);
    expect_point(s.apex, 0, 0, 2);
    EXPECT_FLOAT_EQ(s.apex_radius, 0.5f);
    auto scene = build_scene(d);
    EXPECT_EQ(scene->shapes.cones.size(), 1u);
}

TEST(NffReader, CommandSpreadOverLines) {
    // The spec draws 'c' over three lines; SPD writes it on one.
    SceneDesc d = parse_nff(kView + "c\n0 0 0 1\n0 0 2 0.5\ns\n1\n2\n3\n4\n", "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(shapes.size(), 2u);
    expect_point(shapes[0].apex, 0, 0, 2);
    EXPECT_FLOAT_EQ(shapes[0].apex_radius, 0.5f);
    EXPECT_EQ(shapes[0].loc.line, 8);
    expect_point(shapes[1].center, 1, 2, 3);
    EXPECT_FLOAT_EQ(shapes[1].radius, 4);
    EXPECT_EQ(shapes[1].loc.line, 11);
}

TEST(NffReader, PolygonOfThreeVerticesBecomesATriangle) {
    SceneDesc d = parse_nff(kView + "p 3\n0 0 0\n1 0 0\n0 1 0\n", "t.nff");
    EXPECT_TRUE(d.shapes.empty());
    ASSERT_EQ(d.polygons.size(), 1u);
    const PolygonListDesc::Entry& e = d.polygons.entries[0];
    EXPECT_FALSE(e.patch);
    ASSERT_EQ(e.count, 3u);
    EXPECT_EQ(e.line, 8);
    expect_point(d.polygons.points[e.first + 1], 1, 0, 0);
    expect_point(d.polygons.points[e.first + 2], 0, 1, 0);
    EXPECT_TRUE(d.polygons.normals.empty());
    auto scene = build_scene(d);
    EXPECT_EQ(scene->shapes.triangle_count(), 1u);
    EXPECT_EQ(scene->shapes.polygons.size(), 0u);
}

TEST(NffReader, PolygonOfFourOrMoreVertices) {
    SceneDesc d = parse_nff(kView +
                                "p 4\n12 12 -0.5\n-12 12 -0.5\n-12 -12 -0.5\n12 -12 -0.5\n"
                                "p 5 0 0 0 2 0 0 2 1 0 1 2 0 0 1 0\n",
                            "t.nff");
    ASSERT_EQ(d.polygons.size(), 2u);
    const auto& e = d.polygons.entries;
    ASSERT_EQ(e[0].count, 4u);
    expect_point(d.polygons.points[e[0].first + 3], 12, -12, -0.5f);
    ASSERT_EQ(e[1].count, 5u);
    expect_point(d.polygons.points[e[1].first + 3], 1, 2, 0);
    EXPECT_EQ(e[1].line, 13);
    auto scene = build_scene(d);
    EXPECT_EQ(scene->shapes.polygons.size(), 2u);
}

TEST(NffReader, PatchHasANormalPerVertex) {
    SceneDesc d =
        parse_nff(kView + "pp 3\n0 0 0 0 0 1\n1 0 0 0 0.6 0.8\n0 1 0 0.6 0 0.8\n", "t.nff");
    ASSERT_EQ(d.polygons.size(), 1u);
    const PolygonListDesc::Entry& e = d.polygons.entries[0];
    EXPECT_TRUE(e.patch);
    ASSERT_EQ(e.count, 3u);
    ASSERT_EQ(d.polygons.normals.size(), d.polygons.points.size());
    expect_point(d.polygons.points[e.first + 1], 1, 0, 0);
    EXPECT_FLOAT_EQ(d.polygons.normals[e.first + 1].y, 0.6f);
    EXPECT_FLOAT_EQ(d.polygons.normals[e.first + 2].x, 0.6f);
    EXPECT_FLOAT_EQ(d.polygons.normals[e.first + 2].z, 0.8f);
    auto scene = build_scene(d);
    EXPECT_EQ(scene->shapes.triangle_count(), 1u);
}

// The compact list against the ShapeDescs it replaces: the same triangles, normals, spheres,
// materials and shape order (which explain and the object-id image number by), and the same lines.
TEST(NffReader, PolygonListBuildsAsShapeDescsWould) {
    const std::string text = kView +
                             "f 1 0 0 1 0 1 0 0\n"
                             "p 3 0 0 -5 1 0 -5 0 1 -5\n"                  // line 9
                             "s 0 0 -9 1\n"                                 // line 10
                             "pp 4 0 0 -6 0 0 1 2 0 -6 0 0.6 0.8 2 2 -6 0 0 1 0 2 -6 0.6 0 0.8\n"
                             "f 0 1 0 1 0 1 0 0\n"
                             "p 4 -3 -3 -7 3 -3 -7 3 3 -7 -3 3 -7\n"        // line 13
                             "p 3 0 0 -4 -1 0 -4 0 -1 -4\n";                // line 14
    SceneDesc compact = parse_nff(text, "t.nff");
    ASSERT_EQ(compact.polygons.size(), 5u);  // the sphere too
    ASSERT_EQ(compact.shapes.size(), 0u);
    // The same scene written as one ShapeDesc per polygon, in the file's order.
    SceneDesc loose = compact;
    loose.polygons = {};
    loose.shapes.clear();
    const PolygonListDesc& list = compact.polygons;
    size_t shapes = 0;
    for (const PolygonListDesc::Entry& e : list.entries) {
        while (shapes < e.shapes_before) loose.shapes.push_back(compact.shapes[shapes++]);
        ShapeDesc s;
        s.kind = e.sphere ? ShapeDesc::Kind::Sphere
                          : (e.patch ? ShapeDesc::Kind::Patch : ShapeDesc::Kind::Polygon);
        s.material = compact.materials[e.material].name;
        s.loc = SourceLoc{"t.nff", e.line, 0};
        if (e.sphere) {
            s.center = list.spheres[e.first].center;
            s.radius = list.spheres[e.first].radius;
            loose.shapes.push_back(s);
            continue;
        }
        s.points.assign(list.points.begin() + e.first, list.points.begin() + e.first + e.count);
        if (e.patch)
            s.normals.assign(list.normals.begin() + e.first,
                             list.normals.begin() + e.first + e.count);
        loose.shapes.push_back(s);
    }
    while (shapes < compact.shapes.size()) loose.shapes.push_back(compact.shapes[shapes++]);
    EXPECT_EQ(list.entries[0].line, 9);
    EXPECT_EQ(list.entries[1].line, 10);
    EXPECT_TRUE(list.entries[1].sphere);
    EXPECT_EQ(list.entries[3].line, 13);
    EXPECT_EQ(list.entries[4].material, 1);
    auto a = build_scene(compact), b = build_scene(loose);
    const ShapeSet &sa = a->shapes, &sb = b->shapes;
    ASSERT_EQ(sa.meshes.size(), sb.meshes.size());
    for (size_t m = 0; m < sa.meshes.size(); ++m) {
        const TriangleMesh &ma = sa.meshes[m], &mb = sb.meshes[m];
        ASSERT_EQ(ma.triangle_count(), mb.triangle_count());
        EXPECT_EQ(ma.normals.size(), mb.normals.size());
        for (size_t t = 0; t < ma.triangle_count(); ++t) {
            EXPECT_EQ(ma.material_of(t), mb.material_of(t));
            for (int k = 0; k < 3; ++k) {
                EXPECT_EQ(ma.vertex(t, k), mb.vertex(t, k));
                if (ma.normals.empty()) continue;
                const Normal3f &na = ma.normals[ma.indices[3 * t + k]],
                               &nb = mb.normals[mb.indices[3 * t + k]];
                EXPECT_TRUE(na.x == nb.x && na.y == nb.y && na.z == nb.z);
            }
            EXPECT_EQ(a->origins.mesh_triangles[m][t], b->origins.mesh_triangles[m][t]);
        }
    }
    ASSERT_EQ(sa.polygons.size(), 1u);
    EXPECT_EQ(sa.polygons[0].material, sb.polygons[0].material);
    EXPECT_EQ(sa.polygon_vertices, sb.polygon_vertices);
    ASSERT_EQ(sa.spheres.size(), 1u);
    ASSERT_EQ(sb.spheres.size(), 1u);
    EXPECT_EQ(sa.spheres[0].center, sb.spheres[0].center);
    EXPECT_EQ(sa.spheres[0].radius, sb.spheres[0].radius);
    EXPECT_EQ(sa.spheres[0].material, sb.spheres[0].material);
    EXPECT_EQ(a->origins.spheres, b->origins.spheres);
    EXPECT_EQ(a->origins.polygons, b->origins.polygons);
    ASSERT_EQ(a->shape_info.size(), 5u);
    ASSERT_EQ(b->shape_info.size(), 5u);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(a->shape_name(i), b->shape_name(i));
    EXPECT_EQ(a->shape_name(1), "sphere at t.nff:10");
    EXPECT_EQ(a->shape_name(2), "patch at t.nff:11");
    EXPECT_EQ(a->shape_name(4), "polygon at t.nff:14");
}

TEST(NffReader, SharedCornersAreStoredOnce) {
    // Two triangles sharing an edge, a third with a corner at -0 instead of 0 (kept apart), and
    // two patches sharing a position but with different normals there (kept apart too).
    SceneDesc d = parse_nff(kView +
                                "p 3 0 0 0 1 0 0 1 1 0\n"
                                "p 3 1 1 0 0 1 0 0 0 0\n"
                                "p 3 -0 0 0 1 0 0 0 -1 0\n"
                                "pp 3 0 0 1 0 0 1 1 0 1 0 0 1 0 1 1 0 0 1\n"
                                "pp 3 0 0 1 0 0.6 0.8 0 1 1 0 0 1 -1 0 1 0 0 1\n",
                            "t.nff");
    auto scene = build_scene(d);
    ASSERT_EQ(scene->shapes.meshes.size(), 2u);
    const TriangleMesh &flat = scene->shapes.meshes[0], &smooth = scene->shapes.meshes[1];
    ASSERT_EQ(flat.triangle_count(), 3u);
    EXPECT_EQ(flat.positions.size(), 6u);  // 4 shared by the first two, then -0 0 0 and 0 -1 0
    EXPECT_EQ(flat.vertex(1, 0), Point3f(1, 1, 0));
    EXPECT_EQ(flat.vertex(1, 2), Point3f(0, 0, 0));
    EXPECT_TRUE(std::signbit(flat.vertex(2, 0).x));
    EXPECT_FALSE(std::signbit(flat.vertex(0, 0).x));
    ASSERT_EQ(smooth.triangle_count(), 2u);
    EXPECT_EQ(smooth.positions.size(), 5u);  // (0 1 1) is shared with the same normal
    EXPECT_EQ(smooth.normals.size(), smooth.positions.size());
    EXPECT_EQ(smooth.indices[2], smooth.indices[4]);
    EXPECT_NE(smooth.indices[0], smooth.indices[3]);
}

TEST(NffReaderErrors, PolygonErrorsNameTheirLine) {
    auto build_error = [](const std::string& text) {
        try {
            build_scene(parse_nff(text, "t.nff"));
        } catch (const Error& e) {
            return e;
        }
        return Error("no error");
    };
    Error flat = build_error(kView + "p 3 0 0 0 1 0 0 0 1 0\np 3 0 0 0 1 1 1 2 2 2\n");
    EXPECT_EQ(flat.loc().to_string(), "t.nff:9");
    EXPECT_TRUE(contains(flat.message(), "polygon has zero area")) << flat.message();
    Error normal = build_error(kView + "s 0 0 0 1\npp 3 0 0 0 0 0 1 1 0 0 0 0 0 0 1 0 0 0 1\n");
    EXPECT_EQ(normal.loc().to_string(), "t.nff:9");
    EXPECT_TRUE(contains(normal.message(), "patch vertex normal is zero")) << normal.message();
}

TEST(NffReader, CommentsAreIgnored) {
    std::string text = "# whole-line comment before the view\n" + kView +
                       "#s 9 9 9 9 (commented out)\n"
                       "s 1 2 3 4 # trailing comment\n"
                       "   # indented comment\n"
                       "s 5 6 7 8# no space before the hash\n";
    SceneDesc d = parse_nff(text, "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_FLOAT_EQ(shapes[0].radius, 4);
    EXPECT_EQ(shapes[0].loc.line, line_of(text, "s 1 2 3 4"));
    EXPECT_FLOAT_EQ(shapes[1].radius, 8);
    EXPECT_EQ(shapes[1].loc.line, line_of(text, "s 5 6 7 8"));
}

TEST(NffReader, PrintfStyleNumbers) {
    SceneDesc d = parse_nff(kView + "s 1.11022e-16 -0 100000 5E-1\ns +2 .5 1e+02 3.\n", "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_FLOAT_EQ(shapes[0].center.x, 1.11022e-16f);
    EXPECT_EQ(shapes[0].center.y, 0);
    EXPECT_TRUE(std::signbit(shapes[0].center.y));
    EXPECT_FLOAT_EQ(shapes[0].center.z, 100000);
    EXPECT_FLOAT_EQ(shapes[0].radius, 0.5f);
    expect_point(shapes[1].center, 2, 0.5f, 100);
    EXPECT_FLOAT_EQ(shapes[1].radius, 3);
}

TEST(NffReader, WindowsLineEndingsKeepLineNumbers) {
    std::string text =
        "v\r\nfrom 0 0 5\r\nat 0 0 0\r\nup 0 1 0\r\nangle 45\r\nhither 0\r\nresolution 8 8\r\n"
        "s 0 0 0 1\r\ns 0 0 0 zz\r\n";
    EXPECT_EQ(parse_error(text).loc().line, 9);
    SceneDesc d = parse_nff(text.substr(0, text.find("s 0 0 0 zz")), "t.nff");
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_EQ(d.camera.width, 8);
}

TEST(NffReader, ReadsBallsS2) {
    std::string path = std::string(LUCENT_SOURCE_DIR) + "/scenes/spd/balls-s2.nff";
    SceneDesc d = read_nff(path, NffColors::Linear);
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    size_t spheres = 0;
    for (const ShapeDesc& s : shapes) spheres += s.kind == ShapeDesc::Kind::Sphere;
    EXPECT_EQ(spheres, 91u);
    EXPECT_EQ(d.polygons.size(), 92u);  // the spheres and the floor
    EXPECT_EQ(shapes.size(), 91u);
    EXPECT_EQ(d.lights.size(), 3u);
    EXPECT_EQ(d.camera.width, 512);
    EXPECT_FLOAT_EQ(d.camera.fov, 45);
    expect_color(d.background, 0.078f, 0.361f, 0.753f);
    auto scene = build_scene(d);
    EXPECT_EQ(scene->shapes.spheres.size(), 91u);
    EXPECT_EQ(scene->shapes.polygons.size(), 1u);
    EXPECT_EQ(scene->shapes.size(), 92u);
    EXPECT_EQ(scene->lights.size(), 3u);
}

// read_nff reads the file in pieces of 1 MiB: wherever a piece ends (in a comment, between
// words, inside a number or a command), the scene and its lines are what the whole text gives.
TEST(NffReader, FileReadInPiecesGivesTheSceneOfTheWholeText) {
    const std::string tail =
        "\np 3 0.123456 0 -5 1 0 -5 0 1 -5 # a comment\npp 3 0 0 -6 0 0 1 2 0 -6 0 0 1 "
        "2 2 -6 0 0 1\ns 1 2 3 4\n";
    std::string path = (std::filesystem::temp_directory_path() / "lucent-nff-pieces.nff").string();
    // The piece ends 100 - pad bytes into the tail: in each of its words, or in the comment.
    for (size_t pad : {0, 3, 9, 14, 22, 31, 40, 47, 55, 62, 71, 78, 86, 91, 95, 98, 99, 100, 101,
                       110}) {
        size_t comment = (size_t(1) << 20) - kView.size() - 100 + pad;
        std::string text = kView + "#" + std::string(comment, 'x') + tail + "s 0 0 0 zz\n";
        std::string good = text.substr(0, text.size() - 11);
        std::ofstream(path, std::ios::binary) << good;
        SceneDesc whole = parse_nff(good, path), pieces = read_nff(path);
        ASSERT_EQ(pieces.polygons.size(), 3u) << pad;  // two polygons and the sphere
        EXPECT_EQ(pieces.polygons.points, whole.polygons.points) << pad;
        EXPECT_EQ(pieces.polygons.entries[0].line, whole.polygons.entries[0].line) << pad;
        EXPECT_EQ(pieces.polygons.entries[1].line, 10) << pad;
        const std::vector<ShapeDesc> shapes = shapes_of(pieces);
        ASSERT_EQ(shapes.size(), 1u) << pad;
        EXPECT_EQ(shapes[0].loc.line, 11) << pad;
        EXPECT_FLOAT_EQ(shapes[0].radius, 4) << pad;
        std::ofstream(path, std::ios::binary) << text;
        try {
            read_nff(path);
            ADD_FAILURE() << "no error at " << pad;
        } catch (const Error& e) {
            EXPECT_EQ(e.loc().line, 12) << pad;
            EXPECT_TRUE(contains(e.message(), "'zz'")) << e.message();
        }
    }
    std::filesystem::remove(path);
}

TEST(NffReader, ReadOfAMissingFileNamesIt) {
    try {
        read_nff("/nonexistent/lucent/missing.nff");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().file, "/nonexistent/lucent/missing.nff");
    }
}

TEST(NffReaderErrors, UnknownCommand) {
    Error e = parse_error(kView + "s 0 0 0 1\nsphere 0 0 0 1\n");
    EXPECT_EQ(e.loc().line, 9);
    EXPECT_EQ(e.loc().file, "t.nff");
    EXPECT_TRUE(contains(e.message(), "unknown command 'sphere'")) << e.message();
    EXPECT_TRUE(contains(e.what(), "t.nff:9: ")) << e.what();
}

TEST(NffReaderErrors, WordWhereANumberBelongs) {
    Error e = parse_error(kView + "s 0 0 abc 1\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "expected a number")) << e.message();
    EXPECT_TRUE(contains(e.message(), "'abc'")) << e.message();
}

TEST(NffReaderErrors, NumberWithTrailingGarbage) {
    Error e = parse_error(kView + "f 1 1 1 1 0 10 0 1.5x\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "'1.5x'")) << e.message();
}

TEST(NffReaderErrors, UnexpectedEndOfFile) {
    Error e = parse_error(kView + "s 0 0 0");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "unexpected end of file")) << e.message();
    EXPECT_TRUE(contains(e.message(), "radius")) << e.message();
}

TEST(NffReaderErrors, EndOfFileAfterTrailingNewlinesNamesTheCommandLine) {
    Error e = parse_error(kView + "s 0 0 0\n\n\n");
    EXPECT_EQ(e.loc().line, 8);
}

TEST(NffReaderErrors, NumberBeforeAnyCommand) {
    Error e = parse_error("1 2 3\n" + kView);
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_TRUE(contains(e.message(), "where a command belongs")) << e.message();
}

TEST(NffReader, SeveralMaterialsOnOneLineStayDistinct) {
    SceneDesc d = parse_nff(kView + "f 1 1 1 1 0 1 0 1 s 0 0 0 1 f 1 0 0 1 0 1 0 1 s 2 0 0 1\n",
                            "t.nff");
    ASSERT_EQ(d.materials.size(), 2u);
    EXPECT_NE(d.materials[0].name, d.materials[1].name);
    const std::vector<ShapeDesc> shapes = shapes_of(d);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[1].material, d.materials[1].name);
    EXPECT_NO_THROW(build_scene(d));
}

TEST(NffReaderErrors, MissingArgumentBeforeTheNextCommand) {
    Error e = parse_error(kView + "s 0 0 0\ns 1 1 1 1\n");
    EXPECT_EQ(e.loc().line, 9);
    EXPECT_TRUE(contains(e.message(), "missing sphere radius")) << e.message();
    EXPECT_TRUE(contains(e.message(), "line 8")) << e.message();
}

TEST(NffReaderErrors, ExtraArgument) {
    Error e = parse_error(kView + "s 0 0 0 1 2\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "too many arguments")) << e.message();
    EXPECT_TRUE(contains(e.message(), "'s'")) << e.message();
}

TEST(NffReaderErrors, PolygonWithFewerThanThreeVertices) {
    Error e = parse_error(kView + "s 0 0 0 1\np 2\n0 0 0\n1 0 0\n");
    EXPECT_EQ(e.loc().line, 9);
    EXPECT_TRUE(contains(e.message(), "at least 3 vertices")) << e.message();
    Error patch = parse_error(kView + "pp 0\n");
    EXPECT_EQ(patch.loc().line, 8);
    EXPECT_TRUE(contains(patch.message(), "patch needs at least 3")) << patch.message();
}

TEST(NffReaderErrors, VertexCountNotAWholeNumber) {
    Error e = parse_error(kView + "p 3.5\n0 0 0\n1 0 0\n0 1 0\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "whole number")) << e.message();
    Error negative = parse_error(kView + "p -3\n");
    EXPECT_TRUE(contains(negative.message(), "whole number")) << negative.message();
}

TEST(NffReaderErrors, HugeVertexCountEndsAtEndOfFile) {
    Error e = parse_error(kView + "p 9999999\n0 0 0\n");
    EXPECT_TRUE(contains(e.message(), "unexpected end of file")) << e.message();
}

TEST(NffReaderErrors, ZeroRadiusSphere) {
    Error e = parse_error(kView + "s 0 0 0 1\ns 0 0 0 0\n");
    EXPECT_EQ(e.loc().line, 9);
    EXPECT_TRUE(contains(e.message(), "zero radius")) << e.message();
}

TEST(NffReaderErrors, NegativeIndexOfRefraction) {
    Error e = parse_error(kView + "f 1 1 1 1 0 10 0 -1.5\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "negative index of refraction")) << e.message();
}

TEST(NffReaderErrors, TransmittingMaterialWithIndexZero) {
    Error e = parse_error(kView + "f 1 1 1 0.1 0.1 10 0.9 0\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "index of refraction 0")) << e.message();
}

TEST(NffReaderErrors, MissingViewBlock) {
    Error e = parse_error("b 0 0 0\ns 0 0 0 1\n");
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_TRUE(contains(e.message(), "no view")) << e.message();
}

TEST(NffReaderErrors, SecondViewBlock) {
    Error e = parse_error(kView + kView);
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "second view")) << e.message();
}

TEST(NffReaderErrors, ViewBlockMissingASubKeyword) {
    Error e = parse_error("v\nfrom 0 0 5\nat 0 0 0\nangle 45\nhither 0\nresolution 8 8\n");
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_TRUE(contains(e.message(), "expected 'up'")) << e.message();
    EXPECT_TRUE(contains(e.message(), "'angle'")) << e.message();
    Error truncated = parse_error("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 0\n");
    EXPECT_TRUE(contains(truncated.message(), "expected 'resolution'")) << truncated.message();
    EXPECT_TRUE(contains(truncated.message(), "end of file")) << truncated.message();
}

TEST(NffReaderErrors, ResolutionNotAWholeNumber) {
    Error e = parse_error(
        "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 0\n"
        "resolution 8\n8.5\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "resolution height")) << e.message();
    EXPECT_TRUE(contains(e.message(), "whole number")) << e.message();
}

TEST(NffReaderErrors, InfinityAndNanAreNotCoordinates) {
    for (const char* word : {"inf", "-inf", "nan", "infinity", "NAN", "1e39"}) {
        Error e = parse_error(kView + "s 0 0 0 1\ns 0 " + word + " 0 1\n");
        EXPECT_EQ(e.loc().line, 9) << word;
        EXPECT_TRUE(contains(e.message(), "expected a number")) << e.message();
    }
}

TEST(NffReaderErrors, NulByte) {
    Error e = parse_error(kView + "s 0 0 0 1\n" + std::string("\0\0\x01", 3) + "\n");
    EXPECT_EQ(e.loc().line, 9);
    EXPECT_TRUE(contains(e.message(), "unknown command")) << e.message();
    // Unprintable bytes are escaped, so the message stays readable on a terminal.
    EXPECT_TRUE(contains(e.message(), "\\x00")) << e.message();
    EXPECT_EQ(e.message().find('\0'), std::string::npos);

    Error inside = parse_error(kView + "s 0 0 0 1" + std::string(1, '\0') + "\n");
    EXPECT_EQ(inside.loc().line, 8);
    EXPECT_TRUE(contains(inside.message(), "expected a number")) << inside.message();
}

TEST(NffReaderErrors, BinaryGarbage) {
    std::string png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x20", 20);
    Error e = parse_error(png);
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_TRUE(contains(e.message(), "unknown command")) << e.message();
    EXPECT_TRUE(contains(e.message(), "\\x89")) << e.message();
}

TEST(NffBuildErrors, CollinearPolygonHasZeroArea) {
    Error e = build_error(kView + "s 0 0 0 1\np 3\n0 0 0\n1 0 0\n2 0 0\n");
    EXPECT_EQ(e.loc().line, 9);
    EXPECT_TRUE(contains(e.message(), "zero area")) << e.message();
}

TEST(NffBuildErrors, ConeWithCoincidentEnds) {
    Error e = build_error(kView + "s 0 0 0 1\nc 1 2 3 1 1 2 3 0.5\n");
    EXPECT_EQ(e.loc().line, 9);
    EXPECT_TRUE(contains(e.message(), "coincident")) << e.message();
}

TEST(NffBuildErrors, ConeWithRadiiOfMixedSign) {
    Error e = build_error(kView + "c 0 0 0 -1 0 0 1 1\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "both")) << e.message();
}

TEST(NffBuildErrors, PatchWithZeroNormal) {
    Error e = build_error(kView + "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n");
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "normal")) << e.message();
}

TEST(NffBuildErrors, CameraLookingAtItsOwnPosition) {
    Error e = build_error(
        "# comment\nv\nfrom 1 1 1\nat 1 1 1\nup 0 1 0\nangle 45\nhither 0\n"
        "resolution 8 8\n");
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_TRUE(contains(e.message(), "same point")) << e.message();
}

TEST(NffBuildErrors, FieldOfViewOutOfRange) {
    Error e = build_error(
        "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 180\nhither 0\n"
        "resolution 8 8\n");
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_TRUE(contains(e.message(), "field of view")) << e.message();
}

}  // namespace
}  // namespace lucent
