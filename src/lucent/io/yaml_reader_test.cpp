// SPDX-License-Identifier: MIT
// Unit tests of the YAML scene reader: a scene using every key and shape, the example scene, and
// bad input that must fail at the right 1-based line.
#include "lucent/io/yaml_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lucent/geometry/polygon.h"
#include "lucent/scene/build_scene.h"
#include "test_helpers.h"

namespace lucent {
namespace {

// A minimal valid camera on lines 1 to 3; what a test appends starts on line 4.
const std::string kCamera =
    "camera:\n"
    "  from: [0, 0, 5]\n"
    "  at: [0, 0, 0]\n";

// Every key, every shape type. Lines are found with line_of(), never counted by hand.
const std::string kFullScene = R"(# A scene that uses every part of the format.
camera:
  from: [0, 1, 8]
  at: [0, 0, 0]
  up: [0, 1, 0]
  fov: 40
  hither: 0.01
  resolution: [64, 48]
background: [0.1, 0.2, 0.3]
ambient: 0.5
render:
  max_depth: 6
  min_weight: 0.01
  spd_rules: true
textures:
  - name: checks
    type: checker
    even: [1, 0, 0]
    odd: 0.25
    size: 2
materials:
  - name: every
    color: [0.9, 0.8, 0.7]
    ambient: 0.2
    diffuse: 0.6
    specular: [0.3, 0.4, 0.5]
    shininess: 50
    reflection: 0.4
    transmission: [0.5, 0.6, 0.7]
    ior: 1.33
    two_sided: false
    fresnel: true
  - name: floor
    texture: checks
lights:
  - type: point
    position: [1, 5, 2]
    color: [1, 0.5, 0.25]
    intensity: 2
  - type: directional
    direction: [0, -1, 0]
  - position: [0, 3, 0]
shapes:
  - type: sphere            # shape 0
    center: [0, 1, 0]
    radius: 1
    material: every
  - type: plane             # shape 1
    normal: [0, 1, 0]
    offset: 2
    material: floor
  - type: plane             # shape 2
    normal: [0, 0, 2]
    point: [0, 0, -3]
    material: floor
  - type: polygon           # shape 3
    points: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    material: every
  - type: triangle          # shape 4
    points: [[2, 0, 0], [3, 0, 0], [2, 1, 0]]
    material: every
  - type: patch             # shape 5
    points: [[0, 0, 1], [1, 0, 1], [0, 1, 1]]
    normals: [[0, 0, 1], [0, 0.6, 0.8], [0.6, 0, 0.8]]
    material: every
  - type: cone              # shape 6
    base: [0, 0, 0]
    apex: [0, 2, 0]
    base_radius: 1
    apex_radius: 0.5
    material: every
  - type: cylinder          # shape 7
    base: [3, 0, 0]
    apex: [3, 2, 0]
    radius: 0.25
    material: every
  - type: box               # shapes 8 to 13
    min: [-1, -2, -3]
    max: [1, 2, 3]
    material: floor
)";

using testing::contains;
using testing::line_of;

// The Error that parsing `text` throws.
Error parse_error(const std::string& text) {
    return testing::error_from([&] { parse_yaml_scene(text, "t.yaml"); }, text);
}

// The Error that building `text` throws (parsing itself must succeed).
Error build_error(const std::string& text) {
    SceneDesc desc = parse_yaml_scene(text, "t.yaml");
    return testing::error_from([&] { build_scene(desc); }, text);
}

using testing::expect_color;
using testing::expect_point;

TEST(YamlReader, FullSceneCameraAndSettings) {
    std::vector<std::string> warnings;
    SceneDesc d = parse_yaml_scene(kFullScene, "full.yaml", &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_EQ(d.source, "full.yaml");
    expect_point(d.camera.from, 0, 1, 8);
    expect_point(d.camera.at, 0, 0, 0);
    EXPECT_FLOAT_EQ(d.camera.up.y, 1);
    EXPECT_FLOAT_EQ(d.camera.fov, 40);
    EXPECT_FLOAT_EQ(d.camera.hither, 0.01f);
    EXPECT_EQ(d.camera.width, 64);
    EXPECT_EQ(d.camera.height, 48);
    expect_color(d.background, 0.1f, 0.2f, 0.3f);
    expect_color(d.ambient, 0.5f, 0.5f, 0.5f);
    EXPECT_EQ(d.settings.max_depth, 6);
    EXPECT_FLOAT_EQ(d.settings.min_weight, 0.01f);
    EXPECT_TRUE(d.settings.spd_rules);
}

TEST(YamlReader, FullSceneTexturesMaterialsAndLights) {
    SceneDesc d = parse_yaml_scene(kFullScene, "full.yaml");
    ASSERT_EQ(d.textures.size(), 1u);
    const TextureDesc& t = d.textures[0];
    EXPECT_EQ(t.name, "checks");
    expect_color(t.even, 1, 0, 0);
    expect_color(t.odd, 0.25f, 0.25f, 0.25f);
    EXPECT_FLOAT_EQ(t.size, 2);
    EXPECT_EQ(t.loc.line, line_of(kFullScene, "- name: checks"));

    ASSERT_EQ(d.materials.size(), 2u);
    const MaterialDesc& m = d.materials[0];
    EXPECT_EQ(m.name, "every");
    expect_color(m.color, 0.9f, 0.8f, 0.7f);
    EXPECT_FLOAT_EQ(m.ambient, 0.2f);
    EXPECT_FLOAT_EQ(m.diffuse, 0.6f);
    expect_color(m.specular, 0.3f, 0.4f, 0.5f);
    EXPECT_FLOAT_EQ(m.shininess, 50);
    expect_color(m.reflection, 0.4f, 0.4f, 0.4f);
    expect_color(m.transmission, 0.5f, 0.6f, 0.7f);
    EXPECT_FLOAT_EQ(m.ior, 1.33f);
    EXPECT_FALSE(m.two_sided);
    EXPECT_TRUE(m.fresnel);
    EXPECT_TRUE(m.texture.empty());
    EXPECT_EQ(m.loc.line, line_of(kFullScene, "- name: every"));
    EXPECT_EQ(d.materials[1].texture, "checks");

    ASSERT_EQ(d.lights.size(), 3u);
    EXPECT_EQ(d.lights[0].kind, LightDesc::Kind::Point);
    expect_point(d.lights[0].position, 1, 5, 2);
    expect_color(d.lights[0].color, 2, 1, 0.5f);  // colour times intensity
    EXPECT_EQ(d.lights[1].kind, LightDesc::Kind::Directional);
    EXPECT_FLOAT_EQ(d.lights[1].direction.y, -1);
    EXPECT_EQ(d.lights[2].kind, LightDesc::Kind::Point);  // the default type
    expect_color(d.lights[2].color, 1, 1, 1);
    EXPECT_EQ(d.lights[2].loc.line, line_of(kFullScene, "- position: [0, 3, 0]"));
}

TEST(YamlReader, FullSceneShapes) {
    SceneDesc d = parse_yaml_scene(kFullScene, "full.yaml");
    using Kind = ShapeDesc::Kind;
    ASSERT_EQ(d.shapes.size(), 14u);

    EXPECT_EQ(d.shapes[0].kind, Kind::Sphere);
    expect_point(d.shapes[0].center, 0, 1, 0);
    EXPECT_FLOAT_EQ(d.shapes[0].radius, 1);
    EXPECT_EQ(d.shapes[0].material, "every");
    EXPECT_EQ(d.shapes[0].loc.line, line_of(kFullScene, "# shape 0"));

    EXPECT_EQ(d.shapes[1].kind, Kind::Plane);
    EXPECT_FLOAT_EQ(d.shapes[1].normal.y, 1);
    EXPECT_FLOAT_EQ(d.shapes[1].offset, 2);

    // normal . p + offset = 0 through the given point: 2 * -3 + offset = 0.
    EXPECT_EQ(d.shapes[2].kind, Kind::Plane);
    EXPECT_FLOAT_EQ(d.shapes[2].normal.z, 2);
    EXPECT_FLOAT_EQ(d.shapes[2].offset, 6);

    EXPECT_EQ(d.shapes[3].kind, Kind::Polygon);
    ASSERT_EQ(d.shapes[3].points.size(), 4u);
    expect_point(d.shapes[3].points[2], 1, 1, 0);

    EXPECT_EQ(d.shapes[4].kind, Kind::Polygon);
    ASSERT_EQ(d.shapes[4].points.size(), 3u);

    EXPECT_EQ(d.shapes[5].kind, Kind::Patch);
    ASSERT_EQ(d.shapes[5].normals.size(), 3u);
    EXPECT_FLOAT_EQ(d.shapes[5].normals[1].y, 0.6f);

    EXPECT_EQ(d.shapes[6].kind, Kind::Cone);
    expect_point(d.shapes[6].apex, 0, 2, 0);
    EXPECT_FLOAT_EQ(d.shapes[6].base_radius, 1);
    EXPECT_FLOAT_EQ(d.shapes[6].apex_radius, 0.5f);

    EXPECT_EQ(d.shapes[7].kind, Kind::Cone);
    EXPECT_FLOAT_EQ(d.shapes[7].base_radius, 0.25f);
    EXPECT_FLOAT_EQ(d.shapes[7].apex_radius, 0.25f);
    EXPECT_EQ(d.shapes[7].loc.line, line_of(kFullScene, "# shape 7"));

    // The box: six quads whose corners all lie on the box, one face per axis side.
    int box_line = line_of(kFullScene, "# shapes 8 to 13");
    int faces_at[3][2] = {};
    for (size_t i = 8; i < 14; ++i) {
        const ShapeDesc& q = d.shapes[i];
        EXPECT_EQ(q.kind, Kind::Polygon);
        EXPECT_EQ(q.material, "floor");
        EXPECT_EQ(q.loc.line, box_line);
        ASSERT_EQ(q.points.size(), 4u);
        const float lo[3] = {-1, -2, -3}, hi[3] = {1, 2, 3};
        for (int axis = 0; axis < 3; ++axis) {
            bool all_lo = true, all_hi = true;
            for (const Point3f& p : q.points) {
                EXPECT_TRUE(p[axis] == lo[axis] || p[axis] == hi[axis]);
                all_lo &= p[axis] == lo[axis];
                all_hi &= p[axis] == hi[axis];
            }
            faces_at[axis][0] += all_lo;
            faces_at[axis][1] += all_hi;
        }
    }
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_EQ(faces_at[axis][0], 1) << "axis " << axis;
        EXPECT_EQ(faces_at[axis][1], 1) << "axis " << axis;
    }
}

TEST(YamlReader, FullSceneBuilds) {
    auto scene = build_scene(parse_yaml_scene(kFullScene, "full.yaml"));
    EXPECT_EQ(scene->shapes.spheres.size(), 1u);
    EXPECT_EQ(scene->shapes.planes.size(), 2u);
    EXPECT_EQ(scene->shapes.polygons.size(), 7u);   // the quad and the box's six faces
    EXPECT_EQ(scene->shapes.triangle_count(), 2u);  // the triangle and the patch
    EXPECT_EQ(scene->shapes.cones.size(), 2u);
    EXPECT_EQ(scene->shapes.size(), 14u);
    EXPECT_EQ(scene->materials.size(), 2u);
    EXPECT_EQ(scene->textures.size(), 1u);
    EXPECT_EQ(scene->materials[1].texture, 0);
    EXPECT_EQ(scene->lights.size(), 3u);
    EXPECT_TRUE(scene->has_transmissive);
    EXPECT_EQ(scene->camera.width(), 64);
    EXPECT_EQ(scene->camera.height(), 48);
}

TEST(YamlReader, WhittedExampleParsesAndBuilds) {
    std::vector<std::string> warnings;
    SceneDesc d =
        read_yaml_scene(std::string(LUCENT_SOURCE_DIR) + "/scenes/whitted.yaml", &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_EQ(d.camera.width, 1280);
    EXPECT_EQ(d.camera.height, 720);
    EXPECT_EQ(d.materials.size(), 4u);
    EXPECT_EQ(d.lights.size(), 2u);
    EXPECT_EQ(d.shapes.size(), 9u);  // a box (six faces) and three spheres
    auto scene = build_scene(d);
    EXPECT_EQ(scene->shapes.spheres.size(), 3u);
    EXPECT_EQ(scene->shapes.polygons.size(), 6u);
}

TEST(YamlReader, DefaultsWhenKeysAreLeftOut) {
    SceneDesc d = parse_yaml_scene(kCamera, "t.yaml");
    EXPECT_EQ(d.camera.width, 512);
    EXPECT_FLOAT_EQ(d.camera.up.y, 1);
    EXPECT_TRUE(d.background.is_black());
    EXPECT_EQ(d.settings.max_depth, 8);
    EXPECT_FALSE(d.settings.spd_rules);
    EXPECT_TRUE(d.shapes.empty());
    EXPECT_NO_THROW(build_scene(d));
}

TEST(YamlReader, UnknownKeyIsAWarningWithItsLine) {
    std::string text = kCamera + "  focal: 35\nshapes: []\nshaeps: []\n";
    std::vector<std::string> warnings;
    EXPECT_NO_THROW(parse_yaml_scene(text, "t.yaml", &warnings));
    ASSERT_EQ(warnings.size(), 2u);
    bool saw_focal = false, saw_shaeps = false;
    for (const std::string& w : warnings) {
        if (contains(w, "'focal'")) {
            saw_focal = true;
            EXPECT_TRUE(contains(w, "t.yaml:4:")) << w;
        }
        if (contains(w, "'shaeps'")) {
            saw_shaeps = true;
            EXPECT_TRUE(contains(w, "t.yaml:6:")) << w;
        }
    }
    EXPECT_TRUE(saw_focal);
    EXPECT_TRUE(saw_shaeps);
}

TEST(YamlReaderErrors, MalformedSyntax) {
    Error e = parse_error("camera:\n  from: [0, 0, 5]\n  at: [0, 0, 0]]\n");
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_EQ(e.loc().file, "t.yaml");
    EXPECT_FALSE(e.message().empty());
    Error indent = parse_error("camera:\n  from: [0, 0, 5]\n   at: [0, 0, 0]\n");
    EXPECT_EQ(indent.loc().line, 3);
}

TEST(YamlReaderErrors, MissingCamera) {
    Error e = parse_error("background: [0, 0, 0]\nshapes: []\n");
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_TRUE(contains(e.message(), "no 'camera'")) << e.message();
}

TEST(YamlReaderErrors, SceneThatIsNotAMap) {
    Error e = parse_error("- camera\n");
    EXPECT_TRUE(contains(e.message(), "must be a map")) << e.message();
}

TEST(YamlReaderErrors, CameraMissingFrom) {
    Error e = parse_error("background: 0\ncamera:\n  at: [0, 0, 0]\n");
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_TRUE(contains(e.message(), "'from'")) << e.message();
}

TEST(YamlReaderErrors, WordWhereANumberBelongs) {
    Error e = parse_error("camera:\n  from: [0, 0, 5]\n  at: [0, zero, 0]\n");
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_TRUE(contains(e.message(), "expected a number")) << e.message();
    EXPECT_TRUE(contains(e.message(), "'zero'")) << e.message();
    Error fov = parse_error(kCamera + "  fov: wide\n");
    EXPECT_EQ(fov.loc().line, 4);
}

TEST(YamlReaderErrors, InfinityIsNotANumber) {
    Error e = parse_error(kCamera + "  fov: .inf\n");
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_TRUE(contains(e.message(), "expected a number")) << e.message();
}

TEST(YamlReaderErrors, NanAndFloatOverflowAreNotNumbers) {
    for (const char* word : {".nan", "1e39", "-1e999"}) {
        Error e = parse_error(kCamera + "  fov: " + word + "\n");
        EXPECT_EQ(e.loc().line, 4) << word;
        EXPECT_EQ(e.message(),
                  std::string("expected a number, got '") + word + "', which is not a finite float");
    }
}

TEST(YamlReaderErrors, PointWithTwoNumbers) {
    Error e = parse_error("camera:\n  from: [0, 0, 5]\n  at: [0, 0]\n");
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_TRUE(contains(e.message(), "list of 3 numbers")) << e.message();
}

TEST(YamlReaderErrors, UnknownShapeType) {
    Error e = parse_error(kCamera + "shapes:\n  - type: torus\n    material: m\n");
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_TRUE(contains(e.message(), "unknown shape type 'torus'")) << e.message();
}

TEST(YamlReaderErrors, UnknownLightType) {
    Error e = parse_error(kCamera + "lights:\n  - type: spot\n    position: [0, 0, 0]\n");
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_TRUE(contains(e.message(), "unknown light type 'spot'")) << e.message();
}

TEST(YamlReaderErrors, ShapeWithoutMaterial) {
    Error e = parse_error(kCamera +
                          "shapes:\n  - type: sphere\n    center: [0, 0, 0]\n"
                          "    radius: 1\n");
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_TRUE(contains(e.message(), "'material'")) << e.message();
}

TEST(YamlReaderErrors, TriangleNeedsThreePoints) {
    Error e = parse_error(kCamera +
                          "shapes:\n  - type: triangle\n"
                          "    points: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n"
                          "    material: m\n");
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_TRUE(contains(e.message(), "3 points")) << e.message();
}

TEST(YamlReaderErrors, BoxWithMinAboveMax) {
    Error e = parse_error(kCamera +
                          "shapes:\n  - type: box\n    min: [0, 0, 0]\n"
                          "    max: [1, -1, 1]\n    material: m\n");
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_TRUE(contains(e.message(), "'min' must be smaller")) << e.message();
}

TEST(YamlReaderErrors, UnknownMaterialNameAtTheShapeLine) {
    std::string text = kCamera +
                       "materials:\n"
                       "  - name: red\n"
                       "shapes:\n"
                       "  - type: sphere\n"
                       "    center: [0, 0, 0]\n"
                       "    radius: 1\n"
                       "    material: red\n"
                       "  - type: sphere\n"
                       "    center: [0, 0, 0]\n"
                       "    radius: 1\n"
                       "    material: blue\n";
    Error e = build_error(text);
    EXPECT_EQ(e.loc().line, 11);
    EXPECT_TRUE(contains(e.message(), "unknown material 'blue'")) << e.message();
}

TEST(YamlReaderErrors, UnknownTextureName) {
    Error e = build_error(kCamera + "materials:\n  - name: a\n  - name: b\n    texture: tiles\n");
    EXPECT_EQ(e.loc().line, 6);
    EXPECT_TRUE(contains(e.message(), "unknown texture 'tiles'")) << e.message();
}

TEST(YamlReaderErrors, UnknownTextureType) {
    Error e = parse_error(kCamera + "textures:\n  - name: t\n    type: marble\n");
    EXPECT_EQ(e.loc().line, 6);
    EXPECT_TRUE(contains(e.message(), "unknown texture type 'marble'")) << e.message();
}

TEST(YamlReaderErrors, DuplicateMaterialName) {
    Error e = build_error(kCamera + "materials:\n  - name: a\n  - name: b\n  - name: a\n");
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_TRUE(contains(e.message(), "'a' is defined twice")) << e.message();
}

TEST(YamlReaderErrors, ZeroRadiusSphere) {
    Error e = build_error(kCamera +
                          "materials:\n  - name: a\n"
                          "shapes:\n  - type: sphere\n    center: [0, 0, 0]\n    radius: 0\n"
                          "    material: a\n");
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_TRUE(contains(e.message(), "zero radius")) << e.message();
}

TEST(YamlReaderErrors, NegativeIndexOfRefraction) {
    Error e = parse_error(kCamera + "materials:\n  - name: a\n    ior: -1.5\n");
    EXPECT_EQ(e.loc().line, 6);
    EXPECT_TRUE(contains(e.message(), "index of refraction")) << e.message();
}

TEST(YamlReaderErrors, IndexOfRefractionZero) {
    Error e = parse_error(kCamera + "materials:\n  - name: a\n    ior: 0\n");
    EXPECT_EQ(e.loc().line, 6);
    EXPECT_TRUE(contains(e.message(), "must be > 0")) << e.message();
}

TEST(YamlReaderErrors, ResolutionNotIntegers) {
    Error e = parse_error(kCamera + "  resolution: [64.5, 32]\n");
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_TRUE(contains(e.message(), "whole number")) << e.message();
    Error one = parse_error(kCamera + "  resolution: 64\n");
    EXPECT_EQ(one.loc().line, 4);
    EXPECT_TRUE(contains(one.message(), "[width, height]")) << one.message();
}

TEST(YamlReaderErrors, ConeRadiiOfMixedSign) {
    Error e = build_error(kCamera +
                          "materials:\n  - name: a\n"
                          "shapes:\n  - type: cone\n    base: [0, 0, 0]\n    apex: [0, 1, 0]\n"
                          "    base_radius: -1\n    apex_radius: 1\n    material: a\n");
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_TRUE(contains(e.message(), "cone radii")) << e.message();
}

TEST(YamlReaderErrors, MaxDepthOutOfRange) {
    Error e = parse_error(kCamera + "render:\n  max_depth: 0\n");
    EXPECT_EQ(e.loc().line, 5);
}

TEST(YamlReaderErrors, NotABoolean) {
    Error e = parse_error(kCamera + "materials:\n  - name: a\n    fresnel: maybe\n");
    EXPECT_EQ(e.loc().line, 6);
    EXPECT_TRUE(contains(e.message(), "true or false")) << e.message();
}

}  // namespace
}  // namespace lucent

namespace lucent {
namespace {

const char* kPlaced =
    "camera: {from: [0, 0, 9], at: [0, 0, 0]}\n"
    "materials: [{name: m}]\n"
    "shapes:\n"
    "  - type: group\n"
    "    transform: {translate: [10, 0, 0]}\n"
    "    children:\n"
    "      - type: sphere\n"
    "        center: [0, 0, 0]\n"
    "        radius: 1\n"
    "        material: m\n"
    "        transform: [{scale: 2}, {rotate: {axis: [0, 0, 1], angle: 90}}, {translate: [0, 1, 0]}]\n"
    "      - {type: triangle, points: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], material: m,\n"
    "         transform: {scale: [3, 1, 1]}}\n";

TEST(YamlReader, TransformsComposeThroughGroupsInTheOrderWritten) {
    SceneDesc d = parse_yaml_scene(kPlaced, "t.yaml");
    ASSERT_EQ(d.shapes.size(), 2u);
    EXPECT_TRUE(d.shapes[0].transformed);
    // scale 2, rotate 90 about z, translate (0, 1, 0), then the group's (10, 0, 0).
    Point3f p = d.shapes[0].world_from_object(Point3f(1, 0, 0));
    EXPECT_NEAR(p.x, 10, 1e-5f);
    EXPECT_NEAR(p.y, 3, 1e-5f);
    auto scene = build_scene(d);
    ASSERT_EQ(scene->shapes.spheres.size(), 1u);
    EXPECT_NEAR(scene->shapes.spheres[0].center.x, 10, 1e-5f);
    EXPECT_NEAR(scene->shapes.spheres[0].center.y, 1, 1e-5f);
    EXPECT_NEAR(scene->shapes.spheres[0].radius, 2, 1e-5f);
    // The triangle is baked: (1, 0, 0) scaled by 3 along x, then moved by the group.
    ASSERT_EQ(scene->shapes.meshes.size(), 1u);
    EXPECT_NEAR(scene->shapes.meshes[0].positions[1].x, 13, 1e-5f);
}

TEST(YamlReaderErrors, SphereWithNonUniformScale) {
    Error e = build_error(
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m, transform: {scale: [1, 2, 1]}}\n");
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_TRUE(contains(e.message(), "non-uniform scale")) << e.message();
}

TEST(YamlReaderErrors, DegenerateTransform) {
    Error e = parse_error(
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m,\n"
        "     transform: {matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}}\n");
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_TRUE(contains(e.message(), "singular")) << e.message();
    Error zero = parse_error(
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nshapes:\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m, transform: {scale: 0}}\n");
    EXPECT_TRUE(contains(zero.message(), "scale by zero")) << zero.message();
    Error unknown = parse_error(
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nshapes:\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m, transform: {spin: 3}}\n");
    EXPECT_TRUE(contains(unknown.message(), "unknown transform 'spin'")) << unknown.message();
}

}  // namespace
}  // namespace lucent

namespace lucent {
namespace {

TEST(YamlReader, DiskParsesAndBuilds) {
    const std::string text =
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: disk, center: [1, 2, 3], normal: [0, 0, 2], radius: 1.5, material: m}\n"
        "  - {type: disk, center: [0, 0, 0], normal: [0, 1, 0], radius: 2, inner_radius: 0.5,\n"
        "     material: m, transform: [{scale: 2}, {translate: [0, 1, 0]}]}\n";
    SceneDesc d = parse_yaml_scene(text, "t.yaml");
    ASSERT_EQ(d.shapes.size(), 2u);
    EXPECT_EQ(d.shapes[0].kind, ShapeDesc::Kind::Disk);
    EXPECT_FLOAT_EQ(d.shapes[0].radius, 1.5f);
    EXPECT_FLOAT_EQ(d.shapes[0].inner_radius, 0);
    EXPECT_FLOAT_EQ(d.shapes[1].inner_radius, 0.5f);
    EXPECT_EQ(d.shapes[1].loc.line, 5);
    auto scene = build_scene(d);
    ASSERT_EQ(scene->shapes.disks.size(), 2u);
    const Disk& a = scene->shapes.disks[0];
    EXPECT_FLOAT_EQ(a.center.z, 3);
    EXPECT_FLOAT_EQ(a.normal.z, 1);
    // Transformed: scaled by 2 about the origin, then moved up by 1.
    const Disk& b = scene->shapes.disks[1];
    EXPECT_NEAR(b.center.y, 1, 1e-6f);
    EXPECT_NEAR(b.normal.y, 1, 1e-6f);
    EXPECT_NEAR(b.radius, 4, 1e-5f);
    EXPECT_NEAR(b.inner_radius, 1, 1e-5f);
}

TEST(YamlReaderErrors, BadDisksFailAtTheirLine) {
    auto error = [](const std::string& disk) {
        return build_error("camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\n"
                           "shapes:\n  - {type: disk, material: m, " + disk + "}\n");
    };
    Error zero = error("center: [0, 0, 0], normal: [0, 0, 0], radius: 1");
    EXPECT_EQ(zero.loc().line, 4);
    EXPECT_TRUE(contains(zero.message(), "normal is zero")) << zero.message();
    Error flat = error("center: [0, 0, 0], normal: [0, 0, 1], radius: 0");
    EXPECT_TRUE(contains(flat.message(), "radius must be > 0")) << flat.message();
    Error hole = error("center: [0, 0, 0], normal: [0, 0, 1], radius: 1, inner_radius: 1");
    EXPECT_TRUE(contains(hole.message(), "inner_radius")) << hole.message();
    Error negative = error("center: [0, 0, 0], normal: [0, 0, 1], radius: 1, inner_radius: -0.1");
    EXPECT_TRUE(contains(negative.message(), "inner_radius")) << negative.message();
    Error sheared = error("center: [0, 0, 0], normal: [0, 0, 1], radius: 1, "
                          "transform: {scale: [1, 2, 1]}");
    EXPECT_TRUE(contains(sheared.message(), "a disk cannot take a non-uniform scale"))
        << sheared.message();
    Error missing = parse_error("camera: {from: [0, 0, 9], at: [0, 0, 0]}\nshapes:\n"
                                "  - {type: disk, center: [0, 0, 0], radius: 1, material: m}\n");
    EXPECT_TRUE(contains(missing.message(), "needs 'normal'")) << missing.message();
}

// A one-triangle OBJ file in the temporary folder.
std::string triangle_obj() {
    auto path = std::filesystem::temp_directory_path() / "lucent_yaml_motion_triangle.obj";
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    return path.string();
}

TEST(YamlReader, TransformEndMovesSpheresAndMeshesAndComposesThroughGroups) {
    const std::string text =
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m,\n"
        "     transform: {translate: [1, 0, 0]}, transform_end: {translate: [5, 0, 0]}}\n"
        "  - type: group\n"
        "    transform: {translate: [0, 10, 0]}\n"
        "    transform_end: {translate: [0, 20, 0]}\n"
        "    children:\n"
        "      - {type: sphere, center: [0, 0, 0], radius: 2, material: m,\n"
        "         transform: {translate: [1, 0, 0]}}\n"
        "      - {type: mesh, file: '" + triangle_obj() + "', material: m,\n"
        "         transform: {scale: 2}, transform_end: {scale: 3}}\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m}\n";
    SceneDesc d = parse_yaml_scene(text, "t.yaml");
    ASSERT_EQ(d.shapes.size(), 4u);
    EXPECT_TRUE(d.shapes[0].moving);
    EXPECT_TRUE(d.shapes[1].moving) << "in a moving group";
    EXPECT_TRUE(d.shapes[2].moving);
    EXPECT_FALSE(d.shapes[3].moving);
    // The group's end placement, then the child's own transform (it has no transform_end).
    Point3f end = d.shapes[1].world_from_object_end(Point3f(0, 0, 0));
    EXPECT_FLOAT_EQ(end.x, 1);
    EXPECT_FLOAT_EQ(end.y, 20);
    Point3f mesh_end = d.shapes[2].world_from_object_end(Point3f(1, 0, 0));
    EXPECT_FLOAT_EQ(mesh_end.x, 3);
    EXPECT_FLOAT_EQ(mesh_end.y, 20);
    auto scene = build_scene(d);
    const ShapeSet& s = scene->shapes;
    ASSERT_EQ(s.moving_spheres.size(), 2u);
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_FLOAT_EQ(s.moving_spheres[0].center0.x, 1);
    EXPECT_FLOAT_EQ(s.moving_spheres[0].center1.x, 5);
    EXPECT_FLOAT_EQ(s.moving_spheres[1].center0.y, 10);
    EXPECT_FLOAT_EQ(s.moving_spheres[1].center1.y, 20);
    EXPECT_FLOAT_EQ(s.moving_spheres[1].radius, 2);
    ASSERT_EQ(s.instances.size(), 1u);
    EXPECT_TRUE(s.instances[0].moving);
    EXPECT_FLOAT_EQ(s.instances[0].world_from_object(Point3f(1, 0, 0)).x, 2);
    EXPECT_FLOAT_EQ(s.instances[0].world_from_object_end(Point3f(1, 0, 0)).x, 3);
    // A ray at time 0.5 meets the first sphere at its halfway centre, (3, 0, 0).
    Ray ray{Point3f(3, 0, -5), Vector3f(0, 0, 1)};
    ray.time = 0.5f;
    SurfaceHit hit;
    ASSERT_TRUE(scene->intersect(ray, &hit));
    EXPECT_NEAR(hit.t, 4, 1e-5f);
    EXPECT_EQ(kind_of(hit.prim), PrimKind::MovingSphere);
}

TEST(YamlReaderErrors, MotionOnlyOnSpheresAndMeshes) {
    const std::string text =
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - type: group\n"
        "    transform_end: {translate: [0, 1, 0]}\n"
        "    children:\n"
        "      - {type: sphere, center: [0, 0, 0], radius: 1, material: m}\n"
        "      - {type: box, min: [0, 0, 0], max: [1, 1, 1], material: m}\n";
    Error e = build_error(text);
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_TRUE(contains(e.message(), "motion (transform_end) is supported on spheres and meshes"))
        << e.message();
    Error disk = build_error(
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, material: m,\n"
        "     transform_end: {translate: [1, 0, 0]}}\n");
    EXPECT_EQ(disk.loc().line, 4);
    EXPECT_TRUE(contains(disk.message(), "supported on spheres and meshes")) << disk.message();
}

TEST(YamlReaderErrors, MovingSphereKeepsItsRadius) {
    Error e = build_error(
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m,\n"
        "     transform_end: [{scale: 2}, {translate: [1, 0, 0]}]}\n");
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_TRUE(contains(e.message(), "a moving sphere keeps its radius")) << e.message();
}

TEST(YamlReaderErrors, MeshMotionThroughAHalfTurnFlattensTheMesh) {
    // The chord between a rotation by 0 and by 180 degrees passes through a flat matrix.
    const std::string head =
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: mesh, file: '" + triangle_obj() + "', material: m,\n";
    Error e = build_error(head + "     transform_end: {rotate: {axis: [0, 0, 1], angle: 180}}}\n");
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_TRUE(contains(e.message(), "flattens")) << e.message();
    // A sphere only moves its centre: turning it is fine.
    SceneDesc d = parse_yaml_scene(
        "camera: {from: [0, 0, 9], at: [0, 0, 0]}\nmaterials: [{name: m}]\nshapes:\n"
        "  - {type: sphere, center: [1, 0, 0], radius: 1, material: m,\n"
        "     transform_end: {rotate: {axis: [0, 0, 1], angle: 180}}}\n",
        "t.yaml");
    auto scene = build_scene(d);
    ASSERT_EQ(scene->shapes.moving_spheres.size(), 1u);
    EXPECT_NEAR(scene->shapes.moving_spheres[0].center1.x, -1, 1e-6f);
    // A turn of 120 degrees keeps every matrix on the way invertible.
    EXPECT_NO_THROW(build_scene(parse_yaml_scene(
        head + "     transform_end: {rotate: {axis: [0, 0, 1], angle: 120}}}\n", "t.yaml")));
}

}  // namespace
}  // namespace lucent

namespace lucent {
namespace {

TEST(YamlReader, DistributionKeysParse) {
    const std::string text = R"(camera:
  from: [0, 0, 5]
  at: [0, 0, 0]
  aperture: 0.1
  focus_distance: 4.5
  shutter: [0.25, 0.75]
render:
  spp: 32
  sampler: stratified
  seed: 9
  filter: mitchell
  filter_radius: 1.5
  adaptive: 0.02
  max_spp: 256
  light_radius: 0.3
materials:
  - {name: m, roughness: 0.2, transmission_roughness: 0.4, emission: 2}
lights:
  - {type: point, position: [0, 5, 0], radius: 0.5}
  - {type: rect, corner: [-1, 4, -1], edge_u: [2, 0, 0], edge_v: [0, 0, 2], color: 3, two_sided: true}
  - {type: disk, center: [0, 4, 0], normal: [0, -1, 0], radius: 0.5, visible: false}
  - {type: sphere, center: [2, 4, 0], radius: 0.25, intensity: 4}
shapes:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: m}
)";
    std::vector<std::string> warnings;
    SceneDesc d = parse_yaml_scene(text, "d.yaml", &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_FLOAT_EQ(d.camera.aperture, 0.1f);
    EXPECT_FLOAT_EQ(d.camera.focus_distance, 4.5f);
    EXPECT_FLOAT_EQ(d.camera.shutter_open, 0.25f);
    EXPECT_FLOAT_EQ(d.camera.shutter_close, 0.75f);
    EXPECT_EQ(d.settings.spp, 32);
    EXPECT_EQ(d.settings.sampler, "stratified");
    EXPECT_EQ(d.settings.seed, 9u);
    EXPECT_EQ(d.settings.filter, "mitchell");
    EXPECT_FLOAT_EQ(d.settings.filter_radius, 1.5f);
    EXPECT_FLOAT_EQ(d.settings.adaptive_threshold, 0.02f);
    EXPECT_EQ(d.settings.max_spp, 256);
    EXPECT_FLOAT_EQ(d.settings.light_radius, 0.3f);
    EXPECT_FLOAT_EQ(d.materials[0].roughness, 0.2f);
    EXPECT_FLOAT_EQ(d.materials[0].transmission_roughness, 0.4f);
    ASSERT_EQ(d.lights.size(), 4u);
    EXPECT_FLOAT_EQ(d.lights[0].radius, 0.5f);
    EXPECT_EQ(d.lights[1].kind, LightDesc::Kind::Rect);
    EXPECT_TRUE(d.lights[1].two_sided);
    EXPECT_EQ(d.lights[2].kind, LightDesc::Kind::Disk);
    EXPECT_FALSE(d.lights[2].visible);
    EXPECT_EQ(d.lights[3].kind, LightDesc::Kind::Sphere);
    EXPECT_FLOAT_EQ(d.lights[3].color.r, 4);

    // Built: the point light is soft, the visible rect and sphere lights and the emitting
    // sphere became shapes and lights, the hidden disk a light only.
    auto scene = build_scene(d);
    ASSERT_EQ(scene->lights.size(), 5u);
    EXPECT_TRUE(std::holds_alternative<SphericalPointLight>(scene->lights[0]));
    EXPECT_TRUE(std::holds_alternative<DiskLight>(scene->lights[1]));
    int spheres = 0, rects = 0;
    for (const Light& l : scene->lights) {
        spheres += std::holds_alternative<SphereLight>(l);
        rects += std::holds_alternative<RectLight>(l);
    }
    EXPECT_EQ(spheres, 2);  // the sphere light and the emitting sphere shape
    EXPECT_EQ(rects, 1);
    EXPECT_EQ(scene->shapes.spheres.size(), 2u);
    EXPECT_EQ(scene->shapes.polygons.size(), 1u);
    EXPECT_TRUE(scene->camera.has_lens());
    EXPECT_TRUE(scene->camera.has_shutter());
}

TEST(YamlReaderErrors, BadDistributionKeysFailAtTheirLine) {
    struct Case {
        std::string text, what;
    };
    for (const Case& c : std::vector<Case>{
             {"render:\n  filter: lanczos\n", "unknown filter"},
             {"render:\n  filter_radius: 0\n", "out of range"},
             {"render:\n  adaptive: -1\n", "out of range"},
             {"lights:\n  - {type: disk, center: [0, 0, 0], normal: [0, 0, 1]}\n", "radius"},
             {"lights:\n  - {type: disk, center: [0, 0, 0], normal: [0, 0, 0], radius: 1}\n",
              "normal"},
         }) {
        std::string text = kCamera + c.text;
        Error e = testing::error_from(
            [&] {
                SceneDesc d = parse_yaml_scene(text, "t.yaml");
                build_scene(d);
            },
            text);
        EXPECT_TRUE(contains(e.message(), c.what)) << c.text << ": " << e.message();
        EXPECT_GE(e.loc().line, 4) << c.text;
    }
    Error shutter = parse_error(
        "camera:\n  from: [0, 0, 5]\n  at: [0, 0, 0]\n  shutter: [1, 0]\n");
    EXPECT_EQ(shutter.loc().line, 4);
    EXPECT_TRUE(contains(shutter.message(), "shutter")) << shutter.message();
}

TEST(YamlReader, PolygonTestInRenderAndPerPolygon) {
    const std::string square = "    points: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n"
                               "    material: m\n";
    std::vector<std::string> warnings;
    SceneDesc d = parse_yaml_scene(kCamera + "render: {polygon_test: angle_sum}\n"
                                             "materials: [{name: m}]\n"
                                             "shapes:\n  - type: polygon\n" + square +
                                       "  - type: polygon\n    polygon_test: crossings\n" +
                                       square + "  - type: triangle\n"
                                       "    points: [[0, 0, 1], [1, 0, 1], [0, 1, 1]]\n"
                                       "    material: m\n",
                                   "t.yaml", &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_EQ(d.settings.polygon_test, "angle_sum");
    EXPECT_EQ(d.shapes[0].polygon_test, "");
    EXPECT_EQ(d.shapes[1].polygon_test, "crossings");
    auto scene = build_scene(d);
    // The triangle asked for angle sums is a polygon too (loose triangles have no such test).
    ASSERT_EQ(scene->shapes.polygons.size(), 3u);
    EXPECT_EQ(scene->shapes.polygons[0].test, PolygonTest::AngleSum);
    EXPECT_EQ(scene->shapes.polygons[1].test, PolygonTest::Crossings);
    EXPECT_EQ(scene->shapes.polygons[2].test, PolygonTest::AngleSum);
    EXPECT_EQ(build_scene(parse_yaml_scene(kCamera + "materials: [{name: m}]\n"
                                                     "shapes:\n  - type: polygon\n" + square,
                                           "t.yaml"))
                  ->shapes.polygons[0]
                  .test,
              PolygonTest::Crossings)
        << "the default";
}

TEST(YamlReaderErrors, UnknownPolygonTest) {
    Error e = parse_error(kCamera + "render:\n  polygon_test: winding\n");
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_TRUE(contains(e.message(), "unknown polygon_test 'winding' (known: crossings, angle_sum)"))
        << e.message();
}

}  // namespace
}  // namespace lucent

namespace lucent {
namespace {

// An animation of frames 1 to 5: the camera moves along x, keyed at frames 1 and 5 (and its fov
// at frame 3 only); a group turns a full turn about y from frame 1 to 5.
const std::string kAnimated = R"(animation: {frames: [1, 5]}
camera:
  at: [0, 0, 0]
  fov: 50
  keys:
    - {frame: 1, from: [0, 0, 5]}
    - {frame: 3, fov: 30}
    - {frame: 5, from: [4, 0, 5]}
materials:
  - {name: m}
shapes:
  - type: group
    transform_keys:
      - {frame: 1, transform: [{translate: [0, 1, 0]}, {rotate: {axis: [0, 1, 0], angle: 0}}]}
      - {frame: 5, transform: [{translate: [0, 1, 0]}, {rotate: {axis: [0, 1, 0], angle: 360}}]}
    children:
      - {type: sphere, center: [1, 0, 0], radius: 0.1, material: m}
)";

TEST(YamlAnimation, KeysAreEvaluatedAtTheFrame) {
    // Frame 3 of kAnimated: the camera halfway, and the group half a turn round.
    const std::string& text = kAnimated;
    SceneDesc d = parse_yaml_scene(text, "t.yaml", nullptr, 3.0);
    EXPECT_EQ(d.animation.first, 1);
    EXPECT_EQ(d.animation.last, 5);
    EXPECT_EQ(d.animation.tracks, 2);
    testing::expect_point(d.camera.from, 2, 0, 5);
    EXPECT_FLOAT_EQ(d.camera.fov, 30);
    // Half of a 360-degree turn is a half turn (interpolating the matrices would give none).
    ASSERT_EQ(d.shapes.size(), 1u);
    Point3f p = d.shapes[0].world_from_object(Point3f(1, 0, 0));
    EXPECT_NEAR(p.x, -1, 1e-5);
    EXPECT_NEAR(p.y, 1, 1e-5);
    EXPECT_NEAR(p.z, 0, 1e-5);
    // Without a frame: the animation's first, where the keys hold their first values.
    SceneDesc first = parse_yaml_scene(text, "t.yaml");
    EXPECT_EQ(first.animation.frame, 1);
    testing::expect_point(first.camera.from, 0, 0, 5);
    EXPECT_FLOAT_EQ(first.camera.fov, 30);  // its only key holds on both sides
    // Frame 2 of the straight keys: a quarter of the way.
    testing::expect_point(parse_yaml_scene(text, "t.yaml", nullptr, 2.0).camera.from,
                          1, 0, 5);
}

TEST(YamlAnimationErrors, KeysOutOfOrderOrUnkeyableOrWithoutAnAnimation) {
    std::string shuffled = kAnimated;
    shuffled.replace(shuffled.find("frame: 3"), 8, "frame: 7");
    Error order = parse_error(shuffled);
    EXPECT_EQ(order.loc().line, line_of(shuffled, "{frame: 5"));  // 5 after 7
    EXPECT_TRUE(contains(order.message(), "increasing frame order")) << order.message();

    std::string no_animation = kAnimated.substr(kAnimated.find('\n') + 1);
    Error none = parse_error(no_animation);
    EXPECT_EQ(none.loc().line, line_of(no_animation, "- {frame: 1, from"));
    EXPECT_TRUE(contains(none.message(), "animation: {frames: [first, last]}")) << none.message();

    std::string res = kCamera + "  keys: [{frame: 1, resolution: [4, 4]}]\nanimation: {frames: [1, 2]}\n";
    Error unkeyable = parse_error(res);
    EXPECT_EQ(unkeyable.loc().line, 4);
    EXPECT_TRUE(contains(unkeyable.message(), "'resolution' cannot be keyed")) << unkeyable.message();

    Error backwards = parse_error(kCamera + "animation: {frames: [5, 1]}\n");
    EXPECT_EQ(backwards.loc().line, 4);
    EXPECT_TRUE(contains(backwards.message(), "comes before the first")) << backwards.message();
}

TEST(YamlAnimationErrors, TransformKeysNeedTheSameSteps) {
    const std::string shape = kCamera + R"(animation: {frames: [1, 2]}
materials: [{name: m}]
shapes:
  - type: sphere
    center: [0, 0, 0]
    radius: 1
    material: m
    transform_keys:
      - {frame: 1, transform: [{translate: [0, 1, 0]}]}
      - {frame: 2, transform: [{scale: 2}]}
)";
    Error e = parse_error(shape);
    EXPECT_EQ(e.loc().line, line_of(shape, "{scale: 2}"));
    EXPECT_TRUE(contains(e.message(), "step 1 is 'scale' here and 'translate'")) << e.message();

    std::string both = shape;
    both.replace(both.find("    transform_keys"), 0, "    transform: {scale: 2}\n");
    Error twice = parse_error(both);
    EXPECT_TRUE(contains(twice.message(), "transform or transform_keys")) << twice.message();
    // A key that turns the shape flat is caught where the key is.
    std::string flat = shape;
    flat.replace(flat.find("[{translate: [0, 1, 0]}]"), 24, "[{scale: 1}]");
    flat.replace(flat.find("[{scale: 2}]"), 12, "[{scale: -1}]");
    Error zero = testing::error_from([&] { parse_yaml_scene(flat, "t.yaml", nullptr, 1.5); }, flat);
    EXPECT_EQ(zero.loc().line, line_of(flat, "{frame: 1, transform"));
    EXPECT_TRUE(contains(zero.message(), "scale by zero")) << zero.message();
}

}  // namespace
}  // namespace lucent
